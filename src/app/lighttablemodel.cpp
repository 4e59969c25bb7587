// SPDX-License-Identifier: MIT
#include "lighttablemodel.h"

#include "numbertext.h"
#include "settings.h"
#include "typednumber.h"

#include <cmath>

namespace pipestep {

LightTableModel::LightTableModel(QObject* parent) : QAbstractTableModel(parent) {}

void LightTableModel::setLights(const std::vector<Light>& lights)
{
    beginResetModel();
    m_lights = lights;
    endResetModel();
}

void LightTableModel::addLight()
{
    const int row = rowCount();
    beginInsertRows({}, row, row);
    m_lights.push_back(Light{}); // towards the viewer, white
    endInsertRows();
    emit lightsEdited(m_lights);
}

void LightTableModel::removeLight(int row)
{
    if (row < 0 || row >= rowCount())
        return;
    beginRemoveRows({}, row, row);
    m_lights.erase(m_lights.begin() + row);
    endRemoveRows();
    emit lightsEdited(m_lights);
}

int LightTableModel::rowCount(const QModelIndex& parent) const
{
    return parent.isValid() ? 0 : static_cast<int>(m_lights.size());
}

int LightTableModel::columnCount(const QModelIndex& parent) const
{
    return parent.isValid() ? 0 : ColumnCount;
}

QVariant LightTableModel::headerData(int section, Qt::Orientation orientation, int role) const
{
    if (orientation == Qt::Vertical)
        return role == Qt::DisplayRole ? QVariant(tr("light %1").arg(section + 1)) : QVariant();
    static const char* names[] = {"x", "y", "z", "I red", "I green", "I blue"};
    if (role == Qt::DisplayRole)
        return tr(names[section]);
    if (role == Qt::ToolTipRole)
        return section >= X && section <= Z ? tr("Direction towards the light, in the world")
                                            : tr("Intensity, usually 0-1");
    return {};
}

Qt::ItemFlags LightTableModel::flags(const QModelIndex& index) const
{
    if (!index.isValid())
        return Qt::NoItemFlags;
    return Qt::ItemIsEnabled | Qt::ItemIsSelectable | Qt::ItemIsEditable;
}

QVariant LightTableModel::data(const QModelIndex& index, int role) const
{
    if (!index.isValid())
        return {};
    if (role == Qt::TextAlignmentRole)
        return QVariant(Qt::AlignRight | Qt::AlignVCenter);
    if (role != Qt::DisplayRole && role != Qt::EditRole)
        return {};
    const Light& light = m_lights[index.row()];
    const double value = index.column() <= Z ? light.direction[index.column() - X]
                                             : light.intensity[index.column() - Red];
    // Shown to 4 decimals, edited as text with all its digits.
    return QString::fromStdString(role == Qt::EditRole ? numberText(value) : fixedText(value, 4));
}

bool LightTableModel::setData(const QModelIndex& index, const QVariant& value, int role)
{
    if (!index.isValid() || role != Qt::EditRole)
        return false;
    const std::optional<double> number = typedNumber(value.toString());
    if (!number)
        return false;
    Light light = m_lights[index.row()];
    if (index.column() <= Z)
        light.direction[index.column() - X] = *number;
    else
        light.intensity[index.column() - Red] = *number;
    if (lightProblem(light))
        return false; // a light must point somewhere, and give light within the limits
    m_lights[index.row()] = light;
    emit dataChanged(index, index);
    emit lightsEdited(m_lights);
    return true;
}

} // namespace pipestep
