// SPDX-License-Identifier: MIT
#pragma once

#include "sceneopener.h"

#include <QObject>
#include <QString>

#include <memory>

class QMainWindow;

namespace pipestep {

class LessonSession;
class RecentFiles;
class StepController;
struct Scene;

// Opening a scene in the window: read there or, when large, on a worker; run with the
// default settings; the title, the recent files and the status bar saying what was read. The
// scene shown stays until the new one has run; a file that cannot be read or run is refused
// with a reason (`failed`), and what was open is kept.
class SceneOpening : public QObject {
    Q_OBJECT
public:
    SceneOpening(StepController* controller, LessonSession* lessons, RecentFiles* recent,
                 QMainWindow* window);

    SceneOpener& opener() { return m_opener; }
    // Files this large or larger are read on a worker thread.
    void setBackgroundOpening(qint64 bytes) { m_backgroundOpening = bytes; }
    // True when opened, or being read on the worker.
    bool open(const QString& path);
    void openDialog();

signals:
    void failed(const QString& title, const QString& text);

private:
    bool show(const QString& path, std::shared_ptr<const Scene> scene);

    StepController* m_controller;
    LessonSession* m_lessons;
    RecentFiles* m_recent;
    QMainWindow* m_window;
    SceneOpener m_opener;
    qint64 m_backgroundOpening = 8 << 20;
};

} // namespace pipestep
