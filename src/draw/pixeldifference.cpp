// SPDX-License-Identifier: MIT
#include "pixeldifference.h"

#include "colourimage.h"

#include <algorithm>
#include <thread>

namespace pipestep {

namespace {

// Each kind's words and key in the enum's order, and its Okabe-Ito colour: told apart by anyone.
struct PixelDifferenceInfo {
    const char* name;
    const char* key;
    QRgb colour;
};
constexpr PixelDifferenceInfo kPixelDifferenceTable[kPixelDifferences] = {
    {"the same", "same", 0xff000000},
    {"drawn in A only", "drawn_in_a_only", 0xffe69f00},             // orange
    {"drawn in B only", "drawn_in_b_only", 0xff56b4e9},             // sky blue
    {"another polygon won", "another_polygon", 0xffcc79a7},         // reddish purple
    {"same polygon, another colour", "another_colour", 0xfff0e442}, // yellow
};
static_assert(kPixelDifferenceTable[kPixelDifferences - 1].key != nullptr, "a row for every kind");

const PixelDifferenceInfo& info(PixelDifference kind)
{
    return kPixelDifferenceTable[static_cast<int>(kind)];
}

} // namespace

const char* pixelDifferenceName(PixelDifference kind)
{
    return info(kind).name;
}

const char* pixelDifferenceKey(PixelDifference kind)
{
    return info(kind).key;
}

QRgb pixelDifferenceColour(PixelDifference kind)
{
    return info(kind).colour;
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
