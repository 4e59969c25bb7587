// SPDX-License-Identifier: MIT
#include "steppingcontrols.h"

#include "stepcontroller.h"

#include <QAction>
#include <QActionGroup>
#include <QComboBox>
#include <QToolBar>

namespace pipestep {

SteppingControls::SteppingControls(StepController* controller, const Actions& actions,
                                   QToolBar* toolBar)
    : QObject(toolBar)
{
    m_granularity = new QComboBox(toolBar);
    m_granularity->setObjectName("granularityChoice");
    m_granularity->addItems({tr("by stage"), tr("by polygon"), tr("by scanline")});
    m_granularity->setToolTip(tr("How far one step (F10) goes"));
    m_granularity->setSizeAdjustPolicy(QComboBox::AdjustToContents); // whole in any font
    m_granularity->setSizePolicy(QSizePolicy::Minimum, QSizePolicy::Fixed);
    m_granularity->setCurrentIndex(static_cast<int>(controller->granularity()));
    toolBar->addSeparator();
    toolBar->addWidget(m_granularity);

    connect(actions.step, &QAction::triggered, controller, &StepController::stepForward);
    connect(actions.back, &QAction::triggered, controller, &StepController::stepBack);
    connect(actions.toEnd, &QAction::triggered, controller, &StepController::runToEnd);
    connect(actions.reset, &QAction::triggered, controller, &StepController::reset);
    connect(actions.nextStage, &QAction::triggered, controller, &StepController::nextStage);
    connect(actions.previousStage, &QAction::triggered, controller, &StepController::previousStage);
    const QList<QAction*> stepping = {actions.step,  actions.back,      actions.toEnd,
                                      actions.reset, actions.nextStage, actions.previousStage};
    auto enable = [controller, stepping] {
        for (QAction* action : stepping)
            action->setEnabled(controller->hasTrace());
    };
    connect(controller, &StepController::traceChanged, this, enable);
    enable();

    const QList<QAction*> granularities = actions.granularities;
    auto* group = new QActionGroup(this);
    for (int i = 0; i < granularities.size(); ++i) {
        group->addAction(granularities[i]);
        connect(granularities[i], &QAction::triggered, controller,
                [controller, i] { controller->setGranularity(static_cast<Granularity>(i)); });
    }
    granularities[static_cast<int>(controller->granularity())]->setChecked(true);
    connect(m_granularity, &QComboBox::currentIndexChanged, controller,
            [controller](int i) { controller->setGranularity(static_cast<Granularity>(i)); });
    connect(controller, &StepController::granularityChanged, this,
            [this, granularities](Granularity g) {
                granularities[static_cast<int>(g)]->setChecked(true);
                const QSignalBlocker block(m_granularity);
                m_granularity->setCurrentIndex(static_cast<int>(g));
            });
}

} // namespace pipestep
