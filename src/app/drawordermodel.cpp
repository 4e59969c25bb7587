#include "drawordermodel.h"

#include "currentrow.h"

#include <algorithm>

namespace pipestep {

DrawOrderModel::DrawOrderModel(QObject* parent) : QAbstractListModel(parent) {}

void DrawOrderModel::setTrace(std::shared_ptr<const Trace> trace)
{
    beginResetModel();
    m_trace = std::move(trace);
    m_current = -1;
    endResetModel();
}

int DrawOrderModel::rowOf(int polygon) const
{
    if (!m_trace || polygon < 0)
        return -1;
    const auto& visible = m_trace->visiblePolygons;
    const auto found = std::lower_bound(visible.begin(), visible.end(), polygon);
    return found != visible.end() && *found == polygon ? static_cast<int>(found - visible.begin())
                                                       : -1;
}

int DrawOrderModel::polygonAt(int row) const
{
    return m_trace && row >= 0 && row < rowCount() ? m_trace->visiblePolygons[row] : -1;
}

void DrawOrderModel::setCurrent(int polygon)
{
    const int before = rowOf(m_current);
    m_current = polygon;
    for (int row : {before, rowOf(polygon)})
        if (row >= 0)
            emit dataChanged(index(row), index(row));
}

int DrawOrderModel::rowCount(const QModelIndex& parent) const
{
    return parent.isValid() || !m_trace ? 0 : static_cast<int>(m_trace->visiblePolygons.size());
}

QVariant DrawOrderModel::data(const QModelIndex& index, int role) const
{
    if (!m_trace || !index.isValid())
        return {};
    const int polygon = m_trace->visiblePolygons[index.row()];
    const bool current = polygon == m_current;
    if (current && (role == Qt::FontRole || role == Qt::BackgroundRole))
        return currentRowStyle(role);
    if (role != Qt::DisplayRole && role != Qt::ToolTipRole)
        return {};
    const PolygonRecord& r = m_trace->polygons[polygon];
    const QString rows = r.rowCount == 0
                             ? tr("no scanline")
                             : tr("rows %1-%2").arg(r.firstRow).arg(r.firstRow + r.rowCount - 1);
    return tr("polygon %1: %2, %3 pixels drawn, %4 kept")
        .arg(polygon)
        .arg(rows)
        .arg(r.pixelsDrawn)
        .arg(r.pixelsFinal);
}

} // namespace pipestep
