// SPDX-License-Identifier: MIT
#include "wireframe.h"

#include "cursor.h"
#include "numbertext.h"

#include <QFontMetricsF>
#include <QPainterPath>

#include <algorithm>
#include <cmath>
#include <vector>

namespace pipestep {

void drawArrow(QPainter& painter, QPointF from, QPointF to, double head)
{
    painter.drawLine(from, to);
    const QPointF d = to - from;
    const double length = std::hypot(d.x(), d.y());
    if (length < 1e-6)
        return;
    const QPointF u = d / length, n(-u.y(), u.x());
    QPainterPath tip;
    tip.moveTo(to);
    tip.lineTo(to - u * head + n * head * 0.5);
    tip.lineTo(to - u * head - n * head * 0.5);
    tip.closeSubpath();
    painter.fillPath(tip, painter.pen().color());
}

WireframeSpace wireframeSpace(Stage stage)
{
    switch (stage) {
    case Stage::Input:
        return WireframeSpace::Model;
    case Stage::Transform:
        return WireframeSpace::View;
    default:
        return WireframeSpace::Screen;
    }
}

const std::vector<glm::dvec3>& wireframePositions(const Trace& trace, WireframeSpace space)
{
    switch (space) {
    case WireframeSpace::Model:
        return trace.scene->vertices;
    case WireframeSpace::View:
        return trace.viewVertices;
    case WireframeSpace::Screen:
        break;
    }
    return trace.screenVertices;
}

namespace {
QRectF extent(const std::vector<glm::dvec3>& positions)
{
    double minX = positions[0].x, maxX = minX, minY = positions[0].y, maxY = minY;
    for (const glm::dvec3& p : positions) {
        minX = std::min(minX, p.x);
        maxX = std::max(maxX, p.x);
        minY = std::min(minY, p.y);
        maxY = std::max(maxY, p.y);
    }
    return QRectF(QPointF(minX, minY), QPointF(maxX, maxY));
}
} // namespace

QRectF wireframeBounds(const Trace& trace, WireframeSpace space)
{
    QRectF bounds(0, 0, trace.width(), trace.height());
    const auto& positions = wireframePositions(trace, space);
    if (space == WireframeSpace::Screen || positions.empty())
        return bounds; // on the screen the window is what counts
    return bounds.united(extent(positions));
}

QColor labelBacking(const WireframeStyle& style)
{
    QColor backing = style.background;
    backing.setAlpha(200);
    return backing;
}

namespace {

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

// What each line means, in the corner of the part in sight that has fewest of the polygons'
// corners under it, kept clear of the labels drawn after it: the statuses the trace has, and
// the normals when they are drawn.
void drawLegend(QPainter& painter, const Trace& trace, const WireframeStyle& style, bool normals,
                const std::vector<QPointF>& corners, LabelLayout& labels)
{
    std::vector<PolygonStatus> shown{PolygonStatus::Visible, PolygonStatus::Culled};
    for (PolygonStatus s : {PolygonStatus::Degenerate, PolygonStatus::Clipped})
        if (trace.statusCount(s) > 0)
            shown.push_back(s);
    const QRectF bounds = labels.bounds();
    const int rows = static_cast<int>(shown.size()) + (normals ? 1 : 0);
    const double pad = 4;
    // In a smaller font where a narrow view has not the width for its words.
    QFont font = painter.font();
    double line = 0, sample = 0, wide = 0;
    for (;;) {
        const QFontMetricsF metrics(font);
        line = metrics.height();
        sample = 3 * line;
        wide = 0;
        for (PolygonStatus s : shown)
            wide = std::max(wide, metrics.horizontalAdvance(legendText(s)));
        if (normals)
            wide = std::max(wide, metrics.horizontalAdvance(QStringLiteral("unit normal")));
        if (pad * 5 + sample + wide <= bounds.width() || !shrinkFont(font, 5))
            break;
    }
    const QSizeF size(pad * 3 + sample + wide, pad * 2 + rows * line);
    const double left = bounds.left() + pad, right = bounds.right() - pad - size.width();
    const double top = bounds.top() + pad, bottom = bounds.bottom() - pad - size.height();
    QRectF box;
    int fewest = -1;
    for (const QPointF& place :
         {QPointF(left, bottom), QPointF(right, bottom), QPointF(left, top), QPointF(right, top)}) {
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
    auto row = [&](const QString& text) {
        painter.setPen(ink);
        painter.drawText(QRectF(box.left() + 2 * pad + sample, y, wide, line),
                         Qt::AlignLeft | Qt::AlignVCenter, text);
        labels.note(text);
        y += line;
    };
    for (PolygonStatus s : shown) {
        painter.setPen(outlinePen(s, style));
        painter.drawLine(QPointF(box.left() + pad, y + line / 2),
                         QPointF(box.left() + pad + sample, y + line / 2));
        row(legendText(s));
    }
    if (normals) {
        painter.setPen(QPen(QColor(255, 120, 200), style.lineWidth));
        drawArrow(painter, QPointF(box.left() + pad, y + line / 2),
                  QPointF(box.left() + pad + sample, y + line / 2), 5 * style.lineWidth);
        row(QStringLiteral("unit normal"));
    }
    painter.restore();
    labels.reserve(box);
}

} // namespace

namespace {

// The vertices a wireframe draws, in the space its style names, through `map`.
struct WireframeVertices {
    const Trace& trace;
    const std::vector<glm::dvec3>& positions;
    const glm::dvec3& operator()(int p, int k) const
    {
        return positions[trace.scene->vertexIndex(p, k)];
    }
};

// The polygons that are not drawn first, the visible ones over them: where a culled back face
// shares an edge with a front face, the edge shows as the front face's. Their corners on the
// device go into `allCorners` (with statuses), where the legend should not go.
void drawOutlines(QPainter& painter, const Trace& trace, const WindowToDevice& map,
                  const WireframeStyle& style, const WireframeVertices& vertex,
                  const std::vector<int>& inView, std::vector<QPointF>& allCorners)
{
    QPolygonF corners;
    if (style.statuses)
        allCorners.reserve(inView.size() * 3);
    for (const bool visiblePass : {false, true}) {
        for (int p : inView) {
            const PolygonStatus status = trace.polygons[p].status;
            const bool visible = !style.statuses || status == PolygonStatus::Visible;
            if (visible != visiblePass)
                continue;
            painter.setPen(outlinePen(status, style));
            corners.clear();
            for (int k = 0; k < trace.polygonVertexCount(p); ++k)
                corners << map(vertex(p, k));
            painter.drawPolygon(corners);
            if (style.statuses)
                allCorners.insert(allCorners.end(), corners.begin(), corners.end());
        }
    }
}

// Each unit normal from the polygon's middle; n.z < 0 points at the viewer, so a face turned
// to the viewer shows a short arrow and one seen side-on a long one.
void drawNormals(QPainter& painter, const Trace& trace, const WindowToDevice& map,
                 const WireframeStyle& style, const WireframeVertices& vertex,
                 const std::vector<int>& inView)
{
    const double w = style.lineWidth;
    const double length = 24.0 * w;
    for (int p : inView) {
        const PolygonRecord& record = trace.polygons[p];
        if (record.status == PolygonStatus::Degenerate)
            continue;
        glm::dvec3 middle(0.0f);
        const int count = trace.polygonVertexCount(p);
        for (int k = 0; k < count; ++k)
            middle += vertex(p, k) / static_cast<double>(count);
        painter.setPen(QPen(record.status == PolygonStatus::Visible ? QColor(255, 120, 200)
                                                                    : QColor(255, 120, 200, 90),
                            w));
        const QPointF from = map(middle);
        drawArrow(painter, from,
                  from + QPointF(record.unitNormal().x, record.unitNormal().y) * length, 5 * w);
    }
}

// The lights, as arrows from the middle of the window towards them: as the world has them at
// the input, turned by V from stage 1 on. Labelled half way along, clear of the polygons'
// labels at the ends. (A question asks the direction after V: the world's, before it, is the
// scene's own.)
void drawLights(QPainter& painter, const Trace& trace, const WindowToDevice& map,
                const WireframeStyle& style, LabelLayout& labels)
{
    const double w = style.lineWidth;
    const QPointF middle = map(QPointF(trace.width() / 2.0, trace.height() / 2.0));
    const double reach = 0.3 * std::min(trace.width(), trace.height()) * map.scale;
    for (int k = 0; k < trace.lightCount(); ++k) {
        const glm::dvec3 world = trace.lights[k].direction;
        const glm::dvec3 d = style.space == WireframeSpace::Model ? world / glm::length(world)
                                                                  : trace.viewLights[k].direction;
        painter.setPen(QPen(style.paper ? QColor(170, 120, 0) : QColor(255, 220, 60), w * 2));
        const QPointF tip = middle + QPointF(d.x, d.y) * reach;
        drawArrow(painter, middle, tip, 10 * w);
        const bool hidden = style.space != WireframeSpace::Model &&
                            std::find(style.hiddenLights.begin(), style.hiddenLights.end(), k) !=
                                style.hiddenLights.end();
        labels.place(painter, (middle + tip) / 2,
                     hidden ? QStringLiteral("light %1 (?, ?, ?)").arg(k + 1)
                            : QStringLiteral("light %1 %2").arg(k + 1).arg(vectorText(d)));
    }
}

} // namespace

bool drawWireframe(QPainter& painter, const Trace& trace, const WindowToDevice& map,
                   const WireframeStyle& style, int limit, LabelLayout* labels)
{
    LabelLayout own(painter.viewport(), labelBacking(style));
    if (!labels)
        labels = &own;
    const double w = style.lineWidth;
    const WireframeVertices vertex{trace, wireframePositions(trace, style.space)};
    painter.save();
    painter.setRenderHint(QPainter::Antialiasing, true);
    // The window, where the pipeline will draw: before the fit the scene may be far from it.
    const QRectF window(map(QPointF(0, 0)), map(QPointF(trace.width(), trace.height())));
    if (style.windowFrame)
        painter.fillRect(window, style.background);
    if (style.space != WireframeSpace::Screen && style.windowFrame) {
        painter.setPen(QPen(style.paper ? Qt::black : Qt::white, w, Qt::DotLine));
        painter.drawRect(window);
    }

    // Which polygons are in sight, and whether there are few enough to draw.
    std::vector<int> inView;
    const QRectF near = style.seen.adjusted(-64, -64, 64, 64);
    for (int p = 0; p < trace.polygonCount() && static_cast<int>(inView.size()) <= limit; ++p) {
        const glm::dvec3& v = vertex(p, 0);
        if (near.contains(QPointF(v.x, v.y)))
            inView.push_back(p);
    }
    const bool drawn = static_cast<int>(inView.size()) <= limit;
    const bool normals = drawn && style.normals && style.statuses && inView.size() <= 3000;
    std::vector<QPointF> allCorners; // on the device, where the legend should not go
    if (drawn)
        drawOutlines(painter, trace, map, style, vertex, inView, allCorners);
    if (normals)
        drawNormals(painter, trace, map, style, vertex, inView);
    if (drawn && style.statuses)
        drawLegend(painter, trace, style, normals, allCorners, *labels);
    // Labelled after the polygons, so that no line crosses its words.
    if (style.space != WireframeSpace::Screen && style.windowFrame) {
        painter.setPen(style.paper ? Qt::black : Qt::white);
        labels->place(painter, window.topLeft(),
                      QStringLiteral("the %1 x %2 window").arg(trace.width()).arg(trace.height()));
    }
    drawLights(painter, trace, map, style, *labels);
    painter.restore();
    if (labels == &own)
        own.paint(painter);
    return drawn;
}

namespace {

// The page's highlighted polygon: its corners on the page, the labels kept off it, and
// filled with its colour from its own Shade step on, under the lines and the legend.
QPolygonF highlightPolygon(QPainter& painter, const Trace& trace, const Step& step, int highlight,
                           const WindowToDevice& map, const PrintSize& size, QSize page,
                           LabelLayout& labels)
{
    QPolygonF corners;
    if (highlight < 0 || highlight >= trace.polygonCount())
        return corners;
    const auto& positions = wireframePositions(trace, wireframeSpace(step.stage));
    for (int k = 0; k < trace.polygonVertexCount(highlight); ++k)
        corners << map(positions[trace.scene->vertexIndex(highlight, k)]);
    // Its outline is what the page is about: no label over it, while there is room
    // beside it; a large one keeps at least its edges clear.
    const QRectF box = corners.boundingRect();
    if (box.width() * box.height() < 0.4 * page.width() * page.height()) {
        labels.reserve(box);
    } else {
        const double spacing = 16.0 * size.lineWidth;
        for (qsizetype k = 0; k < corners.size(); ++k) {
            const QPointF a = corners[k], b = corners[(k + 1) % corners.size()];
            const int pieces = std::max(1, static_cast<int>(QLineF(a, b).length() / spacing));
            for (int i = 0; i <= pieces; ++i) {
                const QPointF p = a + (b - a) * (static_cast<double>(i) / pieces);
                labels.reserve(
                    QRectF(p - QPointF(spacing / 2, spacing / 2), QSizeF(spacing, spacing)));
            }
        }
    }
    // Filled with its colour from its own Shade step on, under the lines and the legend.
    const PolygonRecord& record = trace.polygons[highlight];
    const int64_t index = Cursor::indexOf(trace, step);
    if (record.status == PolygonStatus::Visible && index >= 0 &&
        Cursor::shadedAt(trace, index, highlight)) {
        const glm::dvec3 c = record.colour;
        painter.setRenderHint(QPainter::Antialiasing, true);
        painter.setPen(Qt::NoPen);
        painter.setBrush(QColor::fromRgbF(c.r, c.g, c.b));
        painter.drawPolygon(corners);
        painter.setBrush(Qt::NoBrush);
    }
    return corners;
}

} // namespace

QImage wireframeImage(const Trace& trace, const Step& step, int highlight,
                      const WireframeHidden& hidden, const PrintSize& size)
{
    WireframeStyle style;
    style.space = wireframeSpace(step.stage);
    style.statuses = step.stage >= Stage::Cull && !hidden.statuses;
    style.hiddenLights = hidden.lights;
    style.paper = true;
    style.background = QColor(250, 250, 250);
    style.lineWidth = size.lineWidth;
    style.windowFrame = style.space == WireframeSpace::Screen;
    const auto& positions = wireframePositions(trace, style.space);
    const QRectF window(0, 0, trace.width(), trace.height());
    QRectF bounds = style.windowFrame || positions.empty() ? wireframeBounds(trace, style.space)
                                                           : extent(positions);
    // On the screen, polygons beyond the window too: a page about clipping shows them.
    const bool beyond =
        style.windowFrame && !positions.empty() && !window.contains(extent(positions));
    if (beyond)
        bounds = bounds.united(extent(positions));
    // A margin for the lights' arrows and the labels round the model.
    if (!style.windowFrame)
        bounds.adjust(-0.08 * bounds.width(), -0.08 * bounds.height(), 0.08 * bounds.width(),
                      0.08 * bounds.height());
    style.seen = bounds;
    // Small windows (the edge-list lessons use 12 x 10) enlarged.
    const double scale = size.longSide / std::max(bounds.width(), bounds.height());
    QImage image(static_cast<int>(bounds.width() * scale) + 1,
                 static_cast<int>(bounds.height() * scale) + 1, QImage::Format_RGB32);
    image.fill(Qt::white);
    QPainter painter(&image);
    if (size.fontPixels > 0) {
        QFont font(QStringLiteral("DejaVu Sans"));
        font.setPixelSize(size.fontPixels);
        painter.setFont(font);
    }
    const WindowToDevice map{scale, -bounds.topLeft() * scale};
    LabelLayout labels(QRectF(image.rect()), labelBacking(style));
    const QPolygonF corners =
        highlightPolygon(painter, trace, step, highlight, map, size, image.size(), labels);
    drawWireframe(painter, trace, map, style, 20000, &labels);
    if (beyond) {
        painter.setRenderHint(QPainter::Antialiasing, true);
        painter.setBrush(Qt::NoBrush);
        painter.setPen(QPen(Qt::black, size.lineWidth, Qt::DotLine));
        const QRectF frame(map(window.topLeft()), map(window.bottomRight()));
        painter.drawRect(frame);
        labels.place(painter, frame.topLeft(),
                     QStringLiteral("the %1 x %2 window").arg(trace.width()).arg(trace.height()));
    }
    if (!corners.isEmpty()) {
        painter.setRenderHint(QPainter::Antialiasing, true);
        painter.setBrush(Qt::NoBrush);
        painter.setPen(QPen(QColor(230, 150, 0), 3 * size.lineWidth));
        painter.drawPolygon(corners);
    }
    labels.paint(painter);
    return image;
}

QString vectorText(glm::dvec3 v)
{
    return QStringLiteral("(%1, %2, %3)")
        .arg(QString::fromStdString(fixedText(v.x, 2)), QString::fromStdString(fixedText(v.y, 2)),
             QString::fromStdString(fixedText(v.z, 2)));
}

} // namespace pipestep
