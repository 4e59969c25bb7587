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
    if (!lesson->hasLesson())
        return {};
    AnswerGuard::Shown shown;
    shown.polygon = m_controller->selectedPolygon();
    if (const std::optional<QPoint> pixel = m_controller->selectedPixel())
        shown.pixel = std::pair(pixel->x(), pixel->y());
    return AnswerGuard(lesson->openQuestion(), lesson->unansweredOnThisRun(), shown);
}

void AnswerCovering::refresh()
{
    const AnswerGuard guard = this->guard();
    m_panels.polygons->model().setWithheld(guard.ledgerCells());
    m_panels.viewport->setGuard(guard);
    for (QDockWidget* panel : m_all) {
        const std::string name = panelName(panel).toStdString();
        const bool cover = guard.covers(name);
        auto* sheet =
            panel->widget()->findChild<AnswerCover*>(QString(), Qt::FindDirectChildrenOnly);
        if (!sheet && cover)
            sheet = new AnswerCover(panel->widget());
        if (sheet) {
            sheet->setLater(!guard.coversForTheOpenQuestion(name));
            sheet->setVisible(cover);
            sheet->raise();
        }
        // Under the sheet nothing takes the keyboard either: no Tab into a covered table and
        // no Ctrl+C of its cells, no Copy as CSV by Space.
        panel->widget()->setEnabled(!cover);
    }
    emit mistakesWithheld(guard.hidesMistakes());
}

} // namespace pipestep
