// SPDX-License-Identifier: MIT
#pragma once

#include "framebuffer.h"

#include <QImage>

#include <array>
#include <cstdint>
#include <vector>

namespace pipestep {

// How a pixel of run A differs from the same pixel of run B: not at all, drawn in one only,
// owned by another polygon, or the same polygon with another 8-bit colour. Exact, never fuzzy.
enum class PixelDifference : uint8_t { Same, OnlyInA, OnlyInB, OtherPolygon, OtherColour };
constexpr int kPixelDifferences = 5;
const char* pixelDifferenceName(PixelDifference kind); // "drawn in A only", ...
const char* pixelDifferenceKey(PixelDifference kind);  // "drawn_in_a_only", ...
QRgb pixelDifferenceColour(PixelDifference kind);      // Okabe-Ito: told apart by anyone

inline PixelDifference pixelDifference(int32_t ownerA, int32_t ownerB, QRgb a, QRgb b)
{
    if ((ownerA >= 0) != (ownerB >= 0))
        return ownerA >= 0 ? PixelDifference::OnlyInA : PixelDifference::OnlyInB;
    if (ownerA != ownerB)
        return PixelDifference::OtherPolygon;
    return (a & 0xffffff) == (b & 0xffffff) ? PixelDifference::Same : PixelDifference::OtherColour;
}

// Every pixel of two runs' images of one size, with their owners (-1 where nothing is drawn),
// compared; `counts` per kind.
void comparePixels(const int32_t* ownersA, const QImage& imageA, const int32_t* ownersB,
                   const QImage& imageB, std::vector<PixelDifference>& kinds,
                   std::array<int64_t, kPixelDifferences>& counts);

// Compare mode's pictures of two runs' buffers of one size, rows y0 .. y1 - 1 made again: A's
// and B's images (from their owner palettes, colourimage.h), each pixel's kind with `counts`
// kept up to date, and the difference picture. Every row is made when `kinds` is not one a
// pixel (empty, the first time) or an image is not of the buffers' size; nothing is allocated
// when they are.
void compareRows(const FrameBuffer& a, const std::vector<QRgb>& paletteA, const FrameBuffer& b,
                 const std::vector<QRgb>& paletteB, int y0, int y1, QImage& imageA, QImage& imageB,
                 QImage& difference, std::vector<PixelDifference>& kinds,
                 std::array<int64_t, kPixelDifferences>& counts);

// The differing pixels in their kind's colour over A's image greyed (what is the same stays in
// sight, dimmed), one pixel a pixel.
QImage differencePicture(const QImage& imageA, const std::vector<PixelDifference>& kinds);

} // namespace pipestep
