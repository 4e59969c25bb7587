#include "pipelinemodel.h"

#include "numbertext.h"

#include <QBrush>
#include <QColor>
#include <QFont>

#include <algorithm>

namespace pipestep {

namespace {

constexpr quintptr stageId = 0;
constexpr quintptr polygonId = 1;
constexpr int fetchBatch = 2000;

int rowOfStage(Stage stage)
{
    switch (stage) {
    case Stage::Input:
        return PipelineModel::InputRow;
    case Stage::Transform:
        return PipelineModel::TransformRow;
    case Stage::Fit:
        return PipelineModel::FitRow;
    case Stage::Cull:
        return PipelineModel::CullRow;
    case Stage::Image:
        return PipelineModel::ImageRow;
    default:
        return PipelineModel::PolygonsRow;
    }
}

QString text(float value, int digits = 5)
{
    return QString::fromStdString(significantText(value, digits));
}

} // namespace

PipelineModel::PipelineModel(QObject* parent) : QAbstractItemModel(parent) {}

void PipelineModel::setTrace(std::shared_ptr<const Trace> trace)
{
    beginResetModel();
    m_trace = std::move(trace);
    m_fetched = 0;
    m_pixelsDrawn = 0;
    m_polygonsSeen = 0;
    if (m_trace) {
        for (int32_t owner : m_trace->finalBuffers.owner)
            m_pixelsDrawn += owner >= 0;
        for (const PolygonRecord& record : m_trace->polygons)
            m_polygonsSeen += record.pixelsFinal > 0;
    }
    endResetModel();
}

void PipelineModel::fetchUpTo(int slot)
{
    if (!m_trace || slot < m_fetched || m_fetching)
        return;
    const int last = std::min<int>(static_cast<int>(m_trace->visiblePolygons.size()),
                                   std::max(slot + 1, m_fetched + fetchBatch)) -
                     1;
    if (last < m_fetched)
        return;
    m_fetching = true;
    beginInsertRows(index(PolygonsRow, 0), m_fetched, last);
    m_fetched = last + 1;
    endInsertRows();
    m_fetching = false;
}

QModelIndex PipelineModel::indexOf(const Step& step)
{
    if (!m_trace)
        return {};
    const int row = rowOfStage(step.stage);
    if (row != PolygonsRow || step.polygon < 0)
        return index(row, 0);
    const auto& visible = m_trace->visiblePolygons;
    const auto found = std::lower_bound(visible.begin(), visible.end(), step.polygon);
    if (found == visible.end() || *found != step.polygon)
        return index(row, 0);
    const int slot = static_cast<int>(found - visible.begin());
    fetchUpTo(slot);
    return index(slot, 0, index(PolygonsRow, 0));
}

void PipelineModel::setCurrent(const Step& step)
{
    const QModelIndex before = indexOf(m_current);
    m_current = step;
    const QModelIndex now = indexOf(step);
    for (const QModelIndex& i : {before, before.parent(), now, now.parent()})
        if (i.isValid())
            emit dataChanged(i.siblingAtColumn(0), i.siblingAtColumn(1));
}

Step PipelineModel::stepFor(const QModelIndex& index) const
{
    if (!m_trace || !index.isValid())
        return {};
    if (index.internalId() == polygonId)
        return {Stage::Shade, m_trace->visiblePolygons[index.row()]};
    switch (index.row()) {
    case InputRow:
        return {Stage::Input};
    case TransformRow:
        return {Stage::Transform};
    case FitRow:
        return {Stage::Fit};
    case CullRow:
        return {Stage::Cull};
    case PolygonsRow:
        return m_trace->visiblePolygons.empty() ? Step{Stage::Image}
                                                : Step{Stage::Shade, m_trace->visiblePolygons[0]};
    default:
        return {Stage::Image};
    }
}

QModelIndex PipelineModel::index(int row, int column, const QModelIndex& parent) const
{
    if (!hasIndex(row, column, parent))
        return {};
    if (!parent.isValid())
        return createIndex(row, column, stageId);
    return createIndex(row, column, polygonId);
}

QModelIndex PipelineModel::parent(const QModelIndex& child) const
{
    if (!child.isValid() || child.internalId() != polygonId)
        return {};
    return createIndex(PolygonsRow, 0, stageId);
}

int PipelineModel::rowCount(const QModelIndex& parent) const
{
    if (!m_trace)
        return 0;
    if (!parent.isValid())
        return RowCount;
    if (parent.internalId() == stageId && parent.row() == PolygonsRow && parent.column() == 0)
        return m_fetched;
    return 0;
}

int PipelineModel::columnCount(const QModelIndex&) const
{
    return 2;
}

bool PipelineModel::hasChildren(const QModelIndex& parent) const
{
    if (!parent.isValid())
        return m_trace != nullptr;
    return parent.internalId() == stageId && parent.row() == PolygonsRow && parent.column() == 0 &&
           m_trace && !m_trace->visiblePolygons.empty();
}

bool PipelineModel::canFetchMore(const QModelIndex& parent) const
{
    return m_trace && !m_fetching && parent.isValid() && parent.internalId() == stageId &&
           parent.row() == PolygonsRow &&
           m_fetched < static_cast<int>(m_trace->visiblePolygons.size());
}

void PipelineModel::fetchMore(const QModelIndex& parent)
{
    // Later, not now: views ask for more while they are busy with a change of the model.
    if (!canFetchMore(parent) || m_fetchQueued)
        return;
    m_fetchQueued = true;
    QMetaObject::invokeMethod(
        this,
        [this] {
            m_fetchQueued = false;
            fetchUpTo(m_fetched);
        },
        Qt::QueuedConnection);
}

QVariant PipelineModel::headerData(int section, Qt::Orientation orientation, int role) const
{
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole)
        return {};
    return section == 0 ? tr("stage") : tr("what it did");
}

