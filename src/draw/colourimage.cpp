// SPDX-License-Identifier: MIT
#include "colourimage.h"

#include "depthheatmap.h"
#include "printedpixels.h"

#include <algorithm>

namespace pipestep {

std::vector<QRgb> ownerPalette(const Trace& trace)
{
    std::vector<QRgb> palette(trace.polygons.size() + 1);
    palette[0] = toRgb(glm::dvec3(backgroundGrey));
    for (size_t p = 0; p < trace.polygons.size(); ++p)
        palette[p + 1] = imageRgb(trace.polygons[p].colour, trace.rules.zBuffer);
    return palette;
}

QImage colourImage(const Trace& trace, const FrameBuffer& buffers, const std::vector<QRgb>& palette)
{
    QImage image(buffers.width, buffers.height, QImage::Format_RGB32);
    for (int y = 0; y < buffers.height; ++y) {
        auto* line = reinterpret_cast<QRgb*>(image.scanLine(y));
        const size_t row = static_cast<size_t>(y) * buffers.width;
        for (int x = 0; x < buffers.width; ++x)
            line[x] = pixelRgb(buffers, row + x, palette);
    }
    (void)trace;
    return image;
}

QImage colourImage(const Trace& trace, const FrameBuffer& buffers)
{
    return colourImage(trace, buffers, ownerPalette(trace));
}

QImage colourImageForFile(const Trace& trace, const FrameBuffer& buffers)
{
    const std::vector<QRgb> palette = ownerPalette(trace);
    QImage image(buffers.width, buffers.height, QImage::Format_RGB888);
    for (int y = 0; y < buffers.height && !image.isNull(); ++y) {
        uchar* line = image.scanLine(y);
        const size_t row = static_cast<size_t>(y) * buffers.width;
        for (int x = 0; x < buffers.width; ++x) {
            const QRgb rgb = pixelRgb(buffers, row + x, palette);
            line[3 * x] = static_cast<uchar>(qRed(rgb));
            line[3 * x + 1] = static_cast<uchar>(qGreen(rgb));
            line[3 * x + 2] = static_cast<uchar>(qBlue(rgb));
        }
    }
    return image;
}

QImage printedColourImage(const Trace& trace, const FrameBuffer& buffers, int longSide,
                          int fontPixels)
{
    const QImage image = colourImage(trace, buffers);
    const PrintedPixels how = printedPixels(image.size(), longSide);
    if (!how.grid)
        return printedWindowPicture(image, longSide, fontPixels);
    const int f = how.factor;
    const int cell = emptyCheckerCell(f);
    QImage enlarged(image.size() * f, QImage::Format_RGB32);
    for (int y = 0; y < enlarged.height(); ++y) {
        auto* line = reinterpret_cast<QRgb*>(enlarged.scanLine(y));
        const size_t row = static_cast<size_t>(y / f) * buffers.width;
        for (int x = 0; x < enlarged.width(); ++x)
            line[x] = buffers.owner[row + x / f] < 0 ? emptyDepthColour(x, y, cell)
                                                     : image.pixel(x / f, y / f);
    }
    return printedPicture(enlarged, how, longSide, fontPixels);
}

int enlargement(QSize size, int atLeast)
{
    const int longer = std::max(size.width(), size.height());
    if (longer <= 0 || longer >= atLeast)
        return 1;
    return (atLeast + longer - 1) / longer;
}

QImage sharpEnlarged(const QImage& image, int atLeast)
{
    const int factor = enlargement(image.size(), atLeast);
    if (factor == 1)
        return image;
    return image.scaled(image.width() * factor, image.height() * factor, Qt::IgnoreAspectRatio,
                        Qt::FastTransformation);
}

} // namespace pipestep
