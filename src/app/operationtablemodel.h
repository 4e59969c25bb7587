// SPDX-License-Identifier: MIT
#pragma once

#include "settings.h"

#include <QAbstractTableModel>

#include <vector>

namespace pipestep {

// The model operations in the order they apply, editable: x, y, z for translate and scale,
// degrees for the rotations. Every edit is announced with the whole new list.
class OperationTableModel : public QAbstractTableModel {
    Q_OBJECT
public:
    // A rotation's degrees stand in the first number column, where a translation has its x:
    // every value shows without scrolling. Rows are numbered in the vertical header.
    enum Column { Kind, X, Y, Z, ColumnCount, Degrees = X };

    explicit OperationTableModel(QObject* parent = nullptr);

    void setOperations(const std::vector<Operation>& operations);
    const std::vector<Operation>& operations() const { return m_operations; }

    void addOperation(OperationKind kind); // at the end: identity values
    void removeOperation(int row);
    void moveOperation(int from, int to);

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    bool setData(const QModelIndex& index, const QVariant& value, int role = Qt::EditRole) override;
    Qt::ItemFlags flags(const QModelIndex& index) const override;
    QVariant headerData(int section, Qt::Orientation orientation,
                        int role = Qt::DisplayRole) const override;

signals:
    void operationsEdited(const std::vector<pipestep::Operation>& operations);

private:
    bool editable(const QModelIndex& index) const;
    std::vector<Operation> m_operations;
};

} // namespace pipestep
