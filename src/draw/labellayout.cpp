// SPDX-License-Identifier: MIT
#include "labellayout.h"

#include <QFontMetricsF>

#include <algorithm>
#include <cmath>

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

namespace {
constexpr double pad = 2;
}

QRectF LabelLayout::place(const QPainter& painter, QPointF anchor, const QString& text,
                          bool centred)
{
    m_texts << text;
    // Whole within the bounds: on one line, else broken before "(", else in a smaller font.
    QString shown = text;
    QFont font = painter.font();
    auto sizeOf = [&](const QString& s) {
        const QFontMetricsF metrics(font);
        double wide = 0;
        const QStringList lines = s.split('\n');
        for (const QString& line : lines)
            wide = std::max(wide, metrics.horizontalAdvance(line));
        return QSizeF(wide + 2 * pad, metrics.height() * lines.size() + 2 * pad);
    };
    QSizeF size = sizeOf(shown);
    const int bracket = text.indexOf(QStringLiteral(" ("));
    if (size.width() > m_bounds.width() && bracket > 0) {
        shown = text.left(bracket) + '\n' + text.mid(bracket + 1);
        size = sizeOf(shown);
    }
    while ((size.width() > m_bounds.width() || size.height() > m_bounds.height()) &&
           shrinkFont(font, 4))
        size = sizeOf(shown);

    // The places to try, nearest first: the four corners beside the anchor (or centred on it),
    // then rings further out in eight directions.
    const double gap = 6;
    std::vector<QPointF> places;
    if (centred)
        places.push_back(anchor - QPointF(size.width(), size.height()) / 2);
    places.push_back(anchor + QPointF(gap, gap));
    places.push_back(anchor + QPointF(gap, -gap - size.height()));
    places.push_back(anchor + QPointF(-gap - size.width(), gap));
    places.push_back(anchor + QPointF(-gap - size.width(), -gap - size.height()));
    for (int ring = 1; ring <= 8; ++ring) {
        const double dx = gap + ring * size.height(), dy = gap + ring * size.height();
        const QPointF half(size.width() / 2, size.height() / 2);
        for (const QPointF& direction :
             {QPointF(0, 1), QPointF(0, -1), QPointF(1, 0), QPointF(-1, 0), QPointF(1, 1),
              QPointF(-1, 1), QPointF(1, -1), QPointF(-1, -1)}) {
            const QPointF middle =
                anchor + QPointF(direction.x() * (dx + half.x()), direction.y() * (dy + half.y()));
            places.push_back(middle - half);
        }
    }
    QRectF best;
    double bestOverlap = -1;
    for (const QPointF& topLeft : places) {
        const QRectF box = inside(QRectF(topLeft, size), m_bounds);
        const double area = overlap(box, m_placed);
        if (bestOverlap < 0 || area < bestOverlap) {
            best = box;
            bestOverlap = area;
        }
        if (bestOverlap == 0)
            break;
    }
    m_placed.push_back(best);
    // Far from its anchor, a thin line leads back to it.
    const QPointF nearest(std::clamp(anchor.x(), best.left(), best.right()),
                          std::clamp(anchor.y(), best.top(), best.bottom()));
    const QPointF away = nearest - anchor;
    const bool leader = std::hypot(away.x(), away.y()) > 2 * gap + QFontMetricsF(font).height();
    m_labels.push_back({best, shown, font, painter.pen(), anchor, nearest, leader});
    return best;
}

bool shrinkFont(QFont& font, double least)
{
    const bool points = font.pointSizeF() > 0;
    const double size = points ? font.pointSizeF() : font.pixelSize();
    if (size <= least)
        return false;
    if (points)
        font.setPointSizeF(size * 0.9);
    else
        font.setPixelSize(std::max(static_cast<int>(least), static_cast<int>(size * 0.9)));
    return true;
}

void LabelLayout::paint(QPainter& painter) const
{
    painter.save();
    painter.setRenderHint(QPainter::Antialiasing, false);
    for (const Label& label : m_labels) {
        QPen pen = label.pen;
        if (label.leader) {
            pen.setWidthF(1);
            painter.setPen(pen);
            painter.drawLine(label.anchor, label.nearest);
        }
        painter.fillRect(label.box, m_backing);
        painter.setPen(label.pen);
        painter.setFont(label.font);
        painter.drawText(label.box.adjusted(pad, pad, -pad, -pad), Qt::AlignLeft | Qt::AlignVCenter,
                         label.shown);
    }
    painter.restore();
}

} // namespace pipestep
