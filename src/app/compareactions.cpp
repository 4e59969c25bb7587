// SPDX-License-Identifier: MIT
#include "compareactions.h"

#include "comparerun.h"
#include "sceneloader.h"
#include "stepcontroller.h"

#include <QAction>
#include <QFileDialog>
#include <QFileInfo>
#include <QMainWindow>
#include <QMessageBox>
#include <QPushButton>
#include <QStatusBar>

namespace pipestep {

CompareActions::CompareActions(StepController* controller, CompareRun* compare, QMainWindow* window,
                               QAction* compareAction, QAction* stopAction)
    : QObject(window), m_controller(controller), m_run(compare), m_window(window),
      m_compare(compareAction), m_stop(stopAction), m_compareTip(compareAction->toolTip())
{
    connect(m_compare, &QAction::triggered, this, &CompareActions::choose);
    // In a lesson the comparison is a step's: stopping it shows the step's own run alone.
    connect(m_stop, &QAction::triggered, compare,
            [this] { m_lessonOpen ? m_run->abandon() : m_run->stop(); });
    connect(compare, &CompareRun::changed, this, &CompareActions::update);
    connect(controller, &StepController::traceChanged, this, &CompareActions::update);
    update();
}

void CompareActions::setLessonOpen(bool open)
{
    m_lessonOpen = open;
    if (open)
        m_run->abandon();
    update();
}

void CompareActions::update()
{
    m_compare->setEnabled(m_controller->hasTrace() && !m_run->active() && !m_lessonOpen);
    m_compare->setToolTip(
        m_lessonOpen ? tr("Close the lesson to compare runs: the other run would show what its "
                          "questions ask")
                     : m_compareTip);
    m_stop->setEnabled(m_run->active());
}

void CompareActions::choose()
{
    if (!m_controller->hasTrace() || m_run->active() || m_lessonOpen)
        return;
    QMessageBox box(QMessageBox::Question, tr("Compare with..."),
                    tr("The run shown now becomes A, and stays as it is. What is B?"),
                    QMessageBox::Cancel, m_window);
    box.setInformativeText(
        tr("The same scene: every change you make from now on (shading, operations and their "
           "order, the view, lights, ambient, fit, highlight) is B's.\nAnother scene: a file of "
           "%1 polygons, with these settings.")
            .arg(m_controller->trace().polygonCount()));
    QPushButton* settings =
        box.addButton(tr("The same scene, other &settings"), QMessageBox::AcceptRole);
    settings->setObjectName("compareSettingsButton");
    QPushButton* scene = box.addButton(tr("&Another scene..."), QMessageBox::ActionRole);
    scene->setObjectName("compareSceneButton");
    box.setDefaultButton(settings);
    box.setObjectName("compareDialog");
    box.exec();
    if (box.clickedButton() == settings) {
        compareWithSettings();
    } else if (box.clickedButton() == scene) {
        const QString path = QFileDialog::getOpenFileName(
            m_window, tr("Scene B"), QString(), tr("Scenes (*.txt *.obj);;All files (*)"));
        if (!path.isEmpty())
            compareWithScene(path);
    }
}

void CompareActions::compareWithSettings()
{
    if (m_lessonOpen)
        return;
    m_run->start();
    m_window->statusBar()->showMessage(
        tr("Comparing: A is kept; change B's settings in the panels. Ctrl+Shift+D stops."), 8000);
}

bool CompareActions::compareWithScene(const QString& path)
{
    if (m_lessonOpen)
        return false;
    auto scene = std::make_shared<Scene>();
    LoadError error;
    const QString name = QFileInfo(path).fileName();
    if (!loadScene(path, *scene, error)) {
        QMessageBox::warning(m_window, tr("Cannot compare with %1").arg(name), error.message());
        return false;
    }
    const int a = m_controller->trace().polygonCount();
    if (static_cast<int>(scene->polygons.size()) != a) {
        QMessageBox::warning(m_window, tr("Cannot compare with %1").arg(name),
                             tr("%1 has %2 polygons and A %3: scenes compare polygon by polygon "
                                "only when they have as many.")
                                 .arg(name)
                                 .arg(scene->polygons.size())
                                 .arg(a));
        return false;
    }
    m_run->start();
    m_controller->setScene(scene, m_controller->settings());
    return true;
}

} // namespace pipestep
