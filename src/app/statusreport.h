// SPDX-License-Identifier: MIT
#pragma once

#include <QObject>

class QLabel;
class QProgressBar;
class QPushButton;
class QStatusBar;

namespace pipestep {

class SceneOpener;
class StepController;

// The status bar's lasting part: how the settings differ from the defaults, a big trace's
// size, and while a run or a file's reading is on a worker, its progress and Cancel.
class StatusReport : public QObject {
    Q_OBJECT
public:
    StatusReport(QStatusBar* bar, StepController* controller, SceneOpener* opener);

public slots:
    // A lesson's question asks which mistake the run is made with: the settings leave it out.
    void setMistakesWithheld(bool withheld);

private:
    void showWork(int maximum, const QString& message);
    void hideWork();
    void showRun();

    QStatusBar* m_bar;
    StepController* m_controller;
    SceneOpener* m_opener;
    QProgressBar* m_progress;
    QPushButton* m_cancel;
    QLabel* m_settings;  // how the settings differ from the defaults
    QLabel* m_traceSize; // the memory a big run's trace holds
    bool m_mistakesWithheld = false;
};

} // namespace pipestep
