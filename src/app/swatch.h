// SPDX-License-Identifier: MIT
#pragma once

#include <QColor>
#include <QHash>
#include <QIcon>
#include <QPainter>
#include <QPixmap>

namespace pipestep {

// A colour as a table shows it beside its numbers: the same square whether its row is selected
// or not (a plain QColor is tinted with the selection colour, and #da8341 would read brown).
// Made once per colour: a table asks for its swatches at every repaint.
inline QIcon swatch(QColor colour, int side = 14)
{
    static QHash<QRgb, QIcon> made;
    const auto found = made.constFind(colour.rgb());
    if (found != made.constEnd())
        return *found;
    QPixmap square(side, side);
    square.fill(colour);
    QPainter painter(&square);
    painter.setPen(QColor(80, 80, 80));
    painter.drawRect(0, 0, side - 1, side - 1);
    painter.end();
    QIcon icon;
    for (QIcon::Mode mode : {QIcon::Normal, QIcon::Selected, QIcon::Active})
        icon.addPixmap(square, mode);
    if (made.size() > 4096) // a smooth-shaded run's many colours: start afresh
        made.clear();
    made.insert(colour.rgb(), icon);
    return icon;
}

} // namespace pipestep
