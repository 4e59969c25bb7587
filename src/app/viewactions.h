// SPDX-License-Identifier: MIT
#pragma once

#include <QObject>

class QAction;
class QActionGroup;
class QMenu;

namespace pipestep {

class ViewportPanel;

// View > the viewport's views, one checkable action each, Alt+1 ... in the views table's order
// (made from the table, so a view added to it is in the menu), checked as the viewport changes.
class ViewActions : public QObject {
    Q_OBJECT
public:
    // The actions go into `menu` before `before`, with a separator after them.
    ViewActions(ViewportPanel* viewport, QMenu* menu, QAction* before);

    QAction* differenceAction() const; // there while an image is compared

private:
    QActionGroup* m_group;
};

} // namespace pipestep
