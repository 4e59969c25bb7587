#pragma once

#include <QColor>
#include <QPainter>
#include <QPointF>
#include <QRectF>
#include <QString>
#include <QStringList>

#include <vector>

namespace pipestep {

// Places the text labels of a drawing (the lights, the normal, v1, v2, ...) so that each stays
// inside the part in sight and, where it can, clear of the labels placed before it; each sits
// on a backing box so it reads over the lines beneath it.
class LabelLayout {
public:
    explicit LabelLayout(QRectF bounds, QColor backing) : m_bounds(bounds), m_backing(backing) {}

    // Draws `text` in the painter's pen colour beside `anchor` (below right if free, else
    // above right, below left, above left), or centred on it. Returns where it went.
    QRectF draw(QPainter& painter, QPointF anchor, const QString& text, bool centred = false);
    // Every text drawn, in order.
    const QStringList& texts() const { return m_texts; }

private:
    QRectF m_bounds;
    QColor m_backing;
    std::vector<QRectF> m_placed;
    QStringList m_texts;
};

} // namespace pipestep
