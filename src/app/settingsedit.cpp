// SPDX-License-Identifier: MIT
#include "settingsedit.h"

#include "stepcontroller.h"

namespace pipestep {

SettingsEdit::SettingsEdit(StepController* controller, const Settings& before,
                           const Settings& after, const QString& what, Kind kind)
    : QUndoCommand(what), m_controller(controller), m_before(before), m_after(after), m_kind(kind)
{
    m_last.start();
}

void SettingsEdit::undo()
{
    m_controller->setSettings(m_before);
}

void SettingsEdit::redo()
{
    m_controller->setSettings(m_after);
}

bool SettingsEdit::mergeWith(const QUndoCommand* other)
{
    // Only a run of quick view changes, a drag or a held arrow key, is one edit.
    if (other->id() != id() || m_kind == Other || m_last.elapsed() > 1000)
        return false;
    m_after = static_cast<const SettingsEdit*>(other)->m_after;
    m_last.start();
    return true;
}

} // namespace pipestep
