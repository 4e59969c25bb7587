// SPDX-License-Identifier: MIT
#pragma once

#include "settings.h"
#include "viewportview.h"

#include <QObject>
#include <QString>

#include <memory>
#include <optional>

class QMainWindow;

namespace pipestep {

class LessonPanel;
class StepController;
class ViewportPanel;
struct Scene;

// A lesson opened in the window, and what it set aside: the run and the view shown before it,
// given back however the lesson ends (closed, or another scene opened); and the shipped
// lessons' order, for the steps past either end.
class LessonSession : public QObject {
    Q_OBJECT
public:
    LessonSession(StepController* controller, LessonPanel* lesson, ViewportPanel* viewport,
                  QMainWindow* window);

    // Opens a lesson (its folder); on failure `failed` says what is wrong.
    bool open(const QString& path);
    void openDialog();
    void close();
    void next();
    void previous();
    // The first time the window opens, with nothing asked for, lesson 1 is opened.
    void openFirstOnFirstStart();
    // Another scene was opened over the lesson: it ends, the view before it comes back (the
    // run before does not: a scene was opened).
    void leaveForScene();

signals:
    void failed(const QString& title, const QString& text);
    void message(const QString& text, int milliseconds);

private:
    StepController* m_controller;
    LessonPanel* m_lesson;
    ViewportPanel* m_viewport;
    QMainWindow* m_window;
    struct Before {
        ViewportView view;
        std::shared_ptr<const Scene> scene; // null: nothing was open
        Settings settings;
        QString title;
    };
    std::optional<Before> m_before; // while a lesson is open
};

} // namespace pipestep
