// SPDX-License-Identifier: MIT
#pragma once

#include <QByteArray>
#include <QFont>
#include <QList>
#include <QObject>

#include <functional>

class QDockWidget;
class QMainWindow;

namespace pipestep {

class LessonPanel;

// Presentation mode, for a projector: fonts 1.5 times and plain black on white, and the panels
// in two columns, the viewport and the rest beside it with the lesson's words above them. The
// layout before it is kept, to come back to and to save in its place.
class PresentationMode : public QObject {
    Q_OBJECT
public:
    static constexpr double fontScale = 1.5;

    // `beside`: the panels tabbed beside the viewport, the first of them under the lesson.
    // `front`: the panel the lesson's step brought forward, if any.
    PresentationMode(QMainWindow* window, QDockWidget* viewport, LessonPanel* lesson,
                     QList<QDockWidget*> beside, std::function<QDockWidget*()> front);

    bool isOn() const { return m_on; }
    void setOn(bool on);
    // The two columns again: a lesson opened gives its words their own place.
    void arrange();
    // The lesson's panel as tall as its words, leaving the panels below a sixth of the column.
    void fitLessonHeight();
    // What to save for the next start: the layout to come back to, in presentation or not.
    QByteArray normalState() const;
    QByteArray normalGeometry() const;

private:
    QMainWindow* m_window;
    QDockWidget* m_viewport;
    LessonPanel* m_lesson;
    QList<QDockWidget*> m_beside;
    std::function<QDockWidget*()> m_front;
    QFont m_baseFont;
    QByteArray m_normalState, m_normalGeometry;
    bool m_on = false;
    int m_refits = 0; // fits in a row, until the lesson's height settles
};

} // namespace pipestep
