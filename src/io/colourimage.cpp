#include "colourimage.h"

#include <algorithm>
#include <cmath>

namespace pipestep {

int toByte(float channel)
{
    return std::clamp(static_cast<int>(std::lround(channel * 255.0f)), 0, 255);
}

QImage colourImage(const Trace& trace, const FrameBuffer& buffers)
{
    QImage image(buffers.width, buffers.height, QImage::Format_RGB32);
    for (int y = 0; y < buffers.height; ++y) {
        auto* line = reinterpret_cast<QRgb*>(image.scanLine(y));
        for (int x = 0; x < buffers.width; ++x) {
            const glm::vec3 c =
                trace.pixelColour(buffers, static_cast<size_t>(y) * buffers.width + x);
            line[x] = qRgb(toByte(c.r), toByte(c.g), toByte(c.b));
        }
    }
    return image;
}

} // namespace pipestep
