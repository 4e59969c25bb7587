// SPDX-License-Identifier: MIT
#pragma once

#include <QImage>
#include <QSize>

namespace pipestep {

// A window's pixels on paper: each pixel a sharp square of a whole number of the picture's
// pixels; a small window's also with the lines between its pixels and their x and y numbers in
// a margin, so that a student finds pixel (6, 7) on the page as in the window.
struct PrintedPixels {
    // Picture pixels per window pixel; 0: a window too large for two, made the picture's size
    // smoothly.
    int factor = 1;
    bool grid = false; // lines and numbers
};
PrintedPixels printedPixels(QSize window, int longSide);

// `enlarged` is the window's picture made `factor` times larger (or the window's own, for a
// factor of 0, then made `longSide` long); with a grid, framed by the numbers in `fontPixels`.
QImage printedPicture(const QImage& enlarged, const PrintedPixels& how, int longSide,
                      int fontPixels);

// A picture of one pixel per window pixel (the image, a difference) made so.
QImage printedWindowPicture(const QImage& onePerPixel, int longSide, int fontPixels);

} // namespace pipestep
