// SPDX-License-Identifier: MIT
#pragma once
// Scenes made up for the property tests: drawn straight in screen space (fit off), so a
// reference can work on exactly the pipeline's input.

#include "cull.h"
#include "scene.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>

namespace pipestep::generated {

// Turn a polygon to face the viewer (n.z < 0) by reversing its vertices when needed.
inline void faceTheViewer(std::vector<glm::dvec3>& v)
{
    if (polygonNormal(v[0], v[1], v[2]).z > 0)
        std::reverse(v.begin(), v.end());
}

inline void add(Scene& scene, const std::vector<glm::dvec3>& v, glm::dvec3 reflectance)
{
    Polygon polygon;
    polygon.firstIndex = static_cast<uint32_t>(scene.indices.size());
    polygon.vertexCount = static_cast<uint32_t>(v.size());
    polygon.reflectance = reflectance;
    for (const glm::dvec3& corner : v) {
        scene.indices.push_back(static_cast<uint32_t>(scene.vertices.size()));
        scene.vertices.push_back(corner);
    }
    scene.polygons.push_back(polygon);
}

// Convex planar polygons of 3 to 6 vertices, some reaching outside the window, in random
// planes so they pass through each other.
inline std::shared_ptr<Scene> randomPolygons(unsigned seed, int count, int width, int height)
{
    std::mt19937 random(seed);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    auto scene = std::make_shared<Scene>();
    scene->format = "generated";
    scene->lights.push_back({{0.3f, -0.4f, -1.0f}, {1, 1, 1}});
    while (static_cast<int>(scene->polygons.size()) < count) {
        const float cx = -0.1f * width + 1.2f * width * unit(random);
        const float cy = -0.1f * height + 1.2f * height * unit(random);
        const float rx = 1.0f + 0.4f * width * unit(random);
        const float ry = 1.0f + 0.4f * height * unit(random);
        const int n = 3 + static_cast<int>(random() % 4);
        // A plane z = a x + b y + c that stays positive over the window.
        const float a = unit(random) - 0.5f, b = unit(random) - 0.5f;
        const float c = 200.0f * unit(random) + 0.5f * (width + height);
        std::vector<float> angles(n);
        for (float& angle : angles)
            angle = 6.2831853f * unit(random);
        std::sort(angles.begin(), angles.end());
        std::vector<glm::dvec3> v;
        for (float angle : angles) {
            const float x = cx + rx * std::cos(angle), y = cy + ry * std::sin(angle);
            v.push_back({x, y, a * x + b * y + c});
        }
        const glm::dvec3 n3 = polygonNormal(v[0], v[1], v[2]);
        if (std::abs(n3.z) < 1.0f || onOneLine(v[0], v[1], v[2]))
            continue; // nearly edge-on: nothing to compare
        faceTheViewer(v);
        add(*scene, v, {255 * unit(random), 255 * unit(random), 255 * unit(random)});
    }
    return scene;
}

// A cells x cells grid over the whole window, inner vertices moved at random (on quarter
// pixels when `quarters`, so many land exactly on pixel centres and edges), each cell cut
// into two triangles along a random diagonal. All at z = 0.
inline std::shared_ptr<Scene> sharedEdgeGrid(unsigned seed, int cells, int width, int height,
                                             bool quarters)
{
    std::mt19937 random(seed);
    std::uniform_real_distribution<float> jitter(-0.35f, 0.35f);
    std::vector<glm::dvec3> grid((cells + 1) * (cells + 1));
    const float cw = static_cast<float>(width) / cells, ch = static_cast<float>(height) / cells;
    for (int j = 0; j <= cells; ++j)
        for (int i = 0; i <= cells; ++i) {
            float x = i * cw, y = j * ch;
            if (i > 0 && i < cells)
                x += jitter(random) * cw;
            if (j > 0 && j < cells)
                y += jitter(random) * ch;
            if (quarters) {
                x = std::round(x * 4) / 4;
                y = std::round(y * 4) / 4;
            }
            grid[j * (cells + 1) + i] = {x, y, 0.0f};
        }
    auto scene = std::make_shared<Scene>();
    scene->format = "generated";
    scene->lights.push_back({{0, 0, -1}, {1, 1, 1}});
    auto at = [&](int i, int j) { return grid[j * (cells + 1) + i]; };
    for (int j = 0; j < cells; ++j)
        for (int i = 0; i < cells; ++i) {
            const glm::dvec3 a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
            std::vector<std::vector<glm::dvec3>> halves;
            if (random() % 2)
                halves = {{a, b, c}, {a, c, d}};
            else
                halves = {{a, b, d}, {b, c, d}};
            for (auto& t : halves) {
                faceTheViewer(t);
                add(*scene, t, {200, 200, 200});
            }
        }
    return scene;
}

} // namespace pipestep::generated
