#pragma once

#include "framebuffer.h"
#include "trace.h"

#include <QImage>

namespace pipestep {

// The image a z-buffer shows, 8 bits a channel: round(255 c) of each pixel's colour, the
// background grey where nothing was drawn.
QImage colourImage(const Trace& trace, const FrameBuffer& buffers);

// One channel, 0-1, as it is written: round(255 c).
int toByte(float channel);

} // namespace pipestep
