// SPDX-License-Identifier: MIT
#pragma once

#include "colormap.h"
#include "framebuffer.h"
#include "trace.h"

#include <QFontMetrics>
#include <QImage>
#include <QPainter>

namespace pipestep {

// A range of depths for a heatmap's colours.
struct DepthRange {
    float nearZ = 0.0f;
    float farZ = 1.0f;
    bool empty = true;
};
// The nearest and farthest depth a z-buffer holds.
DepthRange depthRange(const FrameBuffer& buffers);
// The depths a run can write: from the nearest to the farthest vertex of a visible polygon,
// known from the Cull step on. A heatmap keeps it while the run fills in, so a pixel's colour
// means the same depth at every step, without telling what is still to be drawn.
DepthRange drawableDepthRange(const Trace& trace);

// Near is the low end of the colormap, far the high end; where nothing was drawn (depth still
// +infinity) a light checkerboard, as image editors show transparency. `factor` enlarges each
// pixel to a factor x factor square; the checkerboard is the output's, finer than a pixel once
// pixels are large, so an empty pixel never reads as a drawn grey or white one.
QImage depthHeatmap(const FrameBuffer& buffers, DepthRange range, Colormap colormap,
                    int factor = 1);

// One pixel of it; the checkerboard of an empty pixel is taken at (checkerX, checkerY) of the
// output, in squares of `cell`.
QRgb depthColour(float z, DepthRange range, Colormap colormap, int checkerX, int checkerY,
                 int cell = 8);

// The checkerboard's square, in output pixels, where one depth pixel is shown `pixelSize`
// output pixels wide: 8 while pixels are small, then at most half a pixel, so that every
// empty pixel shows both colours.
int emptyCheckerCell(double pixelSize);

// The heatmap with a legend on its right: the colour bar labelled with true z values, and
// the empty swatch.
QImage depthHeatmapWithLegend(const FrameBuffer& buffers, DepthRange range, Colormap colormap);

// The heatmap on paper: `longSide` picture pixels on its longer side (printedpixels.h), a small
// window's with its pixels numbered, and the legend beside it in text of `fontPixels`.
QImage printedDepthHeatmap(const FrameBuffer& buffers, DepthRange range, Colormap colormap,
                           int longSide, int fontPixels);

// The legend alone, in `area`, sized by the painter's font; and the width it needs.
void drawDepthLegend(QPainter& painter, const QRect& area, DepthRange range, Colormap colormap);
// `compact`: the bar and its end values only, for a narrow view.
int depthLegendWidth(const QFontMetrics& metrics, bool compact);
// The least height the legend of that width reads in: its words and a bar a few lines tall.
int depthLegendLeastHeight(const QFontMetrics& metrics, int width);

// Where a legend `width` wide goes beside a heatmap shown at `heatmap` in an `area`: at the
// right, in the larger margin below or above it, at most `most` tall; over the heatmap's corner
// only when neither margin has the legend's `least` height.
QRect depthLegendPlace(QSize area, const QRectF& heatmap, int width, int least, int most);

// The colour of an empty pixel at (x, y) in the checkerboard of squares of `cell`.
QRgb emptyDepthColour(int x, int y, int cell = 8);

} // namespace pipestep
