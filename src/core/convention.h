// SPDX-License-Identifier: MIT
#pragma once

namespace pipestep {

// Where the pipeline samples and how it writes a colour in 8 bits: at pixel centres, rounded
// (the lecture's, as GPUs do), or as the COMP261 assignment and its tests do, at whole x and y
// with rows from ceil(ymin) to floor(ymax) (the last one not drawn) and colours truncated.
enum class Convention { PixelCentres, Comp261 };

// Where pixel or row k is sampled: k + 0.5, or k itself.
inline double sampleOffset(Convention convention)
{
    return convention == Convention::Comp261 ? 0.0 : 0.5;
}

// One colour channel, 0-1, in 8 bits: round(255 c), or truncated, (int) (255 c), under the
// comp261 convention as the course's getShading does. Truncated, a value within a billionth of
// a level below a whole number is that number: the course works in whole 0-255 numbers, and
// 255 x (100 / 255) in doubles is 99.99999999999999, which its integers make 100. (Snapped, not
// tolerated: the nearest other value a whole-number input makes is far more than that below.)
// Inline: it runs for every pixel.
inline int colourByte(double channel, bool truncate)
{
    const double c = channel < 0.0 ? 0.0 : (channel > 1.0 ? 1.0 : channel);
    return static_cast<int>(c * 255.0 + (truncate ? 1e-9 : 0.5));
}

// The same without the clamp at 1, as a renderer that leaves it out writes a byte: the low 8
// bits of the whole number, so 1.2 (306) is written as 50. The no-clamp mistake. (Held below
// 64 first, so that no light however strong overflows the int.)
inline int wrappedByte(double channel, bool truncate)
{
    const double c = channel < 0.0 ? 0.0 : (channel > 64.0 ? 64.0 : channel);
    return static_cast<int>(c * 255.0 + (truncate ? 1e-9 : 0.5)) & 255;
}

} // namespace pipestep
