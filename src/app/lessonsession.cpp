// SPDX-License-Identifier: MIT
#include "lessonsession.h"

#include "lessoncatalogue.h"
#include "lessonpanel.h"
#include "shippedlessons.h"
#include "stepcontroller.h"
#include "viewportpanel.h"

#include <QFileDialog>
#include <QFileInfo>
#include <QMainWindow>
#include <QSettings>
#include <QStringList>

namespace pipestep {

LessonSession::LessonSession(StepController* controller, LessonPanel* lesson,
                             ViewportPanel* viewport, QMainWindow* window)
    : QObject(window), m_controller(controller), m_lesson(lesson), m_viewport(viewport),
      m_window(window)
{
}

bool LessonSession::open(const QString& path)
{
    std::vector<LoadError> errors;
    const bool inLesson = m_lesson->hasLesson();
    // Taken before the lesson's first step sets a view of its own.
    Before before{m_viewport->view(), nullptr, Settings(), m_window->windowTitle()};
    if (m_controller->hasTrace()) {
        before.scene = m_controller->trace().scene;
        before.settings = m_controller->settings();
    }
    if (!m_lesson->openLesson(path, errors)) {
        QStringList lines;
        for (const LoadError& e : errors)
            lines << e.message();
        emit failed(tr("Cannot open the lesson %1").arg(QFileInfo(path).fileName()),
                    lines.join('\n'));
        return false;
    }
    if (!inLesson)
        m_before = before;
    m_lesson->show();
    m_lesson->raise();
    m_lesson->setNeighbours(!LessonCatalogue::before(path).isEmpty(),
                            !LessonCatalogue::after(path).isEmpty());
    QSettings().setValue("lastLesson", path);
    return true;
}

void LessonSession::close()
{
    // The lesson's scene and settings were set aside for it: the ones before come back (or,
    // with nothing open before, the defaults on the lesson's scene).
    if (!m_lesson->hasLesson())
        return;
    m_lesson->closeLesson();
    if (m_before && m_before->scene) {
        m_controller->setScene(m_before->scene, m_before->settings);
        m_window->setWindowTitle(m_before->title);
    } else if (m_controller->hasTrace()) {
        m_controller->edits()->clear(); // edits made in the lesson were of its settings
        m_controller->setSettings(Settings());
        m_window->setWindowTitle(
            tr("%1 - PipeStep")
                .arg(QFileInfo(QString::fromStdString(m_controller->trace().scene->sourcePath))
                         .fileName()));
    }
    if (m_before)
        m_viewport->setView(m_before->view);
    m_before.reset();
}

void LessonSession::leaveForScene()
{
    if (!m_lesson->hasLesson())
        return;
    m_lesson->closeLesson();
    if (m_before)
        m_viewport->setView(m_before->view);
    m_before.reset();
}

void LessonSession::openDialog()
{
    const QString folder = QFileDialog::getExistingDirectory(m_window, tr("Open a lesson folder"),
                                                             shippedLessonsFolder());
    if (!folder.isEmpty())
        open(folder);
}

void LessonSession::next()
{
    const QString next = LessonCatalogue::after(m_lesson->path());
    if (!next.isEmpty())
        open(next);
    else
        emit message(tr("That was the last lesson."), 4000);
}

void LessonSession::previous()
{
    // Back from a lesson's first step: the previous lesson, at its last step.
    const QString before = LessonCatalogue::before(m_lesson->path());
    if (!before.isEmpty() && open(before))
        m_lesson->showStep(m_lesson->stepCount() - 1);
}

void LessonSession::openFirstOnFirstStart()
{
    QSettings settings;
    if (settings.value("lessonOffered", false).toBool())
        return;
    settings.setValue("lessonOffered", true);
    const QStringList all = shippedLessons();
    if (!all.isEmpty())
        open(all.first());
}

} // namespace pipestep
