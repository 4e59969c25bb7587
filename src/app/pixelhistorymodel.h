// SPDX-License-Identifier: MIT
#pragma once

#include "cursor.h"

#include <QAbstractTableModel>

namespace pipestep {

// Every polygon that tried to write one pixel up to the current step, in order: its depth,
// what the z-buffer held, whether it passed, the colour it carried; the winner in bold.
class PixelHistoryModel : public QAbstractTableModel {
    Q_OBJECT
public:
    enum Column { Order, Polygon, Depth, Held, Result, Colour, ColumnCount };

    explicit PixelHistoryModel(QObject* parent = nullptr);

    void setHistory(PixelHistory history);
    const PixelHistory& history() const { return m_history; }

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation,
                        int role = Qt::DisplayRole) const override;

private:
    PixelHistory m_history;
};

} // namespace pipestep
