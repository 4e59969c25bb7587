// SPDX-License-Identifier: MIT
#include "pipelinemodel.h"

#include "currentrow.h"
#include "numbertext.h"

#include <algorithm>

namespace pipestep {

namespace {
QString text(double value, int digits = 5)
{
    return QString::fromStdString(significantText(value, digits));
}
} // namespace

PipelineModel::PipelineModel(QObject* parent) : QAbstractTableModel(parent) {}

int PipelineModel::rowOf(Stage stage)
{
    switch (stage) {
    case Stage::Input:
        return InputRow;
    case Stage::Transform:
        return TransformRow;
    case Stage::Fit:
        return FitRow;
    case Stage::Cull:
        return CullRow;
    case Stage::Image:
        return ImageRow;
    default:
        return PolygonsRow;
    }
}

void PipelineModel::setTrace(std::shared_ptr<const Trace> trace)
{
    beginResetModel();
    m_trace = std::move(trace);
    // Stage 5's sentence, worked out once a run (the Image step is the run's end).
    m_imageSummary =
        m_trace ? QString::fromStdString(m_trace->imageSummary(m_trace->finalBuffers)) : QString();
    endResetModel();
}

void PipelineModel::setCurrent(const Step& step)
{
    const int before = rowOf(m_current.stage);
    m_current = step;
    for (int row : {before, rowOf(step.stage)})
        if (m_trace)
            emit dataChanged(index(row, 0), index(row, 1));
}

Step PipelineModel::stepFor(int row) const
{
    switch (row) {
    case InputRow:
        return {Stage::Input};
    case TransformRow:
        return {Stage::Transform};
    case FitRow:
        return {Stage::Fit};
    case CullRow:
        return {Stage::Cull};
    case PolygonsRow:
        if (m_trace && !m_trace->visiblePolygons.empty())
            return {Stage::Shade, m_trace->visiblePolygons[0]};
        return {Stage::Image};
    default:
        return {Stage::Image};
    }
}

int PipelineModel::rowCount(const QModelIndex& parent) const
{
    return parent.isValid() || !m_trace ? 0 : RowCount;
}

int PipelineModel::columnCount(const QModelIndex& parent) const
{
    return parent.isValid() ? 0 : 2;
}

QVariant PipelineModel::headerData(int section, Qt::Orientation orientation, int role) const
{
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole)
        return {};
    return section == 0 ? tr("stage") : tr("what it did");
}

QVariant PipelineModel::data(const QModelIndex& index, int role) const
{
    if (!m_trace || !index.isValid())
        return {};
    const bool current = index.row() == rowOf(m_current.stage);
    if (current && (role == Qt::FontRole || role == Qt::BackgroundRole))
        return currentRowStyle(role);
    if (role != Qt::DisplayRole && role != Qt::ToolTipRole)
        return {};
    if (index.column() == 0) {
        const LectureStep& step = lectureSteps()[static_cast<size_t>(index.row())];
        return QStringLiteral("%1 %2").arg(QString::fromLatin1(step.number), tr(step.title));
    }
    return summary(index.row());
}

QString PipelineModel::summary(int row) const
{
    const Trace& t = *m_trace;
    const Settings& s = t.settings;
    // A stage still to come has done nothing yet.
    const int now = rowOf(m_current.stage);
    if (row > now)
        return tr("(still to come)");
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
    case PolygonsRow: {
        QString text = tr("%1 visible polygons, one after another").arg(t.visiblePolygons.size());
        if (m_current.polygon >= 0) {
            const auto& visible = t.visiblePolygons;
            const auto at = std::lower_bound(visible.begin(), visible.end(), m_current.polygon);
            text += tr("; now polygon %1, number %2 of them")
                        .arg(m_current.polygon)
                        .arg(at - visible.begin() + 1);
        }
        return text;
    }
    default:
        return m_imageSummary;
    }
}

} // namespace pipestep
