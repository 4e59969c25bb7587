// SPDX-License-Identifier: MIT
#pragma once

#include "scene.h"

#include <QAbstractTableModel>

#include <vector>

namespace pipestep {

// The lights, editable: the direction towards each (x, y, z, in the world, any length) and its
// intensity per channel. A zero direction or a negative intensity is refused.
class LightTableModel : public QAbstractTableModel {
    Q_OBJECT
public:
    enum Column { X, Y, Z, Red, Green, Blue, ColumnCount }; // rows numbered in the vertical header

    explicit LightTableModel(QObject* parent = nullptr);

    void setLights(const std::vector<Light>& lights);
    const std::vector<Light>& lights() const { return m_lights; }
    void addLight();
    void removeLight(int row);

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    bool setData(const QModelIndex& index, const QVariant& value, int role = Qt::EditRole) override;
    Qt::ItemFlags flags(const QModelIndex& index) const override;
    QVariant headerData(int section, Qt::Orientation orientation,
                        int role = Qt::DisplayRole) const override;

signals:
    void lightsEdited(const std::vector<pipestep::Light>& lights);

private:
    std::vector<Light> m_lights;
};

} // namespace pipestep