bool PipelineModel::isCurrent(const QModelIndex& index) const
{
    if (index.internalId() == polygonId)
        return m_current.polygon == m_trace->visiblePolygons[index.row()];
    return index.row() == rowOfStage(m_current.stage);
}

QVariant PipelineModel::data(const QModelIndex& index, int role) const
{
    if (!m_trace || !index.isValid())
        return {};
    const bool current = isCurrent(index);
    if (role == Qt::FontRole && current) {
        QFont bold;
        bold.setBold(true);
        return bold;
    }
    if (role == Qt::BackgroundRole && current)
        return QBrush(QColor(255, 220, 80, 120));
    if (role != Qt::DisplayRole && role != Qt::ToolTipRole)
        return {};
    if (index.internalId() == polygonId) {
        const int polygon = m_trace->visiblePolygons[index.row()];
        if (index.column() == 0)
            return tr("polygon %1").arg(polygon);
        return polygonSummary(index.row());
    }
    if (index.column() == 0) {
        static const char* names[] = {
            "0 Input", "1 Transform", "2 Fit", "3 Cull", "4 Shade, edge list, z-buffer", "5 Image"};
        return tr(names[index.row()]);
    }
    return summary(index.row());
}

QString PipelineModel::summary(int row) const
{
    const Trace& t = *m_trace;
    const Settings& s = t.settings;
    switch (row) {
    case InputRow:
        return tr("%1 polygons, %2 light(s), ambient (%3, %4, %5), %6 x %7 window")
            .arg(t.polygonCount())
            .arg(t.lightCount())
            .arg(text(s.ambient.r), text(s.ambient.g), text(s.ambient.b))
            .arg(s.width)
            .arg(s.height);
    case TransformRow: {
        QStringList ops;
        for (const Operation& op : s.operations)
            ops << QString::fromStdString(operationText(op));
        const QString view = tr("view rotate-x %1, rotate-y %2")
                                 .arg(text(s.viewPitchDegrees), text(s.viewYawDegrees));
        return ops.isEmpty()
                   ? tr("no model operations; %1").arg(view)
                   : tr("%1 operation(s): %2; %3").arg(ops.size()).arg(ops.join("; "), view);
    }
    case FitRow:
        if (!s.fit)
            return tr("off: coordinates kept as they are");
        return tr("scale %1, shift (%2, %3)")
            .arg(text(t.fit[0][0]), text(t.fit[3][0]), text(t.fit[3][1]));
    case CullRow:
        return tr("%1 polygons: %2 culled, %3 degenerate, %4 clipped, %5 visible")
            .arg(t.polygonCount())
            .arg(t.statusCount(PolygonStatus::Culled))
            .arg(t.statusCount(PolygonStatus::Degenerate))
            .arg(t.statusCount(PolygonStatus::Clipped))
            .arg(t.statusCount(PolygonStatus::Visible));
    case PolygonsRow:
        return tr("%1 visible polygons, in file order").arg(t.visiblePolygons.size());
    default:
        return tr("%1 pixels drawn; %2 polygons can be seen in it")
            .arg(m_pixelsDrawn)
            .arg(m_polygonsSeen);
    }
}

QString PipelineModel::polygonSummary(int slot) const
{
    const int polygon = m_trace->visiblePolygons[slot];
    const PolygonRecord& r = m_trace->polygons[polygon];
    const QString rows = r.rowCount == 0
                             ? tr("no scanline")
                             : tr("rows %1 to %2").arg(r.firstRow).arg(r.firstRow + r.rowCount - 1);
    return tr("%1, %2 pixels drawn, %3 kept").arg(rows).arg(r.pixelsDrawn).arg(r.pixelsFinal);
}

} // namespace pipestep
