// SPDX-License-Identifier: MIT
#include "presentationmode.h"

#include "lessonpanel.h"

#include <QApplication>
#include <QDockWidget>
#include <QMainWindow>
#include <QStyle>
#include <QTimer>

namespace pipestep {

PresentationMode::PresentationMode(QMainWindow* window, QDockWidget* viewport, LessonPanel* lesson,
                                   QList<QDockWidget*> beside, std::function<QDockWidget*()> front)
    : QObject(window), m_window(window), m_viewport(viewport), m_lesson(lesson),
      m_beside(std::move(beside)), m_front(std::move(front)), m_baseFont(QApplication::font())
{
    // On a projector the lesson's words are read whole: its panel takes the height they
    // need, the panels below it the rest.
    connect(lesson, &LessonPanel::contentsChanged, this, [this] {
        if (m_on && m_lesson->hasLesson() &&
            !m_window->tabifiedDockWidgets(m_beside.first()).contains(m_lesson))
            QTimer::singleShot(0, this, &PresentationMode::fitLessonHeight);
    });
    connect(lesson, &LessonPanel::lessonOpened, this, [this] {
        if (m_on)
            arrange(); // the lesson's words now get their own place
    });
    connect(lesson, &LessonPanel::lessonClosed, this, [this] {
        if (m_on)
            arrange(); // and give it back to the panels: an empty panel, a tab among them
    });
}

void PresentationMode::setOn(bool on)
{
    // Fonts 1.5 times, thick lines, and plain black on white for a projector; set first, so
    // that the panels are laid out and the window sized with them.
    QFont font = m_baseFont;
    if (on)
        font.setPointSizeF(m_baseFont.pointSizeF() * fontScale);
    QApplication::setFont(font);
    QPalette palette = QApplication::style()->standardPalette();
    if (on) {
        palette.setColor(QPalette::Window, Qt::white);
        palette.setColor(QPalette::Base, Qt::white);
        palette.setColor(QPalette::AlternateBase, QColor(235, 235, 235));
        palette.setColor(QPalette::WindowText, Qt::black);
        palette.setColor(QPalette::Text, Qt::black);
        palette.setColor(QPalette::ButtonText, Qt::black);
        palette.setColor(QPalette::Highlight, QColor(0, 60, 180));
        palette.setColor(QPalette::HighlightedText, Qt::white);
    }
    QApplication::setPalette(palette);
    // Leaving puts every panel back where it was.
    if (on && !m_on) {
        m_normalState = m_window->saveState();
        m_normalGeometry = m_window->saveGeometry();
        m_on = true;
        arrange();
        if (m_lesson->hasLesson()) // the step on screen keeps its words whole
            QTimer::singleShot(0, this, &PresentationMode::fitLessonHeight);
    } else if (!on && m_on) {
        for (QDockWidget* panel : m_beside)
            panel->widget()->setMinimumHeight(0); // their contents' own minimum again
        m_window->restoreState(m_normalState);
        m_window->restoreGeometry(m_normalGeometry);
    }
    m_on = on;
}

void PresentationMode::arrange()
{
    // Two columns for a projector: the viewport, and every other panel as a tab beside it;
    // with a lesson open, its words above them, so both are in sight.
    QDockWidget* first = m_beside.first();
    m_viewport->setFloating(false);
    m_lesson->setFloating(false);
    for (QDockWidget* panel : m_beside)
        panel->setFloating(false);
    m_window->addDockWidget(Qt::LeftDockWidgetArea, m_viewport);
    m_window->addDockWidget(Qt::RightDockWidgetArea, m_lesson);
    m_window->addDockWidget(Qt::RightDockWidgetArea, first);
    m_window->splitDockWidget(m_lesson, first, Qt::Vertical);
    for (QDockWidget* panel : m_beside.mid(1))
        m_window->tabifyDockWidget(first, panel);
    // The panels below the lesson may be shorter than their contents (which scroll or are
    // cut at the bottom), so that the lesson above takes the height its words need.
    for (QDockWidget* panel : m_beside)
        panel->widget()->setMinimumHeight(1);
    const int height = m_window->height();
    if (m_lesson->hasLesson()) // the words and the question first, the numbers below
        m_window->resizeDocks({m_lesson, first}, {height * 55 / 100, height * 45 / 100},
                              Qt::Vertical);
    else
        m_window->tabifyDockWidget(first, m_lesson); // nothing to say yet: one tab among the rest
    // In front: the panel the lesson's step brought forward, else the first.
    QDockWidget* front = m_front();
    (front && front != m_lesson && m_lesson->hasLesson() ? front : first)->raise();
    m_window->resizeDocks({m_viewport, first}, {m_window->width() / 2, m_window->width() / 2},
                          Qt::Horizontal);
}

void PresentationMode::fitLessonHeight()
{
    // The panel in front below the lesson (its tab group's others are hidden behind it).
    QDockWidget* below = m_beside.first();
    QList<QDockWidget*> group = m_window->tabifiedDockWidgets(below);
    group.append(below);
    for (QDockWidget* panel : group)
        if (panel != m_lesson && !panel->visibleRegion().isEmpty())
            below = panel;
    const int column = m_lesson->height() + below->height();
    // The words and the question take what they need, leaving the panels below their tabs
    // and a few lines: a projector's column is short, and the question comes first.
    const int wanted = std::min(m_lesson->wantedHeight(), column - column / 6);
    if (std::abs(wanted - m_lesson->height()) <= 2) {
        m_refits = 0; // settled
        return;
    }
    m_window->resizeDocks({m_lesson, below}, {wanted, column - wanted}, Qt::Vertical);
    // Laid out at the new height the words may wrap and the panel lay out otherwise: look
    // again once it has, a few times at most.
    if (++m_refits < 4)
        QTimer::singleShot(0, this, &PresentationMode::fitLessonHeight);
    else
        m_refits = 0;
}

QByteArray PresentationMode::normalState() const
{
    return m_on ? m_normalState : m_window->saveState();
}

QByteArray PresentationMode::normalGeometry() const
{
    return m_on ? m_normalGeometry : m_window->saveGeometry();
}

} // namespace pipestep
