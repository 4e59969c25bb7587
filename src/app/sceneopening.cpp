// SPDX-License-Identifier: MIT
#include "sceneopening.h"

#include "lessonsession.h"
#include "recentfiles.h"
#include "sceneloader.h"
#include "stepcontroller.h"

#include <QFileDialog>
#include <QFileInfo>
#include <QMainWindow>
#include <QStatusBar>

namespace pipestep {

SceneOpening::SceneOpening(StepController* controller, LessonSession* lessons, RecentFiles* recent,
                           QMainWindow* window)
    : QObject(window), m_controller(controller), m_lessons(lessons), m_recent(recent),
      m_window(window)
{
    connect(&m_opener, &SceneOpener::opened, this,
            [this](const QString& path, std::shared_ptr<const Scene> scene) {
                show(path, std::move(scene));
            });
    connect(&m_opener, &SceneOpener::failed, this, [this](const LoadError& error) {
        emit failed(tr("Cannot open %1").arg(QFileInfo(error.file).fileName()), error.message());
    });
    connect(m_recent, &RecentFiles::openWanted, this, &SceneOpening::open);
}

bool SceneOpening::open(const QString& path)
{
    // A large file is read on the worker; the scene shown stays until the new one is ready.
    if (QFileInfo(path).size() >= m_backgroundOpening) {
        m_opener.open(path);
        return true;
    }
    auto scene = std::make_shared<Scene>();
    LoadError error;
    if (!loadScene(path, *scene, error)) {
        emit failed(tr("Cannot open %1").arg(QFileInfo(path).fileName()), error.message());
        return false;
    }
    return show(path, scene);
}

bool SceneOpening::show(const QString& path, std::shared_ptr<const Scene> scene)
{
    // A new scene starts from the default settings, whatever was set before; how the window
    // looks (the colormap, the views, the granularity, the layout) is the user's and stays.
    // It leaves a lesson, and the lesson's settings with it.
    m_controller->setScene(scene, Settings());
    if (!m_controller->isRunning() &&
        (!m_controller->hasTrace() || m_controller->trace().scene != scene))
        return false; // refused, and said why; the scene before is still open
    m_lessons->leaveForScene();
    m_window->setWindowTitle(tr("%1 - PipeStep").arg(QFileInfo(path).fileName()));
    m_recent->add(QFileInfo(path).absoluteFilePath());
    // What the reader noticed (a material file missing, faces not flat) is said with it, long
    // enough to read; the rest is check's to list.
    QString opened = tr("Opened %1: %2 polygons").arg(path).arg(scene->polygons.size());
    const std::vector<SceneWarning>& warnings = scene->readWarnings;
    if (!warnings.empty())
        opened +=
            tr(". Warning: %1").arg(QString::fromStdString(warnings.front().what)) +
            (warnings.size() > 1
                 ? tr(" (and %1 more: pipestep-cli check lists them)").arg(warnings.size() - 1)
                 : QString());
    const int shown = warnings.empty() ? 4000 : 15000;
    QStatusBar* status = m_window->statusBar();
    if (m_controller->isRunning()) {
        // Not opened until its run is there: the scene before is still shown.
        status->showMessage(tr("Opening %1: %2 polygons read, running the pipeline...")
                                .arg(path)
                                .arg(scene->polygons.size()));
        auto once = std::make_shared<QMetaObject::Connection>();
        *once = connect(m_controller, &StepController::runFinished, this,
                        [status, once, opened, shown](bool cancelled) {
                            disconnect(*once);
                            if (!cancelled)
                                status->showMessage(opened, shown);
                        });
        return true;
    }
    status->showMessage(opened, shown);
    return true;
}

void SceneOpening::openDialog()
{
    const QString path = QFileDialog::getOpenFileName(
        m_window, tr("Open a scene"), QString(),
        tr("Scenes (*.txt *.obj);;COMP261 scenes (*.txt);;Wavefront OBJ (*.obj);;All files (*)"));
    if (!path.isEmpty())
        open(path);
}

} // namespace pipestep
