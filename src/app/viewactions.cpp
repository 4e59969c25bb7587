// SPDX-License-Identifier: MIT
#include "viewactions.h"

#include "viewportpanel.h"
#include "viewportview.h"

#include <QActionGroup>
#include <QMenu>

namespace pipestep {

ViewActions::ViewActions(ViewportPanel* viewport, QMenu* menu, QAction* before)
    : QObject(menu), m_group(new QActionGroup(this))
{
    for (const ViewportViewInfo& info : viewportViews()) {
        const int i = static_cast<int>(info.view);
        QString title = tr(info.title);
        title.insert(info.view == ViewportView::Scene ? 1 : 0, '&'); // S&cene: Alt+S is Step
        auto* action = new QAction(title, menu);
        action->setObjectName(QStringLiteral("actionView%1").arg(i));
        action->setShortcut(QKeySequence(Qt::ALT | static_cast<Qt::Key>(Qt::Key_1 + i)));
        action->setCheckable(true);
        m_group->addAction(action);
        menu->insertAction(before, action);
        const ViewportView view = info.view;
        connect(action, &QAction::triggered, viewport,
                [viewport, view] { viewport->setView(view); });
    }
    menu->insertSeparator(before);
    auto check = [this](ViewportView view) {
        if (QAction* action = m_group->actions().value(static_cast<int>(view)))
            action->setChecked(true);
    };
    connect(viewport, &ViewportPanel::viewChanged, this, check);
    check(viewport->view()); // the view it has now, which no change has said yet
}

QAction* ViewActions::differenceAction() const
{
    return m_group->actions().value(static_cast<int>(ViewportView::Difference));
}

} // namespace pipestep
