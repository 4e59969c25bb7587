// SPDX-License-Identifier: MIT
#include "polygonsortmodel.h"

#include "polygontablemodel.h"

namespace pipestep {

void PolygonSortModel::sort(int column, Qt::SortOrder order)
{
    // Unsorted is file order, which is the polygon number ascending.
    if (column == PolygonTableModel::Index && order == Qt::AscendingOrder)
        column = -1;
    QSortFilterProxyModel::sort(column, order);
}

bool PolygonSortModel::lessThan(const QModelIndex& left, const QModelIndex& right) const
{
    // A row is its polygon's number.
    if (left.column() == PolygonTableModel::Index)
        return left.row() < right.row();
    return QSortFilterProxyModel::lessThan(left, right);
}

void PolygonSortModel::setRowTest(std::function<bool(int)> keep)
{
    m_keep = std::move(keep);
    invalidateFilter();
}

bool PolygonSortModel::filterAcceptsRow(int row, const QModelIndex& parent) const
{
    return (!m_keep || m_keep(row)) && QSortFilterProxyModel::filterAcceptsRow(row, parent);
}

} // namespace pipestep
