// SPDX-License-Identifier: MIT
#pragma once

#include "convention.h"
#include "mistakes.h"

#include <glm/vec3.hpp>

#include <cstdint>
#include <limits>
#include <vector>

namespace pipestep {

// What the z-buffer starts at, which surface it keeps and where a scanline's pixels go: the
// lecture's +infinity, the nearest, row y at y; or a mistaken renderer's (depth-reversed:
// -infinity and the farthest; depth-starts-at-zero: 0; y-up: row y at height - 1 - y, the
// image upside down).
struct ZBufferRule {
    float empty = std::numeric_limits<float>::infinity();
    bool farthest = false;
    bool rowsFromBottom = false;
    // The comp261 convention: pixel x sampled at x itself, not x + 0.5, and colours truncated
    // to 8 bits.
    bool wholeNumbers = false;
    // Stage 5 writes a colour as (b, g, r): channels-reversed.
    bool channelsReversed = false;
    // Stage 5 writes a colour above 1 as the low 8 bits of its whole number: no-clamp.
    bool wraps = false;

    // Whether a write of depth z over `before` passes: z < before, or z > before.
    bool passes(float z, float before) const { return farthest ? before < z : z < before; }
    bool operator==(const ZBufferRule&) const = default;
};

// The z-buffer: a depth and the polygon that wrote it for every pixel, index y * width + x.
// Flat shading's pixel colour is its owner's colour, so a per-pixel colour is kept only for
// the smooth shadings.
struct FrameBuffer {
    int width = 0;
    int height = 0;
    std::vector<float> depth;      // rule.empty (+infinity) where nothing was drawn
    std::vector<int32_t> owner;    // polygon index, -1 where nothing was drawn
    std::vector<glm::vec3> colour; // empty for flat shading
    // 1 where a later polygon met the nearest depth so far exactly: which of the two owns the
    // pixel is only a matter of their order (empty where a replay does not keep it).
    std::vector<uint8_t> tie;
    ZBufferRule rule;

    // The index of scanline y's first pixel in the buffers.
    size_t rowStart(int y) const
    {
        return static_cast<size_t>(rule.rowsFromBottom ? height - 1 - y : y) * width;
    }
    // Empties every pixel; allocates only when the size or the colour need changes.
    void reset(int newWidth, int newHeight, bool perPixelColour, ZBufferRule newRule = {});
    size_t pixelCount() const { return depth.size(); }
};

} // namespace pipestep
