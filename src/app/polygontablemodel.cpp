// SPDX-License-Identifier: MIT
#include "polygontablemodel.h"

#include "colourimage.h"
#include "cursor.h"
#include "exporttables.h"
#include "numbertext.h"
#include "swatch.h"

#include <QColor>

namespace pipestep {

namespace {
QString rounded(double value)
{
    return QString::fromStdString(fixedText(value, 4));
}

QString readable(double value)
{
    return QString::fromStdString(readableText(value, 4));
}
} // namespace

PolygonTableModel::PolygonTableModel(QObject* parent) : QAbstractTableModel(parent) {}

void PolygonTableModel::setTrace(std::shared_ptr<const Trace> trace)
{
    // A re-run of the same scene with as many lights (the view turned, the ambient changed)
    // changes the cells, not the table: the rows stay in their place, sorted by index as they
    // were, and only what shows them is redrawn.
    if (m_trace && trace && trace->polygonCount() == m_trace->polygonCount() &&
        lightColumns(trace.get()) == lightColumns()) {
        m_trace = std::move(trace);
        m_index = 0;
        m_logPosition = 0;
        m_owned.assign(m_trace->polygons.size(), 0);
        if (rowCount() > 0)
            emit dataChanged(index(0, Index + 1), index(rowCount() - 1, columnCount() - 1));
        return;
    }
    beginResetModel();
    m_trace = std::move(trace);
    m_index = 0;
    m_logPosition = 0;
    m_owned.assign(m_trace ? m_trace->polygons.size() : 0, 0);
    endResetModel();
}

void PolygonTableModel::setStep(int64_t step, const std::vector<uint32_t>& owned)
{
    if (!m_trace)
        return;
    // The status, its reason and n change only where the step crosses the Cull step; the
    // cosines, colours and pixels from step to step. Saying only that keeps the sorted and
    // filtered view from sorting a million rows again at every step (by index, by status).
    const bool statusesChanged = Cursor::culledAt(m_index) != Cursor::culledAt(step);
    m_index = step;
    m_logPosition = Cursor::logPositionAt(*m_trace, step);
    // Copied into the room of the step before: a million counts are not fresh memory each step.
    m_owned.assign(owned.begin(), owned.end());
    m_owned.resize(m_trace->polygons.size());
    if (rowCount() > 0)
        emit dataChanged(index(0, statusesChanged ? 0 : FirstCosine),
                         index(rowCount() - 1, columnCount() - 1));
}

int PolygonTableModel::lightColumns(const Trace* trace)
{
    // A cosine a light, and on shiny surfaces each light's max(0, r . v)^p after them.
    const int lights = trace ? std::max(1, trace->lightCount()) : 1;
    return trace && trace->shiny() ? 2 * lights : lights;
}

int PolygonTableModel::lightColumns() const
{
    return lightColumns(m_trace.get());
}

int PolygonTableModel::rowCount(const QModelIndex& parent) const
{
    return parent.isValid() || !m_trace ? 0 : m_trace->polygonCount();
}

int PolygonTableModel::columnCount(const QModelIndex& parent) const
{
    return parent.isValid() ? 0 : keptColumn() + 1 + (m_other ? kLedgerQuantities : 0);
}

void PolygonTableModel::setOther(std::shared_ptr<const Trace> a, int64_t index,
                                 const std::vector<uint32_t>& owned)
{
    const bool columnsCome = !m_other;
    if (columnsCome)
        beginInsertColumns({}, otherColumn(), otherColumn() + kLedgerQuantities - 1);
    m_other = std::move(a);
    m_otherIndex = index;
    m_otherLog = Cursor::logPositionAt(*m_other, index);
    m_otherOwned.assign(owned.begin(), owned.end());
    if (columnsCome)
        endInsertColumns();
    else if (rowCount() > 0)
        emit dataChanged(this->index(0, otherColumn()),
                         this->index(rowCount() - 1, columnCount() - 1));
}

void PolygonTableModel::clearOther()
{
    if (!m_other)
        return;
    beginRemoveColumns({}, otherColumn(), otherColumn() + kLedgerQuantities - 1);
    m_other.reset();
    m_otherOwned.clear();
    endRemoveColumns();
}

bool PolygonTableModel::differsFromOther(int p) const
{
    if (!m_other || !m_trace || p >= m_other->polygonCount())
        return false;
    for (int q = 0; q < kLedgerQuantities; ++q) {
        const auto quantity = static_cast<LedgerQuantity>(q);
        if (!(ledgerNumbers(shown(), p, quantity) == ledgerNumbers(other(), p, quantity)))
            return true;
    }
    return false;
}

QVariant PolygonTableModel::headerData(int section, Qt::Orientation orientation, int role) const
{
    if (orientation != Qt::Horizontal)
        return {};
    if (role == Qt::ToolTipRole) {
        if (section == Normal)
            return tr("The lecture's n = (v2 - v1) x (v3 - v2), in screen space");
        if (section >= Nx && section <= Nz)
            return tr("The unit normal n^ = n / |n|, n = (v2 - v1) x (v3 - v2)");
        if (section >= FirstCosine && section < reflectanceColumn())
            return section < FirstCosine + cosineColumns()
                       ? tr("cos = n^ . d^ for this light; only visible polygons are shaded")
                       : tr("max(0, r . v)^p for this light, r = 2 (n^ . d^) n^ - d^, 0 when "
                            "the light is behind: its highlight is ks I times it");
        if (section >= reflectanceColumn() && section < colourColumn())
            return tr("Reflectance 0-255, from the scene file");
        if (section >= colourColumn() && section <= swatchColumn())
            return m_trace && m_trace->shiny() ? tr("The colour, Lambert's and the highlight, 0-1")
                                               : tr("The Lambert colour, 0-1");
        if (section == drawnColumn())
            return tr("Pixels it has written up to this step (z < depth: the depth test passed)");
        if (section == keptColumn())
            return tr("Pixels it owns in the z-buffer at this step (at the Image step, in the "
                      "final image)");
        return {};
    }
    if (role != Qt::DisplayRole)
        return {};
    if (m_other && section >= otherColumn())
        return ledgerHeading(static_cast<LedgerQuantity>(section - otherColumn()));
    switch (section) {
    case Index:
        return tr("#");
    case Status:
        return tr("status");
    case Reason:
        return tr("reason");
    case Normal:
        return tr("n");
    case Nx:
        return tr("n^x");
    case Ny:
        return tr("n^y");
    case Nz:
        return tr("n^z");
    default:
        break;
    }
    if (section < reflectanceColumn()) {
        const int k = (section - FirstCosine) % cosineColumns();
        const bool cosine = section < FirstCosine + cosineColumns();
        if (cosineColumns() == 1)
            return cosine ? tr("cos") : tr("spec");
        return (cosine ? tr("cos %1") : tr("spec %1")).arg(k + 1);
    }
    const char* rest[] = {"R", "G", "B", "r", "g", "b", "colour", "written", "owned"};
    return tr(rest[section - reflectanceColumn()]);
}

void PolygonTableModel::setWithheld(std::vector<std::pair<int, unsigned>> parts)
{
    if (parts == m_withheld)
        return;
    m_withheld = std::move(parts);
    if (rowCount() > 0)
        emit dataChanged(index(0, 0), index(rowCount() - 1, columnCount() - 1));
}

bool PolygonTableModel::isWithheld(int polygon, int column) const
{
    unsigned part = 0;
    if (m_other && column >= otherColumn())
        part = ~0u; // run A's numbers of the polygon could tell a question of its run
    else if (column >= Reason && column <= Nz)
        part = NormalPart; // the reason quotes n.z
    else if (column >= FirstCosine && column < reflectanceColumn())
        part = CosinePart;
    else if (column >= colourColumn() && column <= swatchColumn())
        part = ColourPart;
    else if (column == drawnColumn())
        part = DrawnPart;
    else if (column == keptColumn())
        part = KeptPart;
    for (const auto& [p, parts] : m_withheld)
        if (p == polygon && (parts & part))
            return true;
    return false;
}

QVariant PolygonTableModel::data(const QModelIndex& index, int role) const
{
    if (!m_trace || !index.isValid())
        return {};
    const int p = index.row(), column = index.column();
    if (!m_withheld.empty() && isWithheld(p, column))
        return withheldData(role);
    if (m_other && column >= otherColumn())
        return otherRunData(p, column, role);
    const PolygonRecord& record = m_trace->polygons[p];
    // What the step knows: nothing of stage 3 before Cull, no shading before the polygon's own.
    const bool culled = Cursor::culledAt(m_index);
    // (Looked up only for the columns it decides: sorting by index asks for every row.)
    const bool shadedColumn = (column >= FirstCosine && column < reflectanceColumn()) ||
                              (column >= colourColumn() && column <= swatchColumn());
    const bool notYet = (column >= Status && column <= Nz && !culled) ||
                        (shadedColumn && !Cursor::shadedAt(*m_trace, m_index, p));
    if (notYet) {
        if (role == Qt::ToolTipRole)
            return column < FirstCosine ? tr("Known from the Cull step on")
                                        : tr("Known from this polygon's Shade step on");
        return {};
    }
    const bool visible = record.status == PolygonStatus::Visible;
    const bool exact = role == Qt::UserRole;
    if (role == Qt::DecorationRole && column == swatchColumn() && visible)
        return swatch(QColor(toByte(record.colour.r, truncates()),
                             toByte(record.colour.g, truncates()),
                             toByte(record.colour.b, truncates())));
    if (role == Qt::TextAlignmentRole && column != Status && column != Reason && column != Normal)
        return QVariant(Qt::AlignRight | Qt::AlignVCenter);
    if (role == Qt::ToolTipRole && column == Reason)
        return QString::fromStdString(m_trace->statusReason(p));
    if (role != Qt::DisplayRole && !exact)
        return {};

    return value(p, column, exact);
}

QVariant PolygonTableModel::withheldData(int role)
{
    if (role == Qt::DisplayRole || role == Qt::UserRole)
        return QStringLiteral("?");
    if (role == Qt::ToolTipRole)
        return tr("A question of the lesson asks for this: answer it first.");
    if (role == Qt::TextAlignmentRole)
        return QVariant(Qt::AlignCenter);
    return {};
}

QVariant PolygonTableModel::otherRunData(int p, int column, int role) const
{
    // A's value where it differs from B's, exactly; nothing where they agree.
    const auto quantity = static_cast<LedgerQuantity>(column - otherColumn());
    if (role != Qt::DisplayRole && role != Qt::UserRole && role != Qt::ToolTipRole)
        return {};
    const LedgerNumbers a = ledgerNumbers(other(), p, quantity);
    if (a == ledgerNumbers(shown(), p, quantity))
        return {};
    const QString exact = ledgerText(a, quantity, true);
    if (role == Qt::ToolTipRole)
        return tr("In run A: %1").arg(exact.isEmpty() ? tr("not known at this step") : exact);
    return role == Qt::UserRole ? exact : ledgerText(a, quantity, false);
}

QVariant PolygonTableModel::value(int p, int column, bool exact) const
{
    const PolygonRecord& record = m_trace->polygons[p];
    const bool visible = record.status == PolygonStatus::Visible;
    const bool degenerate = record.status == PolygonStatus::Degenerate;
    auto number = [&](double value) -> QVariant {
        return exact ? QVariant(value) : QVariant(rounded(value));
    };
    switch (column) {
    case Index:
        return p;
    case Status:
        return QString::fromStdString(statusName(record.status));
    case Reason:
        return QString::fromStdString(m_trace->statusReason(p));
    case Normal:
        if (exact)
            return QStringLiteral("(%1, %2, %3)")
                .arg(QString::fromStdString(numberText(record.normal.x)),
                     QString::fromStdString(numberText(record.normal.y)),
                     QString::fromStdString(numberText(record.normal.z)));
        return QStringLiteral("(%1, %2, %3)")
            .arg(readable(record.normal.x), readable(record.normal.y), readable(record.normal.z));
    case Nx:
    case Ny:
    case Nz:
        return degenerate ? QVariant() : number(record.unitNormal()[column - Nx]);
    default:
        break;
    }
    if (column < reflectanceColumn()) {
        const int k = (column - FirstCosine) % cosineColumns();
        if (!visible || k >= m_trace->lightCount())
            return {};
        return number(column < FirstCosine + cosineColumns() ? m_trace->cosine(p, k)
                                                             : m_trace->highlightPower(p, k));
    }
    if (column < colourColumn()) {
        const double reflectance =
            m_trace->scene->polygons[p].reflectance[column - reflectanceColumn()];
        return exact ? QVariant(reflectance)
                     : QVariant(QString::fromStdString(numberText(reflectance)));
    }
    if (column < swatchColumn())
        return visible ? number(record.colour[column - colourColumn()]) : QVariant();
    if (column == swatchColumn())
        return visible ? QColor(toByte(record.colour.r, truncates()),
                                toByte(record.colour.g, truncates()),
                                toByte(record.colour.b, truncates()))
                             .name()
                       : QVariant();
    if (column == drawnColumn())
        return Cursor::pixelsDrawnAt(*m_trace, m_logPosition, p);
    return m_owned[p];
}

} // namespace pipestep
