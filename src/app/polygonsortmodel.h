// SPDX-License-Identifier: MIT
#pragma once

#include <QSortFilterProxyModel>

#include <functional>

namespace pipestep {

// The ledger's order and filter. Sorted by the polygon number ascending, the rows are in file
// order already, so nothing is sorted (a million rows took a second through QVariant, each
// time a scene opened); by the number either way, rows compare as numbers without asking the
// model. Any other column sorts by its exact value (Qt::UserRole).
class PolygonSortModel : public QSortFilterProxyModel {
    Q_OBJECT
public:
    using QSortFilterProxyModel::QSortFilterProxyModel;

    void sort(int column, Qt::SortOrder order = Qt::AscendingOrder) override;
    // Rows kept besides the status filter's: only those `keep` says (compare mode's "differ
    // from A"), or every row with none.
    void setRowTest(std::function<bool(int row)> keep);

protected:
    bool lessThan(const QModelIndex& left, const QModelIndex& right) const override;
    bool filterAcceptsRow(int row, const QModelIndex& parent) const override;

private:
    std::function<bool(int)> m_keep;
};

} // namespace pipestep
