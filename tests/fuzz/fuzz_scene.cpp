// SPDX-License-Identifier: MIT
// fuzz_scene: any bytes as a scene file (and as the material file an OBJ names). The format is
// told from the text (and, for the second reading, as an .obj), then read whole; nothing may crash,
// hang or read out of bounds, and what loads must hold together (every index in range), as the
// pipeline assumes.
#include "scenereader.h"

#include <cstdint>
#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
    const std::string_view bytes(reinterpret_cast<const char*>(data), size);
    // The material file an OBJ names: the same bytes again, as a hostile folder could give.
    const pipestep::MaterialSource materials = [&](const std::string& name, std::string&) {
        return std::optional<pipestep::NamedFile>(pipestep::NamedFile{name, std::string(bytes)});
    };
    for (const bool obj : {false, true}) {
        pipestep::Scene scene;
        pipestep::ReadError error;
        if (!pipestep::readSceneText(bytes, "fuzz", obj, materials, scene, error)) {
            if (error.what.empty())
                std::abort(); // a refusal says why
            continue;
        }
        for (const pipestep::Polygon& polygon : scene.polygons) {
            if (polygon.vertexCount < 3 ||
                polygon.firstIndex + polygon.vertexCount > scene.indices.size())
                std::abort();
            for (uint32_t k = 0; k < polygon.vertexCount; ++k)
                if (scene.indices[polygon.firstIndex + k] >= scene.vertices.size())
                    std::abort();
        }
        if (scene.lights.empty())
            std::abort();
    }
    return 0;
}
