// SPDX-License-Identifier: MIT
#pragma once

#include <QObject>

class QMainWindow;
class QWidget;

namespace pipestep {

// The debugger's keys work whatever has focus: a spin box, a combo box or a table lets an
// action's key through; a field of free text keeps only its typing and editing keys (Home,
// Ctrl+Left, Ctrl+C...) and lets the window's others through (Ctrl+E, F10); Escape leaves an
// editor for `home`, the viewport.
class DebuggerKeys : public QObject {
    Q_OBJECT
public:
    DebuggerKeys(QMainWindow* window, QWidget* home);

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    QMainWindow* m_window;
    QWidget* m_home;
};

} // namespace pipestep
