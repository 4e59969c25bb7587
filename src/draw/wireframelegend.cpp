// SPDX-License-Identifier: MIT
#include "wireframelegend.h"

#include "labellayout.h"

#include <QFontMetricsF>

#include <algorithm>
#include <cmath>
#include <vector>

namespace pipestep {

// The pen of a polygon's outline: each status its own colour and dash, so a culled polygon
// reads as culled on a projector and in greyscale print alike.
QPen outlinePen(PolygonStatus status, const WireframeStyle& style)
{
    const double w = style.lineWidth;
    if (!style.statuses || status == PolygonStatus::Visible)
        return QPen(style.paper ? QColor(40, 40, 40) : QColor(235, 235, 235), w);
    if (status == PolygonStatus::Culled) {
        QPen pen(style.paper ? QColor(30, 100, 220) : QColor(70, 150, 255), w);
        pen.setDashPattern({4, 3});
        return pen;
    }
    if (status == PolygonStatus::Degenerate)
        return QPen(style.paper ? QColor(200, 110, 0) : QColor(255, 170, 50), w * 1.5, Qt::DotLine);
    return QPen(style.paper ? QColor(200, 40, 40) : QColor(255, 90, 90), w, Qt::DashDotLine);
}

QPen lightPen(const WireframeStyle& style)
{
    return QPen(style.paper ? QColor(170, 120, 0) : QColor(255, 220, 60), style.lineWidth * 2);
}

namespace {
bool lightHidden(const WireframeStyle& style, int k)
{
    return style.space != WireframeSpace::Model &&
           std::find(style.hiddenLights.begin(), style.hiddenLights.end(), k) !=
               style.hiddenLights.end();
}
} // namespace

// A light's direction as the drawing shows it: the world's at the input, after V from stage 1.
glm::dvec3 shownLight(const Trace& trace, const WireframeStyle& style, int k)
{
    const glm::dvec3 world = trace.lights[k].direction;
    return style.space == WireframeSpace::Model ? world / glm::length(world)
                                                : trace.viewLights[k].direction;
}

QString lightText(const Trace& trace, const WireframeStyle& style, int k)
{
    return lightHidden(style, k) ? QStringLiteral("light %1 (?, ?, ?)").arg(k + 1)
                                 : QStringLiteral("light %1 %2")
                                       .arg(k + 1)
                                       .arg(vectorText(shownLight(trace, style, k)));
}

// Normals are drawn where the statuses are, while there are few enough to tell apart.
bool drawsNormals(const WireframeStyle& style, size_t inView)
{
    return style.normals && style.statuses && inView <= 3000;
}

namespace {

QString legendText(PolygonStatus status)
{
    switch (status) {
    case PolygonStatus::Visible:
        return QStringLiteral("visible (n.z <= 0)");
    case PolygonStatus::Culled:
        return QStringLiteral("culled (n.z > 0)");
    case PolygonStatus::Degenerate:
        return QStringLiteral("degenerate (no normal)");
    case PolygonStatus::Clipped:
        break;
    }
    return QStringLiteral("clipped (outside the window)");
}

// One line of the legend: a polygon status's pen, the unit normals' arrow or a light's.
struct LegendRow {
    enum class Kind { Status, Normal, Light } kind;
    PolygonStatus status = PolygonStatus::Visible;
    QString text;
};

// The statuses the trace has (when they are drawn), the normals when they are drawn, and on a
// legend of its own the lights.
std::vector<LegendRow> legendRows(const Trace& trace, const WireframeStyle& style, bool normals)
{
    std::vector<LegendRow> rows;
    if (style.statuses) {
        std::vector<PolygonStatus> shown{PolygonStatus::Visible, PolygonStatus::Culled};
        for (PolygonStatus s : {PolygonStatus::Degenerate, PolygonStatus::Clipped})
            if (trace.statusCount(s) > 0)
                shown.push_back(s);
        for (PolygonStatus s : shown)
            rows.push_back({LegendRow::Kind::Status, s, legendText(s)});
    }
    if (normals)
        rows.push_back({LegendRow::Kind::Normal, {}, QStringLiteral("unit normal")});
    if (style.legendBelow)
        for (int k = 0; k < trace.lightCount(); ++k)
            rows.push_back({LegendRow::Kind::Light, {}, lightText(trace, style, k)});
    return rows;
}

constexpr double kLegendPad = 4;

} // namespace

// What each line means, kept clear of the labels drawn after it: under the drawing, or in the
// corner of the part in sight that has fewest of the polygons' corners under it.
void drawLegend(QPainter& painter, const Trace& trace, const WireframeStyle& style, bool normals,
                const std::vector<QPointF>& corners, LabelLayout& labels)
{
    const std::vector<LegendRow> rows = legendRows(trace, style, normals);
    if (rows.empty())
        return;
    const QRectF bounds = labels.bounds();
    const double pad = kLegendPad;
    // In a smaller font where a narrow view has not the width for its words.
    QFont font = painter.font();
    double line = 0, sample = 0, wide = 0;
    for (;;) {
        const QFontMetricsF metrics(font);
        line = metrics.height();
        sample = 3 * line;
        wide = 0;
        for (const LegendRow& r : rows)
            wide = std::max(wide, metrics.horizontalAdvance(r.text));
        if (pad * 5 + sample + wide <= bounds.width() || !shrinkFont(font, 5))
            break;
    }
    const QSizeF size(pad * 3 + sample + wide, pad * 2 + static_cast<double>(rows.size()) * line);
    const double left = bounds.left() + pad, right = bounds.right() - pad - size.width();
    const double top = bounds.top() + pad, bottom = bounds.bottom() - pad - size.height();
    QRectF box(QPointF(left, bottom), size);
    int fewest = -1;
    for (const QPointF& place :
         {QPointF(left, bottom), QPointF(right, bottom), QPointF(left, top), QPointF(right, top)}) {
        if (style.legendBelow)
            break;
        const QRectF candidate(place, size);
        const int under =
            static_cast<int>(std::count_if(corners.begin(), corners.end(), [&](const QPointF& p) {
                return candidate.contains(p);
            }));
        if (fewest < 0 || under < fewest) {
            box = candidate;
            fewest = under;
        }
    }
    painter.save();
    painter.setFont(font);
    painter.setRenderHint(QPainter::Antialiasing, false);
    painter.fillRect(box, labelBacking(style));
    painter.setRenderHint(QPainter::Antialiasing, true);
    const QColor ink = style.paper ? QColor(20, 20, 20) : QColor(235, 235, 235);
    double y = box.top() + pad;
    for (const LegendRow& r : rows) {
        const QPointF from(box.left() + pad, y + line / 2),
            to(box.left() + pad + sample, y + line / 2);
        switch (r.kind) {
        case LegendRow::Kind::Status:
            painter.setPen(outlinePen(r.status, style));
            painter.drawLine(from, to);
            break;
        case LegendRow::Kind::Normal:
            painter.setPen(QPen(QColor(255, 120, 200), style.lineWidth));
            drawArrow(painter, from, to, 5 * style.lineWidth);
            break;
        case LegendRow::Kind::Light:
            painter.setPen(lightPen(style));
            drawArrow(painter, from, to, 10 * style.lineWidth);
            break;
        }
        painter.setPen(ink);
        painter.drawText(QRectF(box.left() + 2 * pad + sample, y, wide, line),
                         Qt::AlignLeft | Qt::AlignVCenter, r.text);
        labels.note(r.text);
        y += line;
    }
    painter.restore();
    labels.reserve(box);
}

// The height of the strip a legend below the drawing takes, in the painter's font.
double legendStripHeight(const Trace& trace, const WireframeStyle& style, bool normals,
                         const QFont& font)
{
    const size_t rows = legendRows(trace, style, normals).size();
    return rows == 0 ? 0.0
                     : 3 * kLegendPad + static_cast<double>(rows) * QFontMetricsF(font).height();
}

} // namespace pipestep
