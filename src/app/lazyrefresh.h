// SPDX-License-Identifier: MIT
#pragma once

#include <QObject>

#include <functional>

class QDockWidget;

namespace pipestep {

// Refreshes a panel before the window is next painted when it is in sight, else when it next
// comes into sight: a panel behind another's tab costs nothing at a step (laying out a page of
// worked HTML took a few milliseconds of every step), one in sight lays out its page once
// however many requests a move makes. Whatever reads what the panel shows asks for current()
// first.
class LazyRefresh : public QObject {
    Q_OBJECT
public:
    LazyRefresh(QDockWidget* panel, std::function<void()> refresh);

    void request();       // what the panel shows has changed
    void current() const; // up to date now, in sight or not

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    bool inSight() const;

    QDockWidget* m_panel;
    std::function<void()> m_refresh;
    mutable bool m_stale = true;
    bool m_posted = false; // a refresh waits in the event queue
};

} // namespace pipestep
