// SPDX-License-Identifier: MIT
#include "pipelinepanel.h"

#include "panelexport.h"
#include "stepcontroller.h"
#include "ui_pipelinepanel.h"

#include <QHeaderView>

namespace pipestep {

PipelinePanel::PipelinePanel(StepController* controller, QWidget* parent)
    : Panel(QStringLiteral("pipeline"), tr("Pipeline"), controller, parent),
      m_ui(new Ui::PipelinePanel)
{
    auto* contents = new QWidget(this);
    m_ui->setupUi(contents);
    setWidget(contents);
    // Short enough to share a projector's column with a lesson; the views scroll.
    const int line = fontMetrics().height();
    m_ui->stageTable->setMinimumHeight(3 * line);
    m_ui->orderList->setMinimumHeight(2 * line);
    m_ui->stageTable->setModel(&m_model);
    m_ui->stageTable->verticalHeader()->hide();
    m_ui->stageTable->horizontalHeader()->setStretchLastSection(true);
    m_ui->stageTable->setWordWrap(true); // "what it did" is read, not scrolled
    m_ui->stageTable->verticalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    m_ui->orderList->setModel(&m_order);
    m_ui->splitter->setSizes({220, 300});
    auto goToStage = [this](const QModelIndex& index) {
        m_controller->goTo(m_model.stepFor(index.row()));
    };
    auto goToPolygon = [this](const QModelIndex& index) {
        m_controller->goTo({Stage::Shade, m_order.polygonAt(index.row())});
    };
    connect(m_ui->stageTable, &QTableView::clicked, this, goToStage);
    connect(m_ui->stageTable, &QTableView::activated, this, goToStage);
    connect(m_ui->orderList, &QListView::clicked, this, goToPolygon);
    connect(m_ui->orderList, &QListView::activated, this, goToPolygon);
    connect(controller, &StepController::traceChanged, this, &PipelinePanel::traceChanged);
    connect(controller, &StepController::cursorChanged, this, &PipelinePanel::cursorChanged);
}

PipelinePanel::~PipelinePanel()
{
    delete m_ui;
}

void PipelinePanel::traceChanged()
{
    m_model.setTrace(m_controller->tracePointer());
    m_order.setTrace(m_controller->tracePointer());
    m_ui->stageTable->resizeColumnToContents(0);
    m_ui->stageTable->resizeRowsToContents();
    cursorChanged();
}

void PipelinePanel::cursorChanged()
{
    if (!m_controller->hasTrace())
        return;
    const Step step = m_controller->step();
    m_model.setCurrent(step);
    m_order.setStep(m_controller->index(), step.polygon);
    m_ui->orderList->viewport()->update(); // the counts of the rows in sight
    const QModelIndex stage = m_model.index(PipelineModel::rowOf(step.stage), 0);
    m_ui->stageTable->setCurrentIndex(stage);
    const int row = m_order.rowOf(step.polygon);
    if (row >= 0) {
        m_ui->orderList->setCurrentIndex(m_order.index(row));
        m_ui->orderList->scrollTo(m_order.index(row));
    }
}

std::optional<QImage> PipelinePanel::snapshotPicture(const QString& at) const
{
    return documentImage(tableHtml(tr("The pipeline %1").arg(at), m_model, 0, m_model.rowCount()));
}

} // namespace pipestep
