#include "labellayout.h"

#include <QFontMetricsF>

#include <algorithm>

namespace pipestep {

namespace {

// `box` moved the least so that it lies inside `bounds` (its top left when it cannot fit).
QRectF inside(QRectF box, const QRectF& bounds)
{
    box.moveLeft(std::max(bounds.left(), std::min(box.left(), bounds.right() - box.width())));
    box.moveTop(std::max(bounds.top(), std::min(box.top(), bounds.bottom() - box.height())));
    return box;
}

double overlap(const QRectF& box, const std::vector<QRectF>& placed)
{
    double area = 0;
    for (const QRectF& other : placed) {
        const QRectF both = box.intersected(other);
        area += both.width() * both.height();
    }
    return area;
}

} // namespace

QRectF LabelLayout::draw(QPainter& painter, QPointF anchor, const QString& text, bool centred)
{
    m_texts << text;
    const QFontMetricsF metrics(painter.font());
    const double pad = 2;
    const QSizeF size(metrics.horizontalAdvance(text) + 2 * pad, metrics.height() + 2 * pad);
    const double gap = 6;
    const QPointF corners[] = {
        anchor + QPointF(gap, gap),
        anchor + QPointF(gap, -gap - size.height()),
        anchor + QPointF(-gap - size.width(), gap),
        anchor + QPointF(-gap - size.width(), -gap - size.height()),
    };
    QRectF best;
    double bestOverlap = -1;
    auto consider = [&](QPointF topLeft) {
        const QRectF box = inside(QRectF(topLeft, size), m_bounds);
        const double area = overlap(box, m_placed);
        if (bestOverlap < 0 || area < bestOverlap) {
            best = box;
            bestOverlap = area;
        }
    };
    if (centred)
        consider(anchor - QPointF(size.width(), size.height()) / 2);
    for (const QPointF& corner : corners)
        if (bestOverlap != 0)
            consider(corner);
    m_placed.push_back(best);
    painter.save();
    painter.setRenderHint(QPainter::Antialiasing, false);
    painter.fillRect(best, m_backing);
    painter.drawText(best.adjusted(pad, pad, -pad, -pad), Qt::AlignLeft | Qt::AlignVCenter, text);
    painter.restore();
    return best;
}

} // namespace pipestep
