#pragma once

// The z-buffer's inner loops, for pipeline.cpp alone: one row of a polygon, and a polygon row
// by row, each writing through the log of its recorder (tracerecord.h).
#include "edgelist.h"
#include "flatrow.h"
#include "framebuffer.h"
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
                    glm::dvec3 reflectance, const Specular& specular, FrameBuffer& buffers,
                    Log& log)
{
    if constexpr (S == Shading::Flat && !Log::kEachWrite)
        return flatRow<Log::kTracksOwners>(
            polygon, row, covered, dzdx, buffers,
            [&](int32_t previousOwner, uint32_t pixels) { log.overwrite(previousOwner, pixels); });
    float* depth = buffers.depth.data();
    int32_t* owner = buffers.owner.data();
    const size_t rowStart = static_cast<size_t>(row.y) * buffers.width;
    uint32_t drawn = 0;
    // The pixel centre x + 0.5 counted in a double: exact, as whole and half numbers are.
    double centre = covered.first + 0.5;
    for (int x = covered.first; x < covered.end; ++x, centre += 1.0) {
        const float z = depthAlong(row.xL, row.zL, dzdx, centre);
        const size_t i = rowStart + x;
        glm::vec3 colour(0.0f);
        if constexpr (S == Shading::Gouraud)
            colour = glm::vec3(row.aL + (centre - row.xL) * dadx);
        if constexpr (S == Shading::Phong)
            colour = glm::vec3(illumination(glm::normalize(row.aL + (centre - row.xL) * dadx),
                                            lights, ambient, reflectance, specular));
        const float before = depth[i];
        const bool passed = z < before; // keep the nearest surface
        if (passed) {
            // Only a drawn pixel has an owner to lose; asking the others would fetch their
            // owners from memory for nothing.
            if constexpr (Log::kTracksOwners)
                if (before != std::numeric_limits<float>::infinity())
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
                 FrameBuffer& buffers, Recorder& recorder, const Specular& specular = {})
{
    uint32_t drawn = 0;
    for (size_t r = 0; r < rows.size(); ++r) {
        const EdgeRow& row = rows[r];
        const PixelSpan covered = recorder.covered(r, row, buffers.width);
        if (covered.first >= covered.end)
            continue;
        const double span = row.xR - row.xL;
        const double dzdx = (row.zR - row.zL) / span;
        glm::dvec3 dadx(0.0);
        if constexpr (S != Shading::Flat)
            dadx = (row.aR - row.aL) / span;
        const uint32_t firstPixel =
            static_cast<uint32_t>(static_cast<size_t>(row.y) * buffers.width + covered.first);
        drawn += recorder.row(
            polygon, buffers, firstPixel, covered.count(), row.xL, row.zL, dzdx, [&](auto& log) {
                return zBufferRow<S>(polygon, row, covered, dzdx, dadx, lights, ambient,
                                     reflectance, specular, buffers, log);
            });
    }
    return drawn;
}

} // namespace pipestep
