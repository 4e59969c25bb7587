#pragma once

#include <glm/vec3.hpp>

#include <cstdint>
#include <cstring>
#include <functional>

namespace pipestep {

// A position as exact bits, to find where polygons share a vertex: readers merge repeated
// coordinates into one vertex, smooth shading averages the normals that meet at one.
struct PositionKey {
    uint32_t x, y, z;

    bool operator==(const PositionKey&) const = default;

    static PositionKey of(glm::vec3 p)
    {
        p += glm::vec3(0.0f); // -0 and +0 are one position
        PositionKey k;
        std::memcpy(&k.x, &p.x, 4);
        std::memcpy(&k.y, &p.y, 4);
        std::memcpy(&k.z, &p.z, 4);
        return k;
    }
};

struct PositionHash {
    size_t operator()(const PositionKey& k) const
    {
        return (static_cast<size_t>(k.x) * 73856093u) ^ (static_cast<size_t>(k.y) * 19349663u) ^
               (static_cast<size_t>(k.z) * 83492791u);
    }
};

} // namespace pipestep
