// SPDX-License-Identifier: MIT
#include "windowtidy.h"

#include <QChildEvent>
#include <QDockWidget>
#include <QMainWindow>
#include <QScreen>
#include <QTabBar>

namespace pipestep {

WindowTidy::WindowTidy(QMainWindow* window, QList<QDockWidget*> panels)
    : QObject(window), m_window(window), m_panels(std::move(panels))
{
}

void WindowTidy::handled(QEvent* event)
{
    if (event->type() == QEvent::ChildPolished)
        if (auto* bar = qobject_cast<QTabBar*>(static_cast<QChildEvent*>(event)->child())) {
            bar->setElideMode(Qt::ElideNone);
            bar->setUsesScrollButtons(true);
        }
    if (event->type() == QEvent::LayoutRequest) {
        hideStaleTabBars();
        // A panel that asks for more room (larger fonts, a longer question) may grow the
        // window; it stays on the screen.
        const QScreen* s = m_window->screen();
        if (m_window->isVisible() && s &&
            !s->availableGeometry().contains(m_window->frameGeometry()))
            fitOnScreen(m_window);
    }
}

void WindowTidy::fitOnScreen(QMainWindow* window)
{
    const QScreen* s = window->screen();
    if (!s)
        return;
    const QRect available = s->availableGeometry();
    const QSize borders = window->frameGeometry().size() - window->size(); // title bar, edges
    // No smaller than the panels allow: a screen smaller still keeps the window's top left.
    const QSize fitted =
        window->size().boundedTo(available.size() - borders).expandedTo(window->minimumSizeHint());
    if (fitted != window->size())
        window->resize(fitted);
    QRect frame = window->frameGeometry();
    frame.moveRight(std::min(frame.right(), available.right()));
    frame.moveBottom(std::min(frame.bottom(), available.bottom()));
    frame.moveLeft(std::max(frame.left(), available.left()));
    frame.moveTop(std::max(frame.top(), available.top()));
    if (frame.topLeft() != window->frameGeometry().topLeft())
        window->move(frame.topLeft());
}

void WindowTidy::hideStaleTabBars()
{
    // Moving panels from one tab group to another can leave the old group's tab bar on screen,
    // empty, a stray line across the new panels: a bar with no tabs, or whose tabs are no
    // longer one group, is hidden.
    for (QTabBar* bar : m_window->findChildren<QTabBar*>(QString(), Qt::FindDirectChildrenOnly)) {
        if (!bar->isVisible())
            continue;
        if (bar->count() == 0) {
            bar->hide();
            continue;
        }
        QStringList tabs;
        for (int i = 0; i < bar->count(); ++i)
            tabs << bar->tabText(i);
        QStringList group;
        for (QDockWidget* panel : m_panels)
            if (panel->windowTitle() == tabs.first() && !panel->isHidden()) {
                group << panel->windowTitle();
                for (QDockWidget* other : m_window->tabifiedDockWidgets(panel))
                    if (!other->isHidden())
                        group << other->windowTitle();
            }
        tabs.sort();
        group.sort();
        if (tabs != group)
            bar->hide();
    }
}

} // namespace pipestep
