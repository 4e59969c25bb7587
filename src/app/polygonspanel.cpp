// SPDX-License-Identifier: MIT
#include "polygonspanel.h"

#include "comparerun.h"
#include "exporttables.h"
#include "numbertext.h"
#include "panelexport.h"
#include "stepcontroller.h"
#include "ui_polygonspanel.h"

#include <QClipboard>
#include <QGuiApplication>
#include <QHeaderView>
#include <QItemSelectionModel>
#include <QRegularExpression>

namespace pipestep {

PolygonsPanel::PolygonsPanel(StepController* controller, QWidget* parent)
    : Panel(QStringLiteral("polygons"), tr("Polygons"), controller, parent),
      m_ui(new Ui::PolygonsPanel)
{
    auto* contents = new QWidget(this);
    m_ui->setupUi(contents);
    setWidget(contents);
    m_ui->polygonTable->setMinimumHeight(3 * fontMetrics().height()); // it scrolls

    m_proxy.setSourceModel(&m_model);
    m_proxy.setSortRole(Qt::UserRole); // numbers sort as numbers
    // Re-sorted and re-filtered when what they read changes (cursorChanged), not by the proxy
    // at every change of any cell: that looked at a million rows at each step.
    m_proxy.setDynamicSortFilter(false);
    m_proxy.setFilterKeyColumn(PolygonTableModel::Status);
    m_ui->polygonTable->setModel(&m_proxy);
    m_ui->polygonTable->verticalHeader()->hide();
    m_ui->polygonTable->sortByColumn(PolygonTableModel::Index, Qt::AscendingOrder);
    m_columns = new FittedColumns(m_ui->polygonTable, [this] {
        // The view measures only the rows in sight: the index column is as wide as the last.
        if (m_model.rowCount() == 0)
            return;
        const QString last = QString::number(m_model.rowCount() - 1);
        m_ui->polygonTable->setColumnWidth(
            PolygonTableModel::Index,
            std::max(m_ui->polygonTable->columnWidth(PolygonTableModel::Index),
                     m_ui->polygonTable->fontMetrics().horizontalAdvance(last + "00")));
    });

    connect(m_ui->statusFilter, &QComboBox::currentIndexChanged, this, &PolygonsPanel::filter);
    connect(m_ui->copyButton, &QPushButton::clicked, this, &PolygonsPanel::copyAsCsv);
    connect(m_ui->polygonTable->selectionModel(), &QItemSelectionModel::currentRowChanged, this,
            [this](const QModelIndex& current) {
                if (m_selecting || !current.isValid())
                    return;
                m_controller->selectPolygon(m_proxy.mapToSource(current).row());
            });
    connect(controller, &StepController::traceChanged, this, &PolygonsPanel::traceChanged);
    connect(controller, &StepController::cursorChanged, this, &PolygonsPanel::cursorChanged);
    connect(controller, &StepController::polygonSelected, this, &PolygonsPanel::showSelected);
}

PolygonsPanel::~PolygonsPanel()
{
    delete m_ui;
}

void PolygonsPanel::traceChanged()
{
    m_model.setTrace(m_controller->tracePointer());
    m_culled = -1; // sorted and filtered again at once
    cursorChanged();
    m_columns->fit(false);
    updateCount();
    showSelected(m_controller->selectedPolygon());
}

void PolygonsPanel::cursorChanged()
{
    if (!m_controller->hasTrace())
        return;
    const int64_t index = m_controller->index();
    m_model.setStep(index, m_controller->cursor().pixelsOwned());
    // The statuses a filter reads are known from the Cull step on; a column sorted by (but the
    // number, which never changes) may change at any step.
    const int culled = Cursor::culledAt(index) ? 1 : 0;
    const int column = m_proxy.sortColumn();
    if (culled != m_culled || (column >= 0 && column != PolygonTableModel::Index)) {
        m_proxy.invalidate();
        updateCount();
    }
    m_culled = culled;
    // The step fills cells in (n from Cull on, the cosines from each Shade step).
    m_columns->fit(true);
}

void PolygonsPanel::filter(int choice)
{
    // The statuses, then in compare mode the rows that differ from run A.
    static const char* statuses[] = {"", "visible", "culled", "degenerate", "clipped"};
    const bool differing = choice == kDiffering;
    m_proxy.setRowTest(differing ? std::function<bool(int)>(
                                       [this](int row) { return m_model.differsFromOther(row); })
                                 : nullptr);
    m_proxy.setFilterRegularExpression(
        choice == 0 || differing
            ? QRegularExpression()
            : QRegularExpression(QStringLiteral("^%1$").arg(statuses[choice])));
    updateCount();
}

void PolygonsPanel::setCompare(CompareRun* compare)
{
    connect(compare, &CompareRun::changed, this, [this, compare] {
        QComboBox* show = m_ui->statusFilter;
        if (compare->active() && m_controller->hasTrace()) {
            m_model.setOther(compare->aCursor().tracePointer(), compare->aCursor().index(),
                             compare->aCursor().pixelsOwned());
            if (show->count() == kDiffering)
                show->addItem(tr("differing from A"));
        } else {
            m_model.clearOther();
            if (show->currentIndex() == kDiffering)
                show->setCurrentIndex(0);
            if (show->count() > kDiffering)
                show->removeItem(kDiffering);
        }
        if (show->currentIndex() == kDiffering)
            filter(kDiffering); // what differs changes with the step
        m_columns->fit(true);
    });
}

void PolygonsPanel::updateCount()
{
    m_ui->countLabel->setText(tr("%1 of %2").arg(m_proxy.rowCount()).arg(m_model.rowCount()));
}

void PolygonsPanel::showSelected(int polygon)
{
    if (polygon < 0 || polygon >= m_model.rowCount())
        return;
    const QModelIndex row = m_proxy.mapFromSource(m_model.index(polygon, 0));
    if (!row.isValid())
        return; // filtered out
    m_selecting = true;
    m_ui->polygonTable->selectionModel()->setCurrentIndex(row, QItemSelectionModel::ClearAndSelect |
                                                                   QItemSelectionModel::Rows);
    m_ui->polygonTable->scrollTo(row);
    m_selecting = false;
}

void PolygonsPanel::copyAsCsv()
{
    // polygons.csv's table, written by the same writer, for the selected rows or every row
    // shown, in the order shown; what a lesson's question keeps back stays "?".
    if (!m_controller->hasTrace())
        return;
    QList<int> rows;
    for (const QModelIndex& index : m_ui->polygonTable->selectionModel()->selectedRows())
        rows << index.row();
    if (rows.isEmpty())
        for (int r = 0; r < m_proxy.rowCount(); ++r)
            rows << r;
    std::sort(rows.begin(), rows.end());
    PolygonsCsvRows chosen;
    for (int r : rows)
        chosen.polygons.push_back(m_proxy.mapToSource(m_proxy.index(r, 0)).row());
    chosen.withheld = m_model.withheld();
    const Cursor& cursor = m_controller->cursor();
    std::vector<uint32_t> drawn(cursor.trace().polygons.size());
    for (size_t p = 0; p < drawn.size(); ++p)
        drawn[p] = cursor.pixelsDrawnSoFar(static_cast<int>(p));
    const QByteArray csv =
        polygonsCsv(cursor.trace(), cursor.index(), drawn, cursor.pixelsOwned(), chosen);
    QGuiApplication::clipboard()->setText(QString::fromUtf8(csv));
}

std::optional<QImage> PolygonsPanel::snapshotPicture(const QString& at) const
{
    // The ledger in the order shown, 30 rows from the selected polygon's (all are in the CSVs).
    const int selected =
        m_controller->selectedPolygon() >= 0
            ? m_proxy.mapFromSource(m_model.index(m_controller->selectedPolygon(), 0)).row()
            : 0;
    return documentImage(tableHtml(tr("Polygons %1").arg(at), m_proxy,
                                   std::max(0, std::min(selected - 5, m_proxy.rowCount() - 30)),
                                   30),
                         1600);
}

} // namespace pipestep
