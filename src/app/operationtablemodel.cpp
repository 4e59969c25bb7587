// SPDX-License-Identifier: MIT
#include "operationtablemodel.h"

#include "numbertext.h"
#include "typednumber.h"

#include <cmath>

namespace pipestep {

OperationTableModel::OperationTableModel(QObject* parent) : QAbstractTableModel(parent) {}

void OperationTableModel::setOperations(const std::vector<Operation>& operations)
{
    beginResetModel();
    m_operations = operations;
    endResetModel();
}

void OperationTableModel::addOperation(OperationKind kind)
{
    const int row = static_cast<int>(m_operations.size());
    beginInsertRows({}, row, row);
    if (kind == OperationKind::Scale)
        m_operations.push_back(Operation::scale(glm::dvec3(1.0f)));
    else if (kind == OperationKind::Translate)
        m_operations.push_back(Operation::translate(glm::dvec3(0.0f)));
    else
        m_operations.push_back(Operation::rotate(kind, 0.0f));
    endInsertRows();
    emit operationsEdited(m_operations);
}

void OperationTableModel::removeOperation(int row)
{
    if (row < 0 || row >= rowCount())
        return;
    beginRemoveRows({}, row, row);
    m_operations.erase(m_operations.begin() + row);
    endRemoveRows();
    emit operationsEdited(m_operations);
}

void OperationTableModel::moveOperation(int from, int to)
{
    if (from < 0 || to < 0 || from >= rowCount() || to >= rowCount() || from == to)
        return;
    // beginMoveRows counts the destination before the move.
    beginMoveRows({}, from, from, {}, to > from ? to + 1 : to);
    const Operation op = m_operations[from];
    m_operations.erase(m_operations.begin() + from);
    m_operations.insert(m_operations.begin() + to, op);
    endMoveRows();
    emit operationsEdited(m_operations);
}

int OperationTableModel::rowCount(const QModelIndex& parent) const
{
    return parent.isValid() ? 0 : static_cast<int>(m_operations.size());
}

int OperationTableModel::columnCount(const QModelIndex& parent) const
{
    return parent.isValid() ? 0 : ColumnCount;
}

QVariant OperationTableModel::headerData(int section, Qt::Orientation orientation, int role) const
{
    if (role != Qt::DisplayRole)
        return {};
    if (orientation == Qt::Vertical)
        return section + 1; // Op 1 applies first
    static const char* names[] = {"operation", "x or degrees", "y", "z"};
    return tr(names[section]);
}

bool OperationTableModel::editable(const QModelIndex& index) const
{
    const bool rotation = m_operations[index.row()].isRotation();
    return rotation ? index.column() == Degrees : index.column() >= X && index.column() <= Z;
}

Qt::ItemFlags OperationTableModel::flags(const QModelIndex& index) const
{
    if (!index.isValid())
        return Qt::NoItemFlags;
    Qt::ItemFlags f = Qt::ItemIsEnabled | Qt::ItemIsSelectable;
    if (editable(index))
        f |= Qt::ItemIsEditable;
    return f;
}

QVariant OperationTableModel::data(const QModelIndex& index, int role) const
{
    if (!index.isValid())
        return {};
    const Operation& op = m_operations[index.row()];
    if (role == Qt::TextAlignmentRole && index.column() != Kind)
        return QVariant(Qt::AlignRight | Qt::AlignVCenter);
    if (role != Qt::DisplayRole && role != Qt::EditRole)
        return {};
    if (index.column() == Kind)
        return QString::fromStdString(operationName(op.kind));
    if (!editable(index))
        return {};
    const double value = op.isRotation() ? op.degrees : op.amount[index.column() - X];
    // Edited as text, so the editor takes any number with all its digits.
    return QString::fromStdString(numberText(value));
}

bool OperationTableModel::setData(const QModelIndex& index, const QVariant& value, int role)
{
    if (!index.isValid() || role != Qt::EditRole || !editable(index))
        return false;
    const std::optional<double> number = typedNumber(value.toString());
    if (!number)
        return false;
    Operation op = m_operations[index.row()];
    if (op.isRotation())
        op.degrees = *number;
    else
        op.amount[index.column() - X] = *number;
    if (operationProblem(op))
        return false; // beyond what the arithmetic holds
    m_operations[index.row()] = op;
    emit dataChanged(index, index);
    emit operationsEdited(m_operations);
    return true;
}

} // namespace pipestep
