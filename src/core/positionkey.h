// SPDX-License-Identifier: MIT
#pragma once

#include <glm/vec3.hpp>

#include <cstdint>
#include <cstring>
#include <functional>

namespace pipestep {

// A position as exact bits, to find where polygons share a vertex: readers merge repeated
// coordinates into one vertex, smooth shading averages the normals that meet at one.
struct PositionKey {
    uint64_t x, y, z;

    bool operator==(const PositionKey&) const = default;

    static PositionKey of(glm::dvec3 p)
    {
        p += glm::dvec3(0.0); // -0 and +0 are one position
        PositionKey k;
        std::memcpy(&k.x, &p.x, 8);
        std::memcpy(&k.y, &p.y, 8);
        std::memcpy(&k.z, &p.z, 8);
        return k;
    }
};

struct PositionHash {
    size_t operator()(const PositionKey& k) const
    {
        // Mixes all 64 bits of each: nearby doubles differ only in their low bits.
        auto mix = [](uint64_t v) {
            v ^= v >> 33;
            v *= 0xff51afd7ed558ccdULL;
            v ^= v >> 33;
            return v;
        };
        return static_cast<size_t>(mix(k.x) ^ (mix(k.y) * 3) ^ (mix(k.z) * 7));
    }
};

} // namespace pipestep
