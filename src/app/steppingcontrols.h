// SPDX-License-Identifier: MIT
#pragma once

#include <QList>
#include <QObject>

class QAction;
class QComboBox;
class QToolBar;

namespace pipestep {

class StepController;

// Stepping as in a debugger: the Step menu's actions (F10, Shift+F10, F5, Home, Ctrl+Right,
// Ctrl+Left) and the granularity, chosen in the menu (Ctrl+1..3) or the toolbar's box, which
// follow each other. The actions wait for a run to step through.
class SteppingControls : public QObject {
    Q_OBJECT
public:
    struct Actions {
        QAction *step, *back, *toEnd, *reset, *nextStage, *previousStage;
        QList<QAction*> granularities; // by stage, by polygon, by scanline
    };
    SteppingControls(StepController* controller, const Actions& actions, QToolBar* toolBar);

private:
    QComboBox* m_granularity;
};

} // namespace pipestep
