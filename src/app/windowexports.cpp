// SPDX-License-Identifier: MIT
#include "windowexports.h"

#include "animationdialog.h"
#include "answercovering.h"
#include "comparerun.h"
#include "compareview.h"
#include "edgelistpanel.h"
#include "lessonhandout.h"
#include "lessonpanel.h"
#include "matrixpanel.h"
#include "panelexport.h"
#include "pipelinepanel.h"
#include "pixelpanel.h"
#include "polygonspanel.h"
#include "runlimits.h"
#include "shadingpanel.h"
#include "snapshot.h"
#include "stepcontroller.h"
#include "viewportpanel.h"
#include "wireframe.h"

#include <QApplication>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QFutureWatcher>
#include <QProgressDialog>
#include <QTimer>
#include <QtConcurrent>

#include <atomic>

namespace pipestep {

WindowExports::WindowExports(QWidget* window, StepController* controller, const Panels& panels,
                             const PanelRegistry* registry)
    : QObject(window), m_window(window), m_controller(controller), m_panels(panels),
      m_registry(registry)
{
}

QString WindowExports::askForFolder(const QString& title)
{
    // The last folder written, or the nearest folder above it that is still there: a dialog
    // opened at a folder since removed selects a name that no longer exists.
    QString start = m_lastFolder;
    while (!start.isEmpty() && !QFileInfo(start).isDir()) {
        const QString above = QFileInfo(start).absolutePath();
        start = above == start ? QString() : above;
    }
    return QFileDialog::getExistingDirectory(m_window, title,
                                             start.isEmpty() ? QDir::homePath() : start);
}

void WindowExports::exportSnapshot()
{
    if (!m_controller->hasTrace())
        return;
    const QString folder = askForFolder(tr("Export the snapshot into a folder"));
    if (!folder.isEmpty())
        exportSnapshotTo(folder);
}

bool WindowExports::exportSnapshotTo(const QString& folder)
{
    try {
        return exportSnapshotToFolder(folder);
    } catch (const std::bad_alloc&) {
        emit failed(tr("Export failed"), QString::fromStdString(notEnoughMemory));
        return false;
    }
}

bool WindowExports::exportSnapshotToFolder(const QString& folder)
{
    if (!m_controller->hasTrace())
        return false;
    const StepController& c = *m_controller;
    SnapshotOptions options;
    options.colormap = m_panels.viewport->colormap();
    if (m_covering)
        options.guard = m_covering->guard();
    // The panels as clean documents for slides, drawn from what they show, whether or not in
    // front: the worked examples and the tables, never the window around them.
    const QString at = tr("at step %1 of %2").arg(c.index() + 1).arg(c.stepCount());
    for (const Panel* panel : m_registry->all())
        if (const std::optional<QImage> picture = panel->snapshotPicture(at))
            options.extraImages.emplace_back(QStringLiteral("panel-%1.png").arg(panel->id()),
                                             *picture);
    // Comparing: the comparison as shown, the difference pixel for pixel, and run A's own
    // snapshot in run-a/ (pipestep-cli diff reads the two folders).
    CompareRun* compare = m_panels.viewport->compareRun();
    const bool comparing = compare && compare->active();
    if (comparing) {
        options.extraImages.emplace_back("compare.png",
                                         m_panels.viewport->compareView()->picture({1800, 760}));
        if (compare->comparable())
            options.extraImages.emplace_back("difference.png", compare->difference());
    }
    std::vector<ExportFile> files = snapshotFiles(m_controller->cursor(), options);
    if (comparing) {
        SnapshotOptions a;
        a.colormap = options.colormap;
        a.guard = options.guard;
        for (ExportFile& file : snapshotFiles(compare->aCursor(), a)) {
            file.name = QStringLiteral("%1/%2").arg(runAFolder, file.name);
            files.push_back(std::move(file));
        }
    }
    QString error;
    if (!writeExportFiles(folder, files, error)) {
        emit failed(tr("Export failed"), error);
        return false;
    }
    m_lastFolder = folder;
    emit written(options.guard.empty()
                     ? tr("Snapshot written to %1").arg(folder)
                     : tr("Snapshot written to %1, without what the lesson's open questions ask "
                          "(manifest.json lists it)")
                           .arg(folder));
    return true;
}

void WindowExports::writeHandout(bool answers)
{
    if (!m_panels.lesson->hasLesson())
        return;
    const QString folder = askForFolder(answers ? tr("Write the handout into a folder")
                                                : tr("Write the worksheet into a folder"));
    if (!folder.isEmpty())
        writeHandoutTo(folder, answers);
}

bool WindowExports::writeHandoutTo(const QString& folder, bool answers)
{
    if (!m_panels.lesson->hasLesson())
        return false;
    LessonHandoutOptions options;
    options.colormap = m_panels.viewport->colormap();
    options.answers = answers;
    // Only the answers of the questions answered here: the rest stay closed on paper too.
    options.answered = m_panels.lesson->answered();
    LessonHandoutReport report;
    QString error;
    QApplication::setOverrideCursor(Qt::WaitCursor);
    bool done = false;
    try {
        done = writeLessonHandout(m_panels.lesson->run(), folder, options, report, error);
    } catch (const std::bad_alloc&) {
        error = QString::fromStdString(notEnoughMemory);
    }
    QApplication::restoreOverrideCursor();
    if (!done) {
        emit failed(tr("Writing the handout failed"), error);
        return false;
    }
    m_lastFolder = folder;
    int open = 0;
    const Lesson& lesson = m_panels.lesson->run().lesson;
    for (size_t i = 0; i < lesson.steps.size(); ++i)
        open += lesson.steps[i].prompt && !options.answered[i];
    QString message = tr("%1 and %2 step folders written to %3")
                          .arg(report.written.join(", "))
                          .arg(report.stepFolders)
                          .arg(folder);
    if (answers && open > 0)
        message +=
            tr("; the answers of the %n question(s) not answered here are left out", "", open);
    emit written(message);
    return true;
}

void WindowExports::exportAnimation()
{
    if (!m_controller->hasTrace())
        return;
    AnimationDialog dialog(m_controller->tracePointer(), m_controller->index(),
                           m_panels.viewport->view(), m_panels.viewport->colormap(), m_window);
    if (dialog.exec() != QDialog::Accepted)
        return;
    const QString start = m_lastAnimation.isEmpty()
                              ? QDir(m_lastFolder.isEmpty() ? QDir::homePath() : m_lastFolder)
                                    .filePath("pipestep.gif")
                              : m_lastAnimation;
    QString path = QFileDialog::getSaveFileName(m_window, tr("Export the animation"), start,
                                                tr("GIF animations (*.gif)"));
    if (path.isEmpty())
        return;
    if (QFileInfo(path).suffix().isEmpty())
        path += ".gif";
    m_lastAnimation = path;
    exportAnimationTo(path, dialog.options());
}

bool WindowExports::exportAnimationTo(const QString& path, const AnimationOptions& options)
{
    if (!m_controller->hasTrace())
        return false;
    Animation animation(m_controller->tracePointer(), options);
    QString error;
    if (!animation.check(error)) {
        emit failed(tr("Cannot export the animation"), error);
        return false;
    }
    // Made in the background from the run as it is now (the Trace is kept while it works);
    // the frames done so far come back to the progress bar, and Cancel stops it.
    QProgressDialog progress(tr("Writing %1...").arg(QFileInfo(path).fileName()), tr("Cancel"), 0,
                             animation.frameCount(), m_window);
    progress.setObjectName("animationProgress");
    progress.setWindowTitle(tr("Export animation"));
    progress.setWindowModality(Qt::WindowModal);
    progress.setMinimumDuration(0);
    progress.setValue(0);
    std::atomic<int> done{0};
    std::atomic<bool> cancelled{false};
    AnimationReport report;
    QFutureWatcher<bool> watcher;
    QEventLoop loop;
    connect(&watcher, &QFutureWatcher<bool>::finished, &loop, &QEventLoop::quit);
    connect(&progress, &QProgressDialog::canceled, &loop, [&] { cancelled = true; });
    QTimer tick;
    connect(&tick, &QTimer::timeout, &progress, [&] {
        if (!cancelled)
            progress.setValue(done.load());
    });
    tick.start(50);
    watcher.setFuture(QtConcurrent::run([&] {
        try {
            return writeAnimationFile(
                animation, path,
                [&](int frames, int) {
                    done = frames;
                    return !cancelled.load();
                },
                report, error);
        } catch (const std::bad_alloc&) {
            error = QString::fromStdString(notEnoughMemory);
            return false;
        }
    }));
    if (!watcher.isFinished())
        loop.exec();
    tick.stop();
    progress.reset();
    if (!watcher.result()) {
        if (cancelled)
            emit written(tr("Animation cancelled: nothing written"));
        else
            emit failed(tr("Cannot export the animation"), error);
        return false;
    }
    emit written(tr("Animation written to %1: %2 frames, %3 KB")
                     .arg(QDir::toNativeSeparators(path))
                     .arg(report.frames)
                     .arg(report.bytes / 1024));
    return true;
}

} // namespace pipestep
