// SPDX-License-Identifier: MIT
#include "edgelistmodel.h"

#include "numbertext.h"

#include <QBrush>
#include <QColor>
#include <QFont>

namespace pipestep {

EdgeListModel::EdgeListModel(QObject* parent) : QAbstractTableModel(parent) {}

void EdgeListModel::setRows(std::vector<EdgeRow> rows, int width, int drawnUpTo,
                            int currentScanline, SpanRule rule)
{
    beginResetModel();
    m_rows = std::move(rows);
    m_width = width;
    m_rule = rule;
    m_drawnUpTo = drawnUpTo;
    m_current = currentScanline;
    endResetModel();
}

int EdgeListModel::rowOf(int scanline) const
{
    if (m_rows.empty() || scanline < m_rows.front().y || scanline > m_rows.back().y)
        return -1;
    return scanline - m_rows.front().y;
}

int EdgeListModel::rowCount(const QModelIndex& parent) const
{
    return parent.isValid() ? 0 : static_cast<int>(m_rows.size());
}

int EdgeListModel::columnCount(const QModelIndex& parent) const
{
    return parent.isValid() ? 0 : ColumnCount;
}

QVariant EdgeListModel::headerData(int section, Qt::Orientation orientation, int role) const
{
    if (orientation != Qt::Horizontal)
        return {};
    static const char* names[] = {"y", "xL", "zL", "xR", "zR", "pixels x"};
    static const char* tips[] = {"The scanline: covered iff ymin <= y + 0.5 < ymax",
                                 "Where the left edge crosses y + 0.5",
                                 "Depth of the left edge there",
                                 "Where the right edge crosses y + 0.5",
                                 "Depth of the right edge there",
                                 "The pixels x with xL <= x + 0.5 < xR (half-open)"};
    if (role == Qt::DisplayRole)
        return tr(names[section]);
    static const char* wholeTips[] = {
        "The row, sampled at y itself (comp261): listed for ceil(ymin) <= y <= floor(ymax), "
        "drawn for y < ymax",
        "Where the left edge crosses y",
        "Depth of the left edge there",
        "Where the right edge crosses y",
        "Depth of the right edge there",
        "The pixels x with xL <= x < xR at whole x (comp261)"};
    if (role == Qt::ToolTipRole)
        return tr(m_rule == SpanRule::Whole || m_rule == SpanRule::WholeThrough ? wholeTips[section]
                                                                                : tips[section]);
    return {};
}

QVariant EdgeListModel::data(const QModelIndex& index, int role) const
{
    if (!index.isValid())
        return {};
    const EdgeRow& row = m_rows[index.row()];
    if (role == Qt::BackgroundRole && row.y == m_current)
        return QBrush(QColor(255, 120, 220, 110));
    if (role == Qt::FontRole && row.y == m_current) {
        QFont bold;
        bold.setBold(true);
        return bold;
    }
    if (role == Qt::ForegroundRole && row.y > m_drawnUpTo)
        return QBrush(QColor(128, 128, 128)); // not in the z-buffer yet
    if (role == Qt::TextAlignmentRole)
        return QVariant(Qt::AlignRight | Qt::AlignVCenter);
    if (role == Qt::UserRole) {
        const double values[] = {static_cast<double>(row.y), row.xL, row.zL, row.xR, row.zR};
        if (index.column() < Pixels)
            return values[index.column()];
        return coveredPixels(row, m_width, m_rule).count();
    }
    if (role != Qt::DisplayRole)
        return {};
    switch (index.column()) {
    case Y:
        return row.y;
    case XLeft:
        return QString::fromStdString(fixedText(row.xL, 4));
    case ZLeft:
        return QString::fromStdString(fixedText(row.zL, 4));
    case XRight:
        return QString::fromStdString(fixedText(row.xR, 4));
    case ZRight:
        return QString::fromStdString(fixedText(row.zR, 4));
    case Pixels: {
        const PixelSpan span = coveredPixels(row, m_width, m_rule);
        if (span.count() == 0)
            return tr("none");
        if (span.count() == 1)
            return tr("%1 (1)").arg(span.first);
        return tr("%1 to %2 (%3)").arg(span.first).arg(span.end - 1).arg(span.count());
    }
    default:
        return {};
    }
}

} // namespace pipestep
