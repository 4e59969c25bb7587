#pragma once

#include <QObject>

#include <functional>

class QDockWidget;

namespace pipestep {

// Refreshes a panel at once when it is in sight, else when it next comes into sight: a panel
// behind another's tab costs nothing at a step (laying out a page of worked HTML took a few
// milliseconds of every step). Whatever reads what the panel shows asks for current() first.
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
};

} // namespace pipestep
