// SPDX-License-Identifier: MIT
#include "pixelhistorymodel.h"

#include "colourimage.h"
#include "explanation.h"
#include "numbertext.h"
#include "swatch.h"

#include <QColor>
#include <QFont>

namespace pipestep {

PixelHistoryModel::PixelHistoryModel(QObject* parent) : QAbstractTableModel(parent) {}

void PixelHistoryModel::setHistory(PixelHistory history)
{
    beginResetModel();
    m_history = std::move(history);
    endResetModel();
}

int PixelHistoryModel::rowCount(const QModelIndex& parent) const
{
    return parent.isValid() ? 0 : static_cast<int>(m_history.attempts.size());
}

int PixelHistoryModel::columnCount(const QModelIndex& parent) const
{
    return parent.isValid() ? 0 : ColumnCount;
}

QVariant PixelHistoryModel::headerData(int section, Qt::Orientation orientation, int role) const
{
    if (orientation != Qt::Horizontal)
        return {};
    static const char* names[] = {"#", "polygon", "its z", "z-buffer held", "result", "colour"};
    static const char* tips[] = {
        "Order of the attempts",         "The polygon that covered the pixel",
        "Its depth at the pixel centre", "The depth in the z-buffer before it",
        "Written iff z < held",          "The colour it carried"};
    if (role == Qt::DisplayRole)
        return tr(names[section]);
    if (role == Qt::ToolTipRole)
        return tr(tips[section]);
    return {};
}

QVariant PixelHistoryModel::data(const QModelIndex& index, int role) const
{
    if (!index.isValid())
        return {};
    const PixelAttempt& a = m_history.attempts[index.row()];
    const bool winner = index.row() == m_history.winner;
    if (role == Qt::FontRole && winner) {
        QFont bold;
        bold.setBold(true);
        return bold;
    }
    if (role == Qt::DecorationRole && index.column() == Colour)
        return swatch(QColor(toByte(a.colour.r, m_history.rule.wholeNumbers),
                             toByte(a.colour.g, m_history.rule.wholeNumbers),
                             toByte(a.colour.b, m_history.rule.wholeNumbers)));
    // Shown as read (UserRole: exactly, for sorting).
    const bool exact = role == Qt::UserRole;
    if (role != Qt::DisplayRole && !exact)
        return {};
    switch (index.column()) {
    case Order:
        return index.row() + 1;
    case Polygon:
        return a.polygon;
    case Depth:
        return exact ? QVariant(static_cast<double>(a.depth))
                     : QVariant(QString::fromStdString(depthText(a.depth)));
    case Held:
        return exact ? QVariant(static_cast<double>(a.depthBefore))
                     : QVariant(QString::fromStdString(depthText(a.depthBefore)));
    case Result:
        return exact ? QVariant(a.passed)
                     : QVariant(QString::fromStdString(
                           depthTestResult(a, winner, m_history.rule.farthest)));
    case Colour:
        if (exact)
            return {};
        return QStringLiteral("(%1, %2, %3)")
            .arg(QString::fromStdString(fixedText(a.colour.r, 3)),
                 QString::fromStdString(fixedText(a.colour.g, 3)),
                 QString::fromStdString(fixedText(a.colour.b, 3)));
    default:
        return {};
    }
}

} // namespace pipestep
