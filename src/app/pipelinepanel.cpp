#include "pipelinepanel.h"

#include "stepcontroller.h"
#include "ui_pipelinepanel.h"

#include <QHeaderView>

namespace pipestep {

PipelinePanel::PipelinePanel(StepController* controller, QWidget* parent)
    : QDockWidget(tr("Pipeline"), parent), m_ui(new Ui::PipelinePanel), m_controller(controller)
{
    setObjectName("pipelinePanel");
    auto* contents = new QWidget(this);
    m_ui->setupUi(contents);
    setWidget(contents);
    m_ui->stageTree->setModel(&m_model);
    m_ui->stageTree->header()->setStretchLastSection(true);
    connect(m_ui->stageTree, &QTreeView::clicked, this,
            [this](const QModelIndex& index) { m_controller->goTo(m_model.stepFor(index)); });
    connect(m_ui->stageTree, &QTreeView::activated, this,
            [this](const QModelIndex& index) { m_controller->goTo(m_model.stepFor(index)); });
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
    m_ui->stageTree->expand(m_model.index(PipelineModel::PolygonsRow, 0));
    m_ui->stageTree->resizeColumnToContents(0);
    cursorChanged();
}

void PipelinePanel::cursorChanged()
{
    if (!m_controller->hasTrace())
        return;
    const Step step = m_controller->step();
    m_model.setCurrent(step);
    const QModelIndex current = m_model.indexOf(step);
    m_ui->stageTree->setCurrentIndex(current);
    m_ui->stageTree->scrollTo(current);
}

} // namespace pipestep
