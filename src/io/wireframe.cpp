#include "wireframe.h"

#include "numbertext.h"

#include <QPainterPath>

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

bool drawWireframe(QPainter& painter, const Trace& trace, const WindowToDevice& map,
                   const WireframeStyle& style, int limit)
{
    const double w = style.lineWidth;
    painter.save();
    painter.setRenderHint(QPainter::Antialiasing, true);
    painter.fillRect(QRectF(map(QPointF(0, 0)), map(QPointF(trace.width(), trace.height()))),
                     style.background);

    // Which polygons are in sight, and whether there are few enough to draw.
    std::vector<int> inView;
    const QRectF near = style.seen.adjusted(-64, -64, 64, 64);
    for (int p = 0; p < trace.polygonCount() && static_cast<int>(inView.size()) <= limit; ++p) {
        const glm::vec3& v = trace.screenVertex(p, 0);
        if (near.contains(QPointF(v.x, v.y)))
            inView.push_back(p);
    }
    const bool drawn = static_cast<int>(inView.size()) <= limit;
    if (drawn) {
        for (int p : inView) {
            const PolygonStatus status = trace.polygons[p].status;
            QPen pen(QColor(200, 200, 200), w * 0.8);
            if (style.statuses && status == PolygonStatus::Culled)
                pen = QPen(QColor(90, 140, 200), w * 0.8, Qt::DashLine);
            else if (style.statuses && status == PolygonStatus::Degenerate)
                pen = QPen(QColor(240, 170, 60), w * 1.5, Qt::DotLine);
            else if (style.statuses && status == PolygonStatus::Clipped)
                pen = QPen(QColor(230, 90, 90), w, Qt::DashDotLine);
            painter.setPen(pen);
            QPolygonF outline;
            for (int k = 0; k < trace.polygonVertexCount(p); ++k)
                outline << map(trace.screenVertex(p, k));
            painter.drawPolygon(outline);
        }
        // Each unit normal from the polygon's middle; n.z < 0 points at the viewer, so a face
        // turned to the viewer shows a short arrow and one seen side-on a long one.
        if (style.normals && style.statuses && inView.size() <= 3000) {
            const double length = 24.0 * w;
            for (int p : inView) {
                const PolygonRecord& record = trace.polygons[p];
                if (record.status == PolygonStatus::Degenerate)
                    continue;
                glm::vec3 middle(0.0f);
                const int count = trace.polygonVertexCount(p);
                for (int k = 0; k < count; ++k)
                    middle += trace.screenVertex(p, k) / static_cast<float>(count);
                painter.setPen(QPen(record.status == PolygonStatus::Visible
                                        ? QColor(255, 120, 200)
                                        : QColor(255, 120, 200, 90),
                                    w));
                const QPointF from = map(middle);
                drawArrow(painter, from,
                          from + QPointF(record.unitNormal.x, record.unitNormal.y) * length, 5 * w);
            }
        }
    }

    // The lights, as arrows from the middle of the window towards them.
    const QPointF middle = map(QPointF(trace.width() / 2.0, trace.height() / 2.0));
    const double reach = 0.3 * std::min(trace.width(), trace.height()) * map.scale;
    for (int k = 0; k < trace.lightCount(); ++k) {
        const glm::vec3 d = trace.viewLights[k].direction;
        painter.setPen(QPen(QColor(255, 220, 60), w * 2));
        const QPointF tip = middle + QPointF(d.x, d.y) * reach;
        drawArrow(painter, middle, tip, 10 * w);
        painter.drawText(tip + QPointF(6, -6), QStringLiteral("light %1 (%2, %3, %4)")
                                                   .arg(k + 1)
                                                   .arg(QString::fromStdString(fixedText(d.x, 2)),
                                                        QString::fromStdString(fixedText(d.y, 2)),
                                                        QString::fromStdString(fixedText(d.z, 2))));
    }
    painter.restore();
    return drawn;
}

QImage wireframeImage(const Trace& trace, bool statuses, int highlight)
{
    // Small windows (the edge-list lessons use 12 x 10) are drawn larger, to be seen.
    const double scale = std::max(1.0, std::floor(400.0 / std::max(trace.width(), trace.height())));
    QImage image(static_cast<int>(trace.width() * scale), static_cast<int>(trace.height() * scale),
                 QImage::Format_RGB32);
    image.fill(QColor(64, 64, 64));
    QPainter painter(&image);
    WireframeStyle style;
    style.statuses = statuses;
    style.seen = QRectF(0, 0, trace.width(), trace.height());
    const WindowToDevice map{scale, QPointF(0, 0)};
    drawWireframe(painter, trace, map, style);
    if (highlight >= 0 && highlight < trace.polygonCount()) {
        QPolygonF outline;
        for (int k = 0; k < trace.polygonVertexCount(highlight); ++k)
            outline << map(trace.screenVertex(highlight, k));
        painter.setRenderHint(QPainter::Antialiasing, true);
        painter.setPen(QPen(QColor(255, 235, 0), 3));
        painter.drawPolygon(outline);
    }
    return image;
}

} // namespace pipestep
