// SPDX-License-Identifier: MIT
#pragma once

#include "cull.h"
#include "framebuffer.h"
#include "runrules.h"
#include "scene.h"
#include "settings.h"
#include "shading.h"
#include "transforms.h"
#include "writelog.h"

#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace pipestep {

// What the pipeline did to one polygon.
// Doubles, as a student works them out by hand.
struct PolygonRecord {
    glm::dvec3 normal{0.0}; // n = (v2 - v1) x (v3 - v2) in screen space (see normalFrom)
    glm::dvec3 colour{0.0}; // flat Lambert colour, 0-1; zero unless visible
    int firstRow = 0;       // the edge list's scanlines, within the window
    int rowCount = 0;
    uint32_t pixelsDrawn = 0; // writes that passed the depth test
    uint32_t pixelsFinal = 0; // pixels it still owns in the image
    PolygonStatus status = PolygonStatus::Visible;
    uint16_t normalFrom = 0; // n's three corners start here: 0 for v1 v2 v3 (lectureNormal)

    // n^ = n / |n|, zero when degenerate: worked out from n when asked, by the one formula
    // stage 4a used (a million polygons' records stay small).
    glm::dvec3 unitNormal() const
    {
        return status == PolygonStatus::Degenerate ? glm::dvec3(0.0) : glm::normalize(normal);
    }
    // The normal stage 4a shades with: n^, or n itself in a run with normal-not-normalised.
    glm::dvec3 shadingNormal(const ShadeRule& rule) const
    {
        return !rule.unitNormal && status != PolygonStatus::Degenerate ? normal : unitNormal();
    }
};

// The z-buffer as it was after the first `logPosition` writes.
struct Checkpoint {
    size_t logPosition = 0;
    FrameBuffer buffers;
};

// Everything one run of the pipeline did, kept whole so any step can be shown afterwards.
// Written by run() (through its TraceRecord) and by nothing else: every other holder has a
// shared_ptr<const Trace> or a const Trace&, and a step's z-buffer is the Cursor's replay, not
// the Trace's. (The window's controller writes a new run over an old Trace only once nothing
// else holds it.)
struct Trace {
    std::shared_ptr<const Scene> scene;
    Settings settings;
    RunRules rules; // the settings' mistakes and convention, as the stages took them

    // Stage 1 and 2: every matrix, for display.
    std::vector<glm::dmat4> operationMatrices; // Op_1 ... Op_n in the user's order
    glm::dmat4 view{1.0};                      // V = Rx(pitch) * Ry(yaw)
    glm::dmat4 fit{1.0};                       // F, identity when fit is off
    glm::dmat4 combined{1.0};                  // M = F * V * Op_n * ... * Op_1
    BoundingBox viewBox;                       // all vertices after V * ops, before F
    BoundingBox screenBox;                     // and after F
    std::vector<Light> lights;                 // in the world, as the scene or settings gave them
    std::vector<ViewLight> viewLights;         // after V, unit length

    std::vector<glm::dvec3> viewVertices; // V * ops applied to Scene::vertices, before F

    std::vector<glm::dvec3> screenVertices; // M applied to Scene::vertices, same indexing
    std::vector<glm::dvec3> vertexNormals;  // smooth shading: unit, per vertex; else empty
    std::vector<glm::dvec3> cornerColours;  // Gouraud: Lambert at each polygon corner
                                            // (Scene::indices order); else empty

    // Stages 3 and 4a, per polygon in file order.
    std::vector<PolygonRecord> polygons;
    std::vector<double> cosines;       // cos_k of polygon p at p * lightCount() + k
    std::vector<double> reflections;   // r_k . v, the same way; empty for matte surfaces
    std::array<int, 4> statusCounts{}; // indexed by PolygonStatus

    // Stage 4c: every z-buffer write attempt, and the z-buffer after some of them, so any
    // step's z-buffer is a copy and a short replay away. A checkpoint comes after every
    // kCheckpointWindows windows' worth of replay at first; at most kMaxCheckpoints are kept,
    // thinned out and twice as far apart each time there would be more. So they never take
    // more than 2 bytes a write, nor more than kMaxCheckpoints copies of the buffers.
    WriteLog log;
    static constexpr size_t kMaxCheckpoints = 16;
    static constexpr uint64_t kCheckpointWindows = 4;
    std::vector<Checkpoint> checkpoints; // ordered by logPosition
    FrameBuffer finalBuffers;            // stage 5

    // The timeline: visible polygons in order and the step index of each one's Shade step.
    std::vector<int32_t> visiblePolygons;
    std::vector<int64_t> visibleFirstStep;
    int64_t stepCount = 0;

    int width() const { return settings.width; }
    int height() const { return settings.height; }
    int lightCount() const { return static_cast<int>(viewLights.size()); }
    int polygonCount() const { return static_cast<int>(polygons.size()); }
    int statusCount(PolygonStatus s) const { return statusCounts[static_cast<int>(s)]; }
    double cosine(int polygon, int k) const { return cosines[polygon * viewLights.size() + k]; }
    bool shiny() const { return settings.specular.on(); }
    double reflection(int polygon, int k) const // shiny only
    {
        return reflections[polygon * viewLights.size() + k];
    }
    double highlightPower(int polygon, int k) const // max(0, r_k . v)^p, shiny only
    {
        return pipestep::highlightPower(settings.specular, cosine(polygon, k),
                                        reflection(polygon, k));
    }
    const glm::dvec3& screenVertex(int polygon, int k) const
    {
        return screenVertices[scene->vertexIndex(polygon, k)];
    }
    std::vector<glm::dvec3> polygonScreenVertices(int polygon) const;
    int polygonVertexCount(int polygon) const
    {
        return static_cast<int>(scene->polygons[polygon].vertexCount);
    }
    bool perPixelColour() const { return settings.shading != Shading::Flat; }

    // The colour a z-buffer shows at `pixel`: its owner's, or the background where empty.
    glm::dvec3 pixelColour(const FrameBuffer& buffers, size_t pixel) const;

    // The memory the trace holds, in bytes: its log, the buffers' copies, every polygon's and
    // vertex's numbers.
    uint64_t bytes() const;

    // Why the polygon has its status, with the numbers that decided it, n being the lecture's
    // (v2 - v1) x (v3 - v2): "culled: n.z = 57600 > 0".
    std::string statusReason(int polygon) const;
    // Stage 5 in a sentence, of the z-buffer `buffers` (the final one at the Image step):
    // "134888 of 360000 pixels drawn; 655 polygons can be seen in it".
    std::string imageSummary(const FrameBuffer& buffers) const;
};

} // namespace pipestep
