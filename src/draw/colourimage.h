// SPDX-License-Identifier: MIT
#pragma once

#include "framebuffer.h"
#include "trace.h"

#include <QImage>

#include <vector>

namespace pipestep {

// One channel, 0-1, as it is written: round(255 c); truncated, (int) (255 c), under the
// comp261 convention, as the course's getShading does. Inline: it runs for every pixel.
inline int toByte(double channel, bool truncate = false)
{
    return colourByte(channel, truncate);
}

inline QRgb toRgb(glm::dvec3 colour, bool truncate = false)
{
    return qRgb(toByte(colour.r, truncate), toByte(colour.g, truncate), toByte(colour.b, truncate));
}

// A pixel's own colour (smooth shading), a float as the z-buffer holds it.
inline QRgb toRgb(glm::vec3 colour, bool truncate = false)
{
    return toRgb(glm::dvec3(colour), truncate);
}

// A colour as stage 5 writes it into the image under a run's rule: truncated under comp261,
// its channels the other way round under channels-reversed, wrapped round under no-clamp.
inline QRgb imageRgb(glm::dvec3 colour, const ZBufferRule& rule)
{
    const bool t = rule.wholeNumbers;
    const QRgb rgb = rule.wraps ? qRgb(wrappedByte(colour.r, t), wrappedByte(colour.g, t),
                                       wrappedByte(colour.b, t))
                                : toRgb(colour, t);
    return rule.channelsReversed ? qRgb(qBlue(rgb), qGreen(rgb), qRed(rgb)) : rgb;
}
inline QRgb imageRgb(glm::vec3 colour, const ZBufferRule& rule)
{
    return imageRgb(glm::dvec3(colour), rule);
}

// Whether a run writes its colours truncated (the comp261 convention).
inline bool truncatesColours(const Trace& trace)
{
    return trace.settings.convention == Convention::Comp261;
}

// Every polygon's flat colour in 8 bits, at index p + 1, with the background at index 0: a
// flat-shaded image is these looked up by owner. Worth keeping for as long as the Trace.
std::vector<QRgb> ownerPalette(const Trace& trace);

// One pixel of it: the owner's palette colour, or its own colour under smooth shading.
inline QRgb pixelRgb(const FrameBuffer& buffers, size_t pixel, const std::vector<QRgb>& palette)
{
    const int32_t owner = buffers.owner[pixel];
    if (owner >= 0 && !buffers.colour.empty())
        return imageRgb(buffers.colour[pixel], buffers.rule);
    return palette[owner + 1];
}

// The image a z-buffer shows, 8 bits a channel, the background grey where nothing was drawn.
QImage colourImage(const Trace& trace, const FrameBuffer& buffers,
                   const std::vector<QRgb>& palette);
QImage colourImage(const Trace& trace, const FrameBuffer& buffers);
// The same as image.png holds it, RGB 8 bits a channel, made so without a copy of 4 bytes a
// pixel on the way.
QImage colourImageForFile(const Trace& trace, const FrameBuffer& buffers);

// The image on paper (printedpixels.h): `longSide` picture pixels on its longer side; a small
// window's with its pixels numbered, and where no polygon was drawn, the heatmap's empty
// checkerboard over the background, so that an empty pixel never reads as a grey polygon.
QImage printedColourImage(const Trace& trace, const FrameBuffer& buffers, int longSide,
                          int fontPixels);

// A small image made at least `atLeast` pixels on its longer side by a whole factor, each
// pixel a sharp square (a 12 x 10 window for a slide or a page); larger ones as they are.
QImage sharpEnlarged(const QImage& image, int atLeast);
// The whole factor sharpEnlarged() uses for an image of `size`: 1 when it is large enough.
int enlargement(QSize size, int atLeast);

} // namespace pipestep
