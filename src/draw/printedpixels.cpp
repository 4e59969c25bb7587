// SPDX-License-Identifier: MIT
#include "printedpixels.h"

#include <QFont>
#include <QFontMetrics>
#include <QPainter>

#include <algorithm>

namespace pipestep {

PrintedPixels printedPixels(QSize window, int longSide)
{
    const int longer = std::max(window.width(), window.height());
    PrintedPixels how;
    if (longer <= 0)
        return how;
    how.factor = longSide / longer;
    // Not even twice as large: made the side's size smoothly, as a larger window is.
    if (how.factor < 2)
        how.factor = 0;
    // Below 12 picture pixels a pixel's square is too small for its number beside it.
    how.grid = how.factor >= 12;
    return how;
}

QImage printedPicture(const QImage& enlarged, const PrintedPixels& how, int longSide,
                      int fontPixels)
{
    if (how.factor == 0)
        return enlarged.scaled(longSide, longSide, Qt::KeepAspectRatio, Qt::SmoothTransformation);
    if (!how.grid)
        return enlarged;
    const int f = how.factor;
    const int columns = enlarged.width() / f, rows = enlarged.height() / f;
    QFont font(QStringLiteral("DejaVu Sans"));
    // A size down from the legend's, so that a 12-pixel window numbers every pixel.
    font.setPixelSize(std::max(1, fontPixels * 9 / 10));
    const QFontMetrics metrics(font);
    // Numbers every 1, 2, 5 or 10 pixels, as many as fit side by side.
    const int wide = metrics.horizontalAdvance(QString::number(std::max(columns, rows) - 1)) + 4;
    int every = 1;
    for (const int e : {1, 2, 5, 10, 20, 50}) {
        every = e;
        if (e * f >= wide)
            break;
    }
    const int left = wide + 4, top = metrics.height() + 4;
    QImage image(enlarged.width() + left + 1, enlarged.height() + top + 1, QImage::Format_RGB32);
    image.fill(Qt::white);
    QPainter painter(&image);
    painter.drawImage(left, top, enlarged);
    // Between the pixels, a line that shows on dark and light pixels alike.
    painter.setPen(QPen(QColor(0, 0, 0, 90), 1));
    for (int x = 0; x <= columns; ++x)
        painter.drawLine(left + x * f, top, left + x * f, top + rows * f);
    for (int y = 0; y <= rows; ++y)
        painter.drawLine(left, top + y * f, left + columns * f, top + y * f);
    painter.setFont(font);
    painter.setPen(Qt::black);
    for (int x = 0; x < columns; x += every)
        painter.drawText(QRect(left + x * f, 0, f, top - 2), Qt::AlignHCenter | Qt::AlignBottom,
                         QString::number(x));
    for (int y = 0; y < rows; y += every)
        painter.drawText(QRect(0, top + y * f, left - 4, f), Qt::AlignRight | Qt::AlignVCenter,
                         QString::number(y));
    return image;
}

QImage printedWindowPicture(const QImage& onePerPixel, int longSide, int fontPixels)
{
    const PrintedPixels how = printedPixels(onePerPixel.size(), longSide);
    const QImage enlarged = how.factor > 1
                                ? onePerPixel.scaled(onePerPixel.size() * how.factor,
                                                     Qt::IgnoreAspectRatio, Qt::FastTransformation)
                                : onePerPixel;
    return printedPicture(enlarged, how, longSide, fontPixels);
}

} // namespace pipestep
