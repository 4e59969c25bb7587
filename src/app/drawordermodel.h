#pragma once

#include "trace.h"

#include <QAbstractListModel>

#include <memory>

namespace pipestep {

// Stage 4's order: the visible polygons one after another, each with its scanlines and pixels;
// the one being drawn is marked. A flat list, so a million polygons cost nothing to show.
class DrawOrderModel : public QAbstractListModel {
    Q_OBJECT
public:
    explicit DrawOrderModel(QObject* parent = nullptr);

    void setTrace(std::shared_ptr<const Trace> trace);
    void setCurrent(int polygon);
    int rowOf(int polygon) const; // -1 when it is not drawn
    int polygonAt(int row) const;

    int rowCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;

private:
    std::shared_ptr<const Trace> m_trace;
    int m_current = -1;
};

} // namespace pipestep
