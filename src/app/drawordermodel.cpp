// SPDX-License-Identifier: MIT
#include "drawordermodel.h"

#include "currentrow.h"
#include "cursor.h"

#include <algorithm>

namespace pipestep {

DrawOrderModel::DrawOrderModel(QObject* parent) : QAbstractListModel(parent) {}

void DrawOrderModel::setTrace(std::shared_ptr<const Trace> trace)
{
    beginResetModel();
    m_trace = std::move(trace);
    m_current = -1;
    m_index = 0;
    m_logPosition = 0;
    m_culled = false;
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

void DrawOrderModel::setStep(int64_t index, int polygon)
{
    if (!m_trace)
        return;
    // Which polygons are drawn is known from the Cull step on: the rows come and go there.
    const bool rowsChange = Cursor::culledAt(index) != m_culled;
    if (rowsChange)
        beginResetModel();
    m_culled = Cursor::culledAt(index);
    m_index = index;
    m_logPosition = Cursor::logPositionAt(*m_trace, index);
    m_current = polygon;
    // Every row's count may change with the step, and so says no signal: any change of data
    // makes the list lay all its rows out again (1.5 ms at each step for 34,000 rows, 10 ms for
    // a million). The list repaints the rows in sight instead (PipelinePanel).
    if (rowsChange)
        endResetModel();
}

int DrawOrderModel::rowCount(const QModelIndex& parent) const
{
    return parent.isValid() || !m_trace || !m_culled
               ? 0
               : static_cast<int>(m_trace->visiblePolygons.size());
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
    if (!Cursor::shadedAt(*m_trace, m_index, polygon))
        return tr("polygon %1: still to come").arg(polygon);
    if (!Cursor::edgeListAt(*m_trace, m_index, polygon))
        return tr("polygon %1: shaded, its edge list next").arg(polygon);
    const QString rows = r.rowCount == 0
                             ? tr("no scanline")
                             : tr("rows %1-%2").arg(r.firstRow).arg(r.firstRow + r.rowCount - 1);
    const uint32_t drawn = Cursor::pixelsDrawnAt(*m_trace, m_logPosition, polygon);
    // What it keeps is known when every later polygon has been drawn.
    if (m_index == m_trace->stepCount - 1)
        return tr("polygon %1: %2, %3 pixels drawn, %4 kept")
            .arg(polygon)
            .arg(rows)
            .arg(drawn)
            .arg(r.pixelsFinal);
    return tr("polygon %1: %2, %3 pixels drawn so far").arg(polygon).arg(rows).arg(drawn);
}

} // namespace pipestep
