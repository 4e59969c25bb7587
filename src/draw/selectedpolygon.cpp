// SPDX-License-Identifier: MIT
#include "selectedpolygon.h"

#include "numbertext.h"

#include <QPainter>
#include <QPolygonF>

#include <cmath>

namespace pipestep {

void drawSelectedPolygon(QPainter& painter, const Trace& trace, int polygon, WireframeSpace space,
                         const WindowToDevice& map, const SelectionStyle& style,
                         LabelLayout& labels)
{
    const int count = trace.polygonVertexCount(polygon);
    const std::vector<glm::dvec3>& positions = wireframePositions(trace, space);
    QPolygonF outline;
    glm::dvec3 centroid(0.0);
    for (int k = 0; k < count; ++k) {
        const glm::dvec3& v = positions[trace.scene->vertexIndex(polygon, k)];
        outline << map(v);
        centroid += v / static_cast<double>(count);
    }
    const double w = style.lineWidth;
    painter.setPen(QPen(QColor(255, 235, 0), w * 2.5));
    painter.drawPolygon(outline);
    if (!style.winding)
        return;
    painter.setPen(QPen(QColor(255, 235, 0), w * 1.5));
    const QPointF c = map(centroid);
    for (int k = 0; k < count; ++k) {
        const QPointF a = outline[k], b = outline[(k + 1) % count];
        drawArrow(painter, a + (b - a) * 0.35, a + (b - a) * 0.65, 9 * w);
        const QPointF out = a - c;
        const double length = std::max(1.0, std::hypot(out.x(), out.y()));
        labels.place(painter, a + out / length * 14, QString("v%1").arg(k + 1), true);
    }
    const glm::dvec3 n = trace.polygons[polygon].unitNormal();
    if (!style.normalKnown || n == glm::dvec3(0.0))
        return;
    painter.setPen(QPen(QColor(255, 120, 200), w * 2));
    const QPointF tip = c + QPointF(n.x, n.y) * style.normalLength;
    drawArrow(painter, c, tip, 9 * w);
    labels.place(painter, tip,
                 style.normalHidden ? QStringLiteral("n^ (?, ?, ?)")
                                    : QStringLiteral("n^ %1").arg(vectorText(n)));
}

} // namespace pipestep
