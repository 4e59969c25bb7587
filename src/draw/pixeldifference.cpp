// SPDX-License-Identifier: MIT
#include "pixeldifference.h"

#include "colourimage.h"

#include <algorithm>
#include <thread>

namespace pipestep {

const char* pixelDifferenceName(PixelDifference kind)
{
    switch (kind) {
    case PixelDifference::Same:
        return "the same";
    case PixelDifference::OnlyInA:
        return "drawn in A only";
    case PixelDifference::OnlyInB:
        return "drawn in B only";
    case PixelDifference::OtherPolygon:
        return "another polygon won";
    case PixelDifference::OtherColour:
        return "same polygon, another colour";
    }
    return "?";
}

const char* pixelDifferenceKey(PixelDifference kind)
{
    switch (kind) {
    case PixelDifference::Same:
        return "same";
    case PixelDifference::OnlyInA:
        return "drawn_in_a_only";
    case PixelDifference::OnlyInB:
        return "drawn_in_b_only";
    case PixelDifference::OtherPolygon:
        return "another_polygon";
    case PixelDifference::OtherColour:
        return "another_colour";
    }
    return "?";
}

QRgb pixelDifferenceColour(PixelDifference kind)
{
    switch (kind) {
    case PixelDifference::Same:
        return qRgb(0, 0, 0);
    case PixelDifference::OnlyInA:
        return qRgb(230, 159, 0); // orange
    case PixelDifference::OnlyInB:
        return qRgb(86, 180, 233); // sky blue
    case PixelDifference::OtherPolygon:
        return qRgb(204, 121, 167); // reddish purple
    case PixelDifference::OtherColour:
        return qRgb(240, 228, 66); // yellow
    }
    return 0;
}

void comparePixels(const int32_t* ownersA, const QImage& imageA, const int32_t* ownersB,
                   const QImage& imageB, std::vector<PixelDifference>& kinds,
                   std::array<int64_t, kPixelDifferences>& counts)
{
    const int width = imageA.width(), height = imageA.height();
    kinds.resize(static_cast<size_t>(width) * height);
    counts = {};
    const QImage a = imageA.convertToFormat(QImage::Format_RGB32);
    const QImage b = imageB.convertToFormat(QImage::Format_RGB32);
    for (int y = 0; y < height; ++y) {
        const auto* rowA = reinterpret_cast<const QRgb*>(a.constScanLine(y));
        const auto* rowB = reinterpret_cast<const QRgb*>(b.constScanLine(y));
        for (int x = 0; x < width; ++x) {
            const size_t i = static_cast<size_t>(y) * width + x;
            const PixelDifference kind = pixelDifference(ownersA[i], ownersB[i], rowA[x], rowB[x]);
            kinds[i] = kind;
            ++counts[static_cast<int>(kind)];
        }
    }
}

namespace {
// A pixel of the difference picture: its kind's colour, or A's dimmed to grey where the same.
inline QRgb differencePixel(PixelDifference kind, QRgb a)
{
    if (kind != PixelDifference::Same)
        return pixelDifferenceColour(kind);
    const int grey = qGray(a) / 3 + 40;
    return qRgb(grey, grey, grey);
}
} // namespace

namespace {
// Rows y0 .. y1 - 1 of compareRows, into lines of the three images; `counts` gains and loses
// what their pixels' kinds change by.
void compareRowRange(const FrameBuffer& a, const std::vector<QRgb>& paletteA, const FrameBuffer& b,
                     const std::vector<QRgb>& paletteB, int y0, int y1, uchar* const lines[3],
                     qsizetype bytesPerLine, PixelDifference* kinds,
                     std::array<int64_t, kPixelDifferences>& counts)
{
    const int width = a.width;
    for (int y = y0; y < y1; ++y) {
        auto* rowA = reinterpret_cast<QRgb*>(lines[0] + y * bytesPerLine);
        auto* rowB = reinterpret_cast<QRgb*>(lines[1] + y * bytesPerLine);
        auto* rowD = reinterpret_cast<QRgb*>(lines[2] + y * bytesPerLine);
        const size_t first = static_cast<size_t>(y) * width;
        PixelDifference* kind = kinds + first;
        for (int x = 0; x < width; ++x) {
            const size_t i = first + x;
            rowA[x] = pixelRgb(a, i, paletteA);
            rowB[x] = pixelRgb(b, i, paletteB);
            const PixelDifference now = pixelDifference(a.owner[i], b.owner[i], rowA[x], rowB[x]);
            --counts[static_cast<int>(kind[x])];
            ++counts[static_cast<int>(now)];
            kind[x] = now;
            rowD[x] = differencePixel(now, rowA[x]);
        }
    }
}
} // namespace

void compareRows(const FrameBuffer& a, const std::vector<QRgb>& paletteA, const FrameBuffer& b,
                 const std::vector<QRgb>& paletteB, int y0, int y1, QImage& imageA, QImage& imageB,
                 QImage& difference, std::vector<PixelDifference>& kinds,
                 std::array<int64_t, kPixelDifferences>& counts)
{
    const int width = a.width, height = a.height;
    const QSize size(width, height);
    bool all = false;
    for (QImage* image : {&imageA, &imageB, &difference})
        if (image->size() != size || image->format() != QImage::Format_RGB32) {
            *image = QImage(size, QImage::Format_RGB32);
            all = true;
        }
    if (kinds.size() != static_cast<size_t>(width) * height) {
        kinds.assign(static_cast<size_t>(width) * height, PixelDifference::Same);
        counts = {};
        counts[0] = static_cast<int64_t>(kinds.size());
        all = true;
    }
    if (all) {
        y0 = 0;
        y1 = height;
    }
    y0 = std::max(0, y0);
    y1 = std::min(height, y1);
    if (y0 >= y1)
        return;
    // bits() once, here: it copies an image shared elsewhere before it is written.
    uchar* const lines[3] = {imageA.bits(), imageB.bits(), difference.bits()};
    const qsizetype bytesPerLine = imageA.bytesPerLine();
    // Many rows (a jump, a new run) are shared with a second thread, half each: rows apart,
    // counts apart, added up after.
    constexpr int rowsWorthAThread = 128;
    if (y1 - y0 < rowsWorthAThread) {
        compareRowRange(a, paletteA, b, paletteB, y0, y1, lines, bytesPerLine, kinds.data(),
                        counts);
        return;
    }
    const int middle = y0 + (y1 - y0) / 2;
    std::array<int64_t, kPixelDifferences> upper{};
    std::thread helper([&] {
        compareRowRange(a, paletteA, b, paletteB, y0, middle, lines, bytesPerLine, kinds.data(),
                        upper);
    });
    compareRowRange(a, paletteA, b, paletteB, middle, y1, lines, bytesPerLine, kinds.data(),
                    counts);
    helper.join();
    for (int k = 0; k < kPixelDifferences; ++k)
        counts[k] += upper[k];
}

QImage differencePicture(const QImage& imageA, const std::vector<PixelDifference>& kinds)
{
    const QImage a = imageA.convertToFormat(QImage::Format_RGB32);
    const int width = a.width(), height = a.height(); // (not asked at every pixel)
    QImage picture(width, height, QImage::Format_RGB32);
    for (int y = 0; y < height; ++y) {
        const auto* source = reinterpret_cast<const QRgb*>(a.constScanLine(y));
        auto* out = reinterpret_cast<QRgb*>(picture.scanLine(y));
        const PixelDifference* row = kinds.data() + static_cast<size_t>(y) * width;
        for (int x = 0; x < width; ++x) {
            out[x] = differencePixel(row[x], source[x]);
        }
    }
    return picture;
}

} // namespace pipestep
