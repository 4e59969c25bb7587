// SPDX-License-Identifier: MIT
#pragma once

#include "panel.h"

#include <QList>
#include <QString>

namespace pipestep {

// Every panel of the window, in the order the View > Panels menu lists them: the one list the
// window, the lessons' panels, the answer covers and the snapshot's panel pictures use.
class PanelRegistry {
public:
    void add(Panel* panel) { m_panels << panel; }
    const QList<Panel*>& all() const { return m_panels; }
    // The panel of that id ("edge-list"), or null.
    Panel* find(const QString& id) const
    {
        for (Panel* panel : m_panels)
            if (panel->id() == id)
                return panel;
        return nullptr;
    }

private:
    QList<Panel*> m_panels;
};

} // namespace pipestep
