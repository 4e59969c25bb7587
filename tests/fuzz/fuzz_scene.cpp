// SPDX-License-Identifier: MIT
// fuzz_scene: any bytes as a scene file. The format is told from the text (and, for the second
// reading, from an .obj name), then read whole; nothing may crash, hang or read out of bounds,
// and what loads must hold together (every index in range), as the pipeline assumes.
#include "sceneloader.h"

#include <cstdint>
#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
    const QByteArray bytes(reinterpret_cast<const char*>(data), static_cast<qsizetype>(size));
    for (const char* name :
         {"/nonexistent-fuzz-folder/scene.txt", "/nonexistent-fuzz-folder/scene.obj"}) {
        pipestep::Scene scene;
        pipestep::LoadError error;
        if (!pipestep::readSceneBytes(bytes, QString::fromLatin1(name), scene, error))
            continue;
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
