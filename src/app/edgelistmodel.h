// SPDX-License-Identifier: MIT
#pragma once

#include "edgelist.h"

#include <QAbstractTableModel>

#include <vector>

namespace pipestep {

// One polygon's edge list: a row per scanline with y, where its centre crosses the left and
// right edges (xL, zL, xR, zR), and the pixels whose centres lie between. The scanline the
// z-buffer has reached is marked.
class EdgeListModel : public QAbstractTableModel {
    Q_OBJECT
public:
    enum Column { Y, XLeft, ZLeft, XRight, ZRight, Pixels, ColumnCount };

    explicit EdgeListModel(QObject* parent = nullptr);

    // `drawnUpTo`: rows with y <= it are in the z-buffer at this step (INT_MAX: all, -1: none).
    void setRows(std::vector<EdgeRow> rows, int width, int drawnUpTo, int currentScanline,
                 SpanRule rule = SpanRule::Centres);
    int rowOf(int scanline) const;                    // -1 when the polygon has no such row
    int currentScanline() const { return m_current; } // -1 when none is marked

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation,
                        int role = Qt::DisplayRole) const override;

private:
    std::vector<EdgeRow> m_rows;
    int m_width = 0;
    SpanRule m_rule = SpanRule::Centres; // a mistaken run's spans
    int m_drawnUpTo = -1;
    int m_current = -1;
};

} // namespace pipestep
