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
// whole inside the part in sight and clear of every label and legend placed before it; each
// sits on a backing box so it reads over the lines beneath it.
class LabelLayout {
public:
    explicit LabelLayout(QRectF bounds, QColor backing) : m_bounds(bounds), m_backing(backing) {}

    // Draws `text` in the painter's pen colour beside `anchor` (below right if free, else
    // above right, below left, above left, or centred on it when asked), else at the nearest
    // free place further out, with a thin line back to the anchor. Too wide for the bounds, it
    // breaks before its bracket, then takes a smaller font: never cut. Returns where it went.
    QRectF draw(QPainter& painter, QPointF anchor, const QString& text, bool centred = false);
    // Keeps `box` (a legend) clear of the labels drawn after.
    void reserve(const QRectF& box) { m_placed.push_back(box); }
    // A text on the drawing that is not a label (a legend's words), for texts().
    void note(const QString& text) { m_texts << text; }
    const QRectF& bounds() const { return m_bounds; }
    // Every text drawn, in order.
    const QStringList& texts() const { return m_texts; }

private:
    QRectF m_bounds;
    QColor m_backing;
    std::vector<QRectF> m_placed;
    QStringList m_texts;
};

} // namespace pipestep
