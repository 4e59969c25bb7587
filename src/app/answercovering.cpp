// SPDX-License-Identifier: MIT
#include "answercovering.h"

#include "answercover.h"
#include "lessonpanel.h"
#include "panel.h"
#include "polygonspanel.h"
#include "stepcontroller.h"
#include "viewportpanel.h"

#include <QDockWidget>

namespace pipestep {

QString panelName(const QDockWidget* panel)
{
    const auto* named = qobject_cast<const Panel*>(panel);
    return named ? named->id() : QString();
}

AnswerCovering::AnswerCovering(StepController* controller, const Panels& panels,
                               QList<QDockWidget*> all, QObject* parent)
    : QObject(parent), m_controller(controller), m_panels(panels), m_all(std::move(all))
{
    connect(panels.lesson, &LessonPanel::questionsChanged, this, &AnswerCovering::refresh);
    // What is shown changes with the step and the selection; what stays hidden follows it.
    for (auto changed : {&StepController::traceChanged, &StepController::cursorChanged})
        connect(controller, changed, this, &AnswerCovering::refresh);
    connect(controller, &StepController::polygonSelected, this, &AnswerCovering::refresh);
    connect(controller, &StepController::pixelSelected, this, &AnswerCovering::refresh);
}

AnswerGuard AnswerCovering::guard() const
{
    const LessonPanel* lesson = m_panels.lesson;
    return lesson->hasLesson()
               ? AnswerGuard(lesson->openQuestion(), lesson->unansweredOnThisRun(),
                             {m_controller->selectedPolygon(), m_controller->selectedPixel()})
               : AnswerGuard();
}

void AnswerCovering::refresh()
{
    const AnswerGuard guard = this->guard();
    m_panels.polygons->model().setWithheld(guard.ledgerCells());
    m_panels.viewport->setGuard(guard);
    const QStringList covered = guard.coveredPanels();
    for (QDockWidget* panel : m_all) {
        const QString name = panelName(panel);
        const bool cover = covered.contains(name);
        auto* sheet =
            panel->widget()->findChild<AnswerCover*>(QString(), Qt::FindDirectChildrenOnly);
        if (!sheet && cover)
            sheet = new AnswerCover(panel->widget());
        if (sheet) {
            sheet->setLater(!guard.coversForTheOpenQuestion(name));
            sheet->setVisible(cover);
            sheet->raise();
        }
    }
    emit mistakesWithheld(guard.hidesMistakes());
}

} // namespace pipestep
