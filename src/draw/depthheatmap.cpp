// SPDX-License-Identifier: MIT
#include "depthheatmap.h"

#include "colourimage.h"
#include "numbertext.h"
#include "printedpixels.h"

#include <QFont>
#include <QFontMetrics>
#include <QPainter>

#include <algorithm>
#include <cmath>

namespace pipestep {

namespace {

// Ticks at 1, 2 or 5 times a power of ten, so the legend reads in round numbers.
std::vector<double> niceTicks(double low, double high)
{
    std::vector<double> ticks;
    const double span = high - low;
    if (!(span > 0))
        return {low};
    const double rough = span / 5;
    const double power = std::pow(10.0, std::floor(std::log10(rough)));
    double step = power;
    for (double m : {1.0, 2.0, 5.0, 10.0})
        if (m * power >= rough) {
            step = m * power;
            break;
        }
    for (double t = std::ceil(low / step) * step; t <= high + 1e-9 * span; t += step)
        ticks.push_back(std::abs(t) < 1e-12 * step ? 0.0 : t);
    return ticks;
}

} // namespace

DepthRange depthRange(const FrameBuffer& buffers)
{
    DepthRange range;
    for (float z : buffers.depth) {
        if (!std::isfinite(z))
            continue;
        if (range.empty) {
            range = {z, z, false};
        } else {
            range.nearZ = std::min(range.nearZ, z);
            range.farZ = std::max(range.farZ, z);
        }
    }
    return range;
}

DepthRange drawableDepthRange(const Trace& trace)
{
    DepthRange range;
    for (int p : trace.visiblePolygons)
        for (int k = 0; k < trace.polygonVertexCount(p); ++k) {
            const float z = static_cast<float>(trace.screenVertex(p, k).z);
            if (range.empty)
                range = {z, z, false};
            range.nearZ = std::min(range.nearZ, z);
            range.farZ = std::max(range.farZ, z);
        }
    return range;
}

QRgb emptyDepthColour(int x, int y, int cell)
{
    return ((x / cell + y / cell) % 2) ? qRgb(204, 204, 204) : qRgb(238, 238, 238);
}

int emptyCheckerCell(double pixelSize)
{
    if (pixelSize < 2)
        return 8;
    return std::clamp(static_cast<int>(pixelSize / 2), 1, 8);
}

QRgb depthColour(float z, DepthRange range, Colormap colormap, int checkerX, int checkerY, int cell)
{
    if (!std::isfinite(z))
        return emptyDepthColour(checkerX, checkerY, cell);
    const float span = range.farZ - range.nearZ;
    return colormapColour(colormap, span > 0 ? (z - range.nearZ) / span : 0.0f);
}

QImage depthHeatmap(const FrameBuffer& buffers, DepthRange range, Colormap colormap, int factor)
{
    factor = std::max(1, factor);
    const int cell = emptyCheckerCell(factor);
    QImage image(buffers.width * factor, buffers.height * factor, QImage::Format_RGB32);
    for (int j = 0; j < image.height(); ++j) {
        auto* line = reinterpret_cast<QRgb*>(image.scanLine(j));
        const size_t row = static_cast<size_t>(j / factor) * buffers.width;
        for (int i = 0; i < image.width(); ++i)
            line[i] = depthColour(buffers.depth[row + i / factor], range, colormap, i, j, cell);
    }
    return image;
}

int depthLegendWidth(const QFontMetrics& metrics, bool compact)
{
    const int pad = metrics.height() * 2 / 3, bar = metrics.height() * 3 / 2;
    if (compact)
        return metrics.height() + 6 + metrics.horizontalAdvance(QStringLiteral("-0000.0")) + pad;
    return std::max(metrics.horizontalAdvance(QStringLiteral("near -0000.00")),
                    metrics.horizontalAdvance(QStringLiteral("empty (+inf)")) + bar) +
           bar + 2 * pad;
}

int depthLegendLeastHeight(const QFontMetrics& metrics, int width)
{
    // As drawDepthLegend() lays it out, with a bar of two lines (compact) or three.
    const int line = metrics.height();
    if (width < depthLegendWidth(metrics, false))
        return 4 + line + 4 + line / 2 + 2 * line + line / 2 + 2 + 4 + line + 4;
    const int pad = line * 2 / 3;
    return pad + 2 * line + 4 + line / 2 + 3 * line + line + 4 + line / 2 + pad + line + pad;
}

void drawDepthLegend(QPainter& painter, const QRect& area, DepthRange range, Colormap colormap)
{
    // Top to bottom: the title, the far label, the bar (far at the top, as a value axis runs
    // upwards), the near label, the empty swatch. Sizes follow the painter's font, so the
    // legend grows with presentation fonts; where there is no room for the words, only the
    // bar and its numbers.
    const QFontMetrics metrics(painter.font());
    const bool compact = area.width() < depthLegendWidth(metrics, false);
    const int line = metrics.height(), pad = compact ? 4 : line * 2 / 3;
    const int bar = compact ? line : line * 3 / 2, swatch = line;
    const int left = area.left() + pad;
    painter.save();
    painter.fillRect(area, Qt::white);
    painter.setPen(Qt::black);
    painter.drawText(left, area.top() + pad + metrics.ascent(),
                     compact ? QStringLiteral("z") : QStringLiteral("depth z"));
    // The numbers at the bar's ends stand half a line beyond it: the words above and below
    // keep clear of them by that much more.
    const int top = area.top() + pad + (compact ? 1 : 2) * line + 4 + line / 2;
    // Compact, the near value sits half a line below the bar's end: room for it too.
    const int bottom =
        area.bottom() - pad - swatch - pad - (compact ? line / 2 + 2 : line + 4 + line / 2);
    if (range.empty) {
        painter.drawText(left, top + metrics.ascent(),
                         compact ? QStringLiteral("none") : QStringLiteral("nothing drawn"));
    } else {
        if (!compact) {
            painter.drawText(left, area.top() + pad + line + metrics.ascent(),
                             QStringLiteral("far %1").arg(
                                 QString::fromStdString(significantText(range.farZ, 6))));
            painter.drawText(left, bottom + 4 + line / 2 + metrics.ascent(),
                             QStringLiteral("near %1").arg(
                                 QString::fromStdString(significantText(range.nearZ, 6))));
        }
        for (int y = top; y <= bottom; ++y) {
            const float t = bottom > top ? static_cast<float>(bottom - y) / (bottom - top) : 0;
            painter.setPen(QColor(colormapColour(colormap, t)));
            painter.drawLine(left, y, left + bar - 1, y);
        }
        painter.setPen(Qt::black);
        painter.drawRect(left, top, bar - 1, bottom - top);
        auto yOf = [&](double z) {
            const double span = range.farZ - range.nearZ;
            return span > 0 ? bottom - (z - range.nearZ) / span * (bottom - top) : bottom;
        };
        const std::vector<double> ticks = compact ? std::vector<double>{range.nearZ, range.farZ}
                                                  : niceTicks(range.nearZ, range.farZ);
        for (double z : ticks) {
            const int y = static_cast<int>(std::lround(yOf(z)));
            painter.drawLine(left + bar, y, left + bar + 4, y);
            painter.drawText(
                left + bar + 6, y + metrics.ascent() / 2,
                QString::fromStdString(significantText(static_cast<float>(z), compact ? 4 : 6)));
        }
    }
    const int swatchTop = area.bottom() - pad - swatch;
    for (int y = 0; y < swatch; y += 8)
        for (int x = 0; x < bar; x += 8)
            painter.fillRect(left + x, swatchTop + y, std::min(8, bar - x), std::min(8, swatch - y),
                             QColor(emptyDepthColour(x, y)));
    painter.drawRect(left, swatchTop, bar - 1, swatch - 1);
    painter.drawText(left + bar + 6, swatchTop + metrics.ascent(),
                     compact ? QStringLiteral("inf") : QStringLiteral("empty (+inf)"));
    painter.restore();
}

namespace {
// A heatmap with its legend on the right in `font`, at least `leastHeight` tall.
QImage withLegend(const QImage& heatmap, DepthRange range, Colormap colormap, const QFont& font,
                  int leastHeight)
{
    const int legendWidth = depthLegendWidth(QFontMetrics(font), false);
    const int height = std::max(heatmap.height(), leastHeight);
    QImage image(heatmap.width() + legendWidth, height, QImage::Format_RGB32);
    image.fill(Qt::white);
    QPainter painter(&image);
    painter.drawImage(0, 0, heatmap);
    painter.setFont(font);
    drawDepthLegend(painter, QRect(heatmap.width(), 0, legendWidth, height), range, colormap);
    return image;
}
} // namespace

QImage depthHeatmapWithLegend(const FrameBuffer& buffers, DepthRange range, Colormap colormap)
{
    // A small window's map as large as its legend, in sharp squares: on a slide it is the map
    // that is read.
    const QImage heatmap = depthHeatmap(buffers, range, colormap,
                                        enlargement(QSize(buffers.width, buffers.height), 220));
    QFont font(QStringLiteral("DejaVu Sans"));
    font.setPixelSize(13);
    return withLegend(heatmap, range, colormap, font, 220);
}

QImage printedDepthHeatmap(const FrameBuffer& buffers, DepthRange range, Colormap colormap,
                           int longSide, int fontPixels)
{
    const PrintedPixels how = printedPixels(QSize(buffers.width, buffers.height), longSide);
    const QImage heatmap = printedPicture(
        depthHeatmap(buffers, range, colormap, std::max(1, how.factor)), how, longSide, fontPixels);
    QFont font(QStringLiteral("DejaVu Sans"));
    font.setPixelSize(fontPixels);
    const QFontMetrics metrics(font);
    return withLegend(heatmap, range, colormap, font,
                      depthLegendLeastHeight(metrics, depthLegendWidth(metrics, false)));
}

QRect depthLegendPlace(QSize area, const QRectF& heatmap, int width, int least, int most)
{
    const int below = area.height() - static_cast<int>(std::ceil(heatmap.bottom())) - 2;
    const int above = static_cast<int>(std::floor(heatmap.top())) - 2;
    const int tall =
        std::clamp(std::max(below, above), least, std::max(least, std::min(area.height(), most)));
    const int top = below >= above ? area.height() - tall : std::max(0, above - tall);
    return QRect(area.width() - width, top, width, tall);
}

} // namespace pipestep
