// SPDX-License-Identifier: MIT
#include "wireframe.h"

#include "cursor.h"
#include "numbertext.h"
#include "wireframelegend.h"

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
    backing.setAlpha(style.paper ? 255 : 200); // on paper a label hides the lines under it
    return backing;
}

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

// The polygons the style fills, each with its flat colour, under every line.
void fillPolygons(QPainter& painter, const Trace& trace, const WindowToDevice& map,
                  const WireframeStyle& style, const WireframeVertices& vertex)
{
    QPolygonF corners;
    painter.setPen(Qt::NoPen);
    for (int p : style.filled) {
        if (p < 0 || p >= trace.polygonCount())
            continue;
        corners.clear();
        for (int k = 0; k < trace.polygonVertexCount(p); ++k)
            corners << map(vertex(p, k));
        const glm::dvec3 c = glm::clamp(trace.polygons[p].colour, 0.0, 1.0);
        painter.setBrush(QColor::fromRgbF(c.r, c.g, c.b));
        painter.drawPolygon(corners);
    }
    painter.setBrush(Qt::NoBrush);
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
        const glm::dvec3 d = shownLight(trace, style, k);
        painter.setPen(lightPen(style));
        const QPointF tip = middle + QPointF(d.x, d.y) * reach;
        drawArrow(painter, middle, tip, 10 * w);
        // With a legend below, its direction is there, clear of the lines, and an arrow too
        // short to see (a light towards the viewer) needs no label of its own.
        if (!style.legendBelow)
            labels.place(painter, (middle + tip) / 2, lightText(trace, style, k));
        else if (QLineF(middle, tip).length() > 10 * w)
            labels.place(painter, (middle + tip) / 2, QStringLiteral("light %1").arg(k + 1));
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
    fillPolygons(painter, trace, map, style, vertex);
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
    const bool normals = drawn && drawsNormals(style, inView.size());
    std::vector<QPointF> allCorners; // on the device, where the legend should not go
    if (drawn)
        drawOutlines(painter, trace, map, style, vertex, inView, allCorners);
    if (normals)
        drawNormals(painter, trace, map, style, vertex, inView);
    if (drawn && (style.statuses || style.legendBelow))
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

// The page's highlighted polygon: its corners on the page, the labels kept off it.
QPolygonF highlightPolygon(const Trace& trace, const Step& step, int highlight,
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
    // A page about shading is about the polygons' colours: they and the lights' arrows fill
    // it, not the window round them.
    const bool shading = step.stage == Stage::Shade && !beyond && !positions.empty();
    if (shading) {
        bounds = extent(positions);
        const QPointF middle(trace.width() / 2.0, trace.height() / 2.0);
        const double reach = 0.3 * std::min(trace.width(), trace.height());
        for (int k = 0; k < trace.lightCount(); ++k) {
            const glm::dvec3 d = trace.viewLights[k].direction;
            bounds = bounds.united(QRectF(middle, middle + QPointF(d.x, d.y) * reach).normalized());
        }
    }
    // A margin for the lights' arrows and the labels round the model.
    if (!style.windowFrame || shading)
        bounds.adjust(-0.08 * bounds.width(), -0.08 * bounds.height(), 0.08 * bounds.width(),
                      0.08 * bounds.height());
    style.seen = bounds;
    // From its Shade step on a polygon is filled with its colour, unless a question open on
    // the page asks it; only visible ones are, so none is where the statuses are counted.
    const int64_t index = Cursor::indexOf(trace, step);
    if (step.stage >= Stage::Shade && index >= 0 && !hidden.anyColour && !hidden.statuses &&
        trace.visiblePolygons.size() <= 20000)
        for (int p : trace.visiblePolygons)
            if (Cursor::shadedAt(trace, index, p) &&
                std::find(hidden.colours.begin(), hidden.colours.end(), p) == hidden.colours.end())
                style.filled.push_back(p);
    style.legendBelow = true;
    QFont font; // a painter's own unless the size names one
    if (size.fontPixels > 0) {
        font = QFont(QStringLiteral("DejaVu Sans"));
        font.setPixelSize(size.fontPixels);
    }
    // Every polygon is in sight, so the legend's rows are known before drawing.
    const double strip = legendStripHeight(
        trace, style, drawsNormals(style, static_cast<size_t>(trace.polygonCount())), font);
    // Small windows (the edge-list lessons use 12 x 10) enlarged.
    const double scale = size.longSide / std::max(bounds.width(), bounds.height());
    QImage image(static_cast<int>(bounds.width() * scale) + 1,
                 static_cast<int>(bounds.height() * scale + strip) + 1, QImage::Format_RGB32);
    image.fill(Qt::white);
    QPainter painter(&image);
    painter.setFont(font);
    const WindowToDevice map{scale, -bounds.topLeft() * scale};
    LabelLayout labels(QRectF(image.rect()), labelBacking(style));
    const QPolygonF corners =
        highlightPolygon(trace, step, highlight, map, size, image.size(), labels);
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
