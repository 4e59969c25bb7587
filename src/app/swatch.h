#pragma once

#include <QColor>
#include <QIcon>
#include <QPainter>
#include <QPixmap>

namespace pipestep {

// A colour as a table shows it beside its numbers: the same square whether its row is selected
// or not (a plain QColor is tinted with the selection colour, and #da8341 would read brown).
inline QIcon swatch(QColor colour, int side = 14)
{
    QPixmap square(side, side);
    square.fill(colour);
    QPainter painter(&square);
    painter.setPen(QColor(80, 80, 80));
    painter.drawRect(0, 0, side - 1, side - 1);
    painter.end();
    QIcon icon;
    for (QIcon::Mode mode : {QIcon::Normal, QIcon::Selected, QIcon::Active})
        icon.addPixmap(square, mode);
    return icon;
}

} // namespace pipestep
