#pragma once

#include <glm/vec3.hpp>

#include <cstdint>
#include <vector>

namespace pipestep {

// The z-buffer: a depth and the polygon that wrote it for every pixel, index y * width + x.
// Flat shading's pixel colour is its owner's colour, so a per-pixel colour is kept only for
// the smooth shadings.
struct FrameBuffer {
    int width = 0;
    int height = 0;
    std::vector<float> depth;      // +infinity where nothing was drawn
    std::vector<int32_t> owner;    // polygon index, -1 where nothing was drawn
    std::vector<glm::vec3> colour; // empty for flat shading

    // Empties every pixel; allocates only when the size or the colour need changes.
    void reset(int newWidth, int newHeight, bool perPixelColour);
    size_t pixelCount() const { return depth.size(); }
};

} // namespace pipestep
