// SPDX-License-Identifier: MIT
#include "panelexport.h"

#include <QPainter>
#include <QTextDocument>

#include <algorithm>
#include <cmath>

namespace pipestep {

QString tableHtml(const QString& heading, const QAbstractItemModel& model, int first, int count)
{
    QString html = QStringLiteral("<p><b>%1</b></p>").arg(heading.toHtmlEscaped());
    html += "<table cellspacing='0' cellpadding='3' border='1'><tr>";
    for (int c = 0; c < model.columnCount(); ++c)
        html += QStringLiteral("<th>%1</th>")
                    .arg(model.headerData(c, Qt::Horizontal).toString().toHtmlEscaped());
    html += "</tr>";
    const int end = std::min(model.rowCount(), first + count);
    for (int r = first; r < end; ++r) {
        html += "<tr>";
        for (int c = 0; c < model.columnCount(); ++c) {
            const QModelIndex index = model.index(r, c);
            const QString text = index.data().toString();
            // A swatch column writes its colour; here the cell shows it.
            const QVariant colour = index.data(Qt::DecorationRole);
            const QString swatch = text.startsWith('#') && colour.isValid()
                                       ? QStringLiteral(" bgcolor='%1'").arg(text)
                                       : QString();
            html += QStringLiteral("<td align='right'%1>%2</td>").arg(swatch, text.toHtmlEscaped());
        }
        html += "</tr>";
    }
    html += "</table>";
    if (model.rowCount() > end || first > 0)
        html += QStringLiteral("<p>Rows %1 to %2 of %3; every row is in the CSV files.</p>")
                    .arg(first + 1)
                    .arg(end)
                    .arg(model.rowCount());
    return html;
}

QImage documentImage(const QString& html, int width)
{
    QTextDocument document;
    document.setDocumentMargin(12);
    document.setHtml(html);
    document.setTextWidth(width);
    // No wider than the widest line or table needs.
    document.setTextWidth(std::min<double>(width, std::ceil(document.idealWidth()) + 24));
    const QSize size(static_cast<int>(document.textWidth()),
                     static_cast<int>(std::ceil(document.size().height())));
    QImage image(size, QImage::Format_RGB32);
    image.fill(Qt::white);
    QPainter painter(&image);
    document.drawContents(&painter);
    return image;
}

} // namespace pipestep
