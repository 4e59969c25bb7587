// SPDX-License-Identifier: MIT
#pragma once

#include <QColor>
#include <QFont>
#include <QPainter>
#include <QPen>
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

    // Places `text`, to be drawn in the painter's pen colour and font, beside `anchor` (below right
    // if free, else above right, below left, above left, or centred on it when asked), else at the
    // nearest free place further out, with a thin line back to the anchor. Too wide for the bounds,
    // it breaks before its bracket, then takes a smaller font: never cut. Returns where it went.
    QRectF place(const QPainter& painter, QPointF anchor, const QString& text,
                 bool centred = false);
    // Draws every label placed: last, so that no line drawn after placing crosses its words.
    void paint(QPainter& painter) const;
    // Keeps `box` (a legend) clear of the labels drawn after.
    void reserve(const QRectF& box) { m_placed.push_back(box); }
    // A text on the drawing that is not a label (a legend's words), for texts().
    void note(const QString& text) { m_texts << text; }
    const QRectF& bounds() const { return m_bounds; }
    // Every text placed or noted, in order.
    const QStringList& texts() const { return m_texts; }

private:
    struct Label {
        QRectF box;
        QString shown; // the text, perhaps broken before its bracket
        QFont font;
        QPen pen;
        QPointF anchor, nearest; // a leader line between them when they are far apart
        bool leader = false;
    };
    QRectF m_bounds;
    std::vector<Label> m_labels;
    QColor m_backing;
    std::vector<QRectF> m_placed;
    QStringList m_texts;
};

// Makes `font` a tenth smaller, whether it is sized in points or in pixels; false, leaving it
// as it is, once it is `least` or smaller.
bool shrinkFont(QFont& font, double least);

} // namespace pipestep
