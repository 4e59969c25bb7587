// SPDX-License-Identifier: MIT
#include "lazyrefresh.h"

#include <QDockWidget>
#include <QEvent>

namespace pipestep {

LazyRefresh::LazyRefresh(QDockWidget* panel, std::function<void()> refresh)
    : QObject(panel), m_panel(panel), m_refresh(std::move(refresh))
{
    // A tab brought forward, a panel shown again: it catches up before it is painted.
    connect(panel, &QDockWidget::visibilityChanged, this, [this](bool visible) {
        if (visible)
            current();
    });
    // A panel squeezed to nothing and then given room again is resized, not shown.
    panel->installEventFilter(this);
}

bool LazyRefresh::eventFilter(QObject* watched, QEvent* event)
{
    if (m_stale && (event->type() == QEvent::Resize || event->type() == QEvent::Show) && inSight())
        current();
    return QObject::eventFilter(watched, event);
}

bool LazyRefresh::inSight() const
{
    // A tab behind another is "visible" to Qt, with nothing of it in sight.
    return m_panel->isVisible() && !m_panel->visibleRegion().isEmpty();
}

void LazyRefresh::request()
{
    m_stale = true;
    // Once for all the requests of one move (a step asks for the polygon and the cursor),
    // before the window is painted: a posted call comes before the paint's low-priority one.
    if (m_posted || !inSight())
        return;
    m_posted = true;
    QMetaObject::invokeMethod(
        this,
        [this] {
            m_posted = false;
            if (inSight())
                current();
        },
        Qt::QueuedConnection);
}

void LazyRefresh::current() const
{
    if (!m_stale)
        return;
    m_stale = false;
    m_refresh();
}

} // namespace pipestep
