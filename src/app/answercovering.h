// SPDX-License-Identifier: MIT
#pragma once

#include "answerguard.h"
#include "panels.h"

#include <QList>
#include <QObject>

class QDockWidget;

namespace pipestep {

class StepController;

// What a lesson's unanswered questions ask is on no view: the panels that would show it are
// covered, the ledger's cells and the views' pixels withheld, as the step, the selection and
// the questions change.
class AnswerCovering : public QObject {
    Q_OBJECT
public:
    AnswerCovering(StepController* controller, const Panels& panels, QList<QDockWidget*> all,
                   QObject* parent);

    AnswerGuard guard() const;
    void refresh();

signals:
    // Whether a question asks which mistake the run is made with, after each refresh.
    void mistakesWithheld(bool withheld);

private:
    StepController* m_controller;
    Panels m_panels;
    QList<QDockWidget*> m_all;
};

// A panel as lessons name it: edgeListPanel is "edge-list", shadingPanel "shading".
QString panelName(const QDockWidget* panel);

} // namespace pipestep
