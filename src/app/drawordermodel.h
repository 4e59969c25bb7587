// SPDX-License-Identifier: MIT
#pragma once

#include "trace.h"

#include <QAbstractListModel>

#include <memory>

namespace pipestep {

// Stage 4's order: the visible polygons one after another, each with its scanlines and pixels
// as of the step; the one being drawn is marked. Empty before the Cull step decides which are
// visible; a polygon's rows from its edge list on, the pixels it has drawn so far, and the
// pixels it keeps at the Image step. A flat list, so a million polygons cost nothing to show.
class DrawOrderModel : public QAbstractListModel {
    Q_OBJECT
public:
    explicit DrawOrderModel(QObject* parent = nullptr);

    void setTrace(std::shared_ptr<const Trace> trace);
    // The cursor's step and the polygon it draws; no signal unless the rows come or go.
    void setStep(int64_t index, int polygon);
    int rowOf(int polygon) const; // -1 when it is not drawn
    int polygonAt(int row) const;

    int rowCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;

private:
    std::shared_ptr<const Trace> m_trace;
    int m_current = -1;
    int64_t m_index = 0;
    size_t m_logPosition = 0;
    bool m_culled = false;
};

} // namespace pipestep
