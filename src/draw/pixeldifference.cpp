#include "pixeldifference.h"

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
            const PixelDifference kind = row[x];
            const int grey = qGray(source[x]) / 3 + 40;
            out[x] = kind == PixelDifference::Same ? qRgb(grey, grey, grey)
                                                   : pixelDifferenceColour(kind);
        }
    }
    return picture;
}

} // namespace pipestep
