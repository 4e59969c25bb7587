// SPDX-License-Identifier: MIT
#pragma once

#include <QObject>
#include <QString>

class QAction;
class QMainWindow;

namespace pipestep {

class CompareRun;
class StepController;

// File > Compare with... (Ctrl+D) and File > Stop comparing (Ctrl+Shift+D): the run shown
// becomes A, and B is the same scene with the settings edited from then on, or another scene
// of as many polygons. The two actions are the window's form's; their rules are here.
class CompareActions : public QObject {
    Q_OBJECT
public:
    CompareActions(StepController* controller, CompareRun* compare, QMainWindow* window,
                   QAction* compareAction, QAction* stopAction);

    QAction* compareAction() const { return m_compare; }
    QAction* stopAction() const { return m_stop; }
    // A lesson open: no comparing, for run A would show the answers its questions ask for.
    void setLessonOpen(bool open);

public slots:
    void compareWithSettings();                 // B: the same scene, edited from here
    bool compareWithScene(const QString& path); // B: that scene (false, and why, if it cannot)

private:
    void choose();
    void update();

    StepController* m_controller;
    CompareRun* m_run;
    QMainWindow* m_window;
    QAction* m_compare;
    QAction* m_stop;
    QString m_compareTip; // the form's, while comparing is open to the user
    bool m_lessonOpen = false;
};

} // namespace pipestep
