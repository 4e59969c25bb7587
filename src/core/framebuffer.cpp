// SPDX-License-Identifier: MIT
#include "framebuffer.h"

#include <algorithm>
#include <limits>

namespace pipestep {

void FrameBuffer::reset(int newWidth, int newHeight, bool perPixelColour, ZBufferRule newRule)
{
    rule = newRule;
    width = newWidth;
    height = newHeight;
    const size_t n = static_cast<size_t>(newWidth) * static_cast<size_t>(newHeight);
    depth.resize(n);
    owner.resize(n);
    std::fill(depth.begin(), depth.end(), rule.empty);
    std::fill(owner.begin(), owner.end(), -1);
    tie.assign(n, 0);
    if (perPixelColour) {
        colour.resize(n);
        std::fill(colour.begin(), colour.end(), glm::vec3(0.0f));
    } else {
        colour.clear();
    }
}

} // namespace pipestep
