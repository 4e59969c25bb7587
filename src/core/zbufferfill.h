// SPDX-License-Identifier: MIT
#pragma once

// The z-buffer's inner loops, for pipeline.cpp alone: one row of a polygon, and a polygon row
// by row, each writing through the log of its recorder (tracerecord.h).
#include "edgelist.h"
#include "flatrow.h"
#include "framebuffer.h"
#include "runrules.h"
#include "shading.h"
#include "trace.h"

#include <vector>

namespace pipestep {

// Stage 4c for one row of a polygon: every pixel centre inside the row's span, z linear
// between zL and zR, written iff nearer than what the z-buffer holds. The rows are in double,
// so coverage is decided as exactly as by hand; the z-buffer holds floats, so each depth is
// rounded to one before the test that keeps it. Returns how many writes passed.
template <Shading S, class Log>
uint32_t zBufferRow(int polygon, const EdgeRow& row, PixelSpan covered, double dzdx,
                    glm::dvec3 dadx, const std::vector<ViewLight>& lights, glm::dvec3 ambient,
                    glm::dvec3 reflectance, const Specular& specular, const ShadeRule& shade,
                    FrameBuffer& buffers, Log& log)
{
    if constexpr (S == Shading::Flat && !Log::kEachWrite)
        return flatRow<Log::kTracksOwners>(
            polygon, row, covered, dzdx, buffers,
            [&](int32_t previousOwner, uint32_t pixels) { log.overwrite(previousOwner, pixels); });
    float* depth = buffers.depth.data();
    int32_t* owner = buffers.owner.data();
    uint8_t* ties = buffers.tie.empty() ? nullptr : buffers.tie.data();
    const size_t rowStart = buffers.rowStart(row.y);
    uint32_t drawn = 0;
    // The pixel centre x + 0.5 counted in a double: exact, as whole and half numbers are.
    double centre = covered.first + 0.5;
    const bool rawNormals = !shade.unitNormal;
    for (int x = covered.first; x < covered.end; ++x, centre += 1.0) {
        const float z = depthAlong(row.xL, row.zL, dzdx, centre);
        const size_t i = rowStart + x;
        glm::vec3 colour(0.0f);
        if constexpr (S == Shading::Gouraud)
            colour = glm::vec3(row.aL + (centre - row.xL) * dadx);
        if constexpr (S == Shading::Phong) {
            const glm::dvec3 n = row.aL + (centre - row.xL) * dadx;
            colour = glm::vec3(illumination(rawNormals ? n : glm::normalize(n), lights, ambient,
                                            reflectance, specular, {}, {}, shade));
        }
        const float before = depth[i];
        const bool passed = buffers.rule.passes(z, before); // keep the nearest surface
        // A write that meets the nearest depth exactly ties with it (rare: one compare where
        // the test fails); a nearer one ends the tie.
        if (ties && !passed && z == before)
            ties[i] = 1;
        if (passed) {
            if (ties)
                ties[i] = 0;
            // Only a drawn pixel has an owner to lose; asking the others would fetch their
            // owners from memory for nothing.
            if constexpr (Log::kTracksOwners)
                if (before != buffers.rule.empty)
                    log.overwrite(owner[i], 1);
            depth[i] = z;
            owner[i] = polygon;
            if constexpr (S != Shading::Flat)
                buffers.colour[i] = colour;
            ++drawn;
        }
        log.write(static_cast<uint32_t>(i), z, passed, colour);
    }
    return drawn;
}

// Stage 4c for one polygon, row by row.
template <Shading S, class Recorder>
uint32_t zBuffer(int polygon, const std::vector<EdgeRow>& rows,
                 const std::vector<ViewLight>& lights, glm::dvec3 ambient, glm::dvec3 reflectance,
                 FrameBuffer& buffers, Recorder& recorder, const Specular& specular = {},
                 const ShadeRule& shade = {})
{
    uint32_t drawn = 0;
    EdgeRow shifted;
    for (size_t r = 0; r < rows.size(); ++r) {
        const PixelSpan covered = recorder.covered(r, rows[r], buffers.width);
        if (covered.first >= covered.end)
            continue;
        // Whole-number samples (comp261): pixel x at x is pixel x's centre x + 0.5 of the row
        // moved half a pixel right, so the loops below, and the log's replay, stay one.
        const EdgeRow* drawnRow = &rows[r];
        if (buffers.rule.wholeNumbers) {
            shifted = rows[r];
            shifted.xL += 0.5;
            shifted.xR += 0.5;
            drawnRow = &shifted;
        }
        const EdgeRow& row = *drawnRow;
        // (Only a last-row-drawn row's span can be a single point, its vertex's.)
        const double span = row.xR - row.xL;
        const double dzdx = span > 0.0 ? (row.zR - row.zL) / span : 0.0;
        glm::dvec3 dadx(0.0);
        if constexpr (S != Shading::Flat)
            if (span > 0.0)
                dadx = (row.aR - row.aL) / span;
        const uint32_t firstPixel = static_cast<uint32_t>(buffers.rowStart(row.y) + covered.first);
        drawn += recorder.row(
            polygon, buffers, firstPixel, covered.count(), row.xL, row.zL, dzdx, [&](auto& log) {
                return zBufferRow<S>(polygon, row, covered, dzdx, dadx, lights, ambient,
                                     reflectance, specular, shade, buffers, log);
            });
    }
    return drawn;
}

} // namespace pipestep
