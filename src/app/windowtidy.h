// SPDX-License-Identifier: MIT
#pragma once

#include <QList>
#include <QObject>

class QDockWidget;
class QMainWindow;

namespace pipestep {

// Keeps the window readable as its panels move and its fonts grow: the tabs of stacked panels
// whole (the bar scrolls rather than write "Shad..."), no stale empty tab bar across the
// panels, and the window on its screen, where a projector shows it.
class WindowTidy : public QObject {
    Q_OBJECT
public:
    WindowTidy(QMainWindow* window, QList<QDockWidget*> panels);

    // Smaller, and moved, to fit the screen's available room; never smaller than the panels
    // allow.
    static void fitOnScreen(QMainWindow* window);

    // After the window has handled `event` (its own layout done): tab bars it has just made,
    // and a layout that grew the window off the screen.
    void handled(QEvent* event);

private:
    void hideStaleTabBars();

    QMainWindow* m_window;
    QList<QDockWidget*> m_panels;
};

} // namespace pipestep
