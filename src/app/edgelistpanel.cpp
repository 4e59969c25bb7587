// SPDX-License-Identifier: MIT
#include "edgelistpanel.h"

#include "explanation.h"
#include "panelexport.h"
#include "stepcontroller.h"
#include "ui_edgelistpanel.h"

#include <QHeaderView>
#include <QTimer>

#include <climits>

namespace pipestep {

EdgeListPanel::EdgeListPanel(StepController* controller, QWidget* parent)
    : Panel(QStringLiteral("edge-list"), tr("Edge list"), controller, parent),
      m_ui(new Ui::EdgeListPanel), m_refresh(new LazyRefresh(this, [this] { refreshNow(); }))
{
    auto* contents = new QWidget(this);
    m_ui->setupUi(contents);
    setWidget(contents);
    m_ui->edgeTable->setModel(&m_model);
    // The row's working takes what room the table leaves, and scrolls: it never pushes a
    // lesson's words above it out of sight.
    m_ui->working->setMinimumHeight(0);
    m_ui->working->setSizePolicy(QSizePolicy::Preferred, QSizePolicy::Expanding);
    m_ui->layout->setStretch(1, 3); // the table
    m_ui->layout->setStretch(2, 2); // the working
    m_columns = new FittedColumns(m_ui->edgeTable);
    m_ui->edgeTable->verticalHeader()->hide();
    m_ui->edgeTable->horizontalHeader()->setStretchLastSection(false); // every column whole
    // A tab behind others scrolled to a view it did not have: brought forward, again, once it
    // has its size.
    connect(this, &QDockWidget::visibilityChanged, this, [this](bool visible) {
        if (visible)
            QTimer::singleShot(0, this, &EdgeListPanel::scrollToCurrentRow);
    });
    follow(ThePolygon);
}

EdgeListPanel::~EdgeListPanel()
{
    delete m_ui;
}

QString EdgeListPanel::heading() const
{
    m_refresh->current();
    return m_ui->heading->text();
}

void EdgeListPanel::refresh()
{
    // Whether a row is worked out under the table sets the panel's least height, which the
    // column's layout needs even while the panel is behind another tab: decided at once.
    m_ui->working->setVisible(rowBeingDrawn() >= 0);
    m_refresh->request();
}

int EdgeListPanel::rowBeingDrawn() const
{
    const int p = m_controller->selectedPolygon();
    if (!m_controller->hasTrace() || p < 0 ||
        m_controller->trace().polygons[p].status != PolygonStatus::Visible)
        return -1;
    const Step step = m_controller->step();
    return step.polygon == p && step.stage == Stage::ZBuffer ? step.scanline : -1;
}

void EdgeListPanel::refreshNow()
{
    m_ui->working->clear(); // a row is worked out only while the z-buffer draws it
    m_ui->working->setVisible(rowBeingDrawn() >= 0);
    const int p = m_controller->selectedPolygon();
    if (!m_controller->hasTrace() || p < 0) {
        m_model.setRows({}, 0, -1, -1);
        m_ui->heading->setText(tr("Step into a polygon, or select one, to see its edge list."));
        return;
    }
    const Trace& trace = m_controller->trace();
    const PolygonRecord& record = trace.polygons[p];
    const Cursor& cursor = m_controller->cursor();
    if (!cursor.hasCulled()) {
        m_model.setRows({}, 0, -1, -1);
        m_ui->heading->setText(
            tr("Which polygons get an edge list is decided at step 4, Cull, still to come."));
        return;
    }
    if (record.status == PolygonStatus::Visible && !cursor.hasEdgeList(p)) {
        m_model.setRows({}, 0, -1, -1);
        m_ui->heading->setText(tr("Polygon %1's edge list is made at its Edge list step, step "
                                  "%2; not yet at this step.")
                                   .arg(p)
                                   .arg(Cursor::indexOf(trace, {Stage::EdgeList, p}) + 1));
        return;
    }
    if (record.status != PolygonStatus::Visible) {
        m_model.setRows({}, 0, -1, -1);
        m_ui->heading->setText(tr("Polygon %1 is %2: it gets no edge list.")
                                   .arg(p)
                                   .arg(QString::fromStdString(statusName(record.status))));
        return;
    }
    // How much of the polygon the z-buffer holds at this step.
    const Step step = m_controller->step();
    const int64_t end = Cursor::indexOf(trace, {Stage::ZBuffer, p, -1});
    int drawnUpTo = -1, current = -1;
    if (step.polygon == p && step.stage == Stage::ZBuffer) {
        drawnUpTo = step.scanline < 0 ? INT_MAX : step.scanline;
        current = step.scanline;
    } else if (m_controller->index() > end) {
        drawnUpTo = INT_MAX;
    }
    const std::vector<EdgeRow> rows = m_controller->cursor().edgeList(p);
    m_model.setRows(rows, trace.width(), drawnUpTo, current, trace.rules.span);
    m_columns->fit(false);
    QString text =
        record.rowCount == 0
            ? tr("Polygon %1 covers no scanline centre (ymin <= y + 0.5 < ymax holds for "
                 "no y in the window).")
                  .arg(p)
            : tr("Polygon %1: scanlines %2 to %3 (%4 rows).")
                  .arg(p)
                  .arg(record.firstRow)
                  .arg(record.firstRow + record.rowCount - 1)
                  .arg(record.rowCount);
    // Which samples these are, as the convention in force takes them.
    text += trace.settings.convention == Convention::Comp261
                ? tr(" The comp261 convention: each row sampled at whole y, pixels at whole x "
                     "(xL <= x < xR); a row at y = ymax is listed, not drawn.")
                : tr(" Sampled at pixel centres: y + 0.5, and pixels xL <= x + 0.5 < xR.");
    // The scanline being drawn, worked out: its crossings and the pixels its span covers.
    if (current >= 0)
        for (const EdgeRow& row : rows)
            if (row.y == current)
                m_ui->working->setHtml(
                    QString::fromStdString(explanationHtml(rowExplanation(trace, p, row))));
    if (current >= 0)
        text += tr(" The z-buffer is at scanline %1.").arg(current);
    else if (drawnUpTo == INT_MAX)
        text += tr(" All its rows are in the z-buffer.");
    else
        text += tr(" Not drawn yet at this step.");
    m_ui->heading->setText(text);
    scrollToCurrentRow();
}

void EdgeListPanel::scrollToCurrentRow()
{
    const int row = m_model.rowOf(m_model.currentScanline());
    if (row >= 0)
        m_ui->edgeTable->scrollTo(m_model.index(row, 0), QAbstractItemView::PositionAtCenter);
}

std::optional<QImage> EdgeListPanel::snapshotPicture(const QString&) const
{
    const EdgeListModel& rows = const_cast<EdgeListPanel*>(this)->model();
    return documentImage(tableHtml(heading(), rows, 0, rows.rowCount()));
}

} // namespace pipestep
