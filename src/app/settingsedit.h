// SPDX-License-Identifier: MIT
#pragma once

#include "settings.h"

#include <QElapsedTimer>
#include <QUndoCommand>

namespace pipestep {

class StepController;

// One change the user made to the settings (an operation added, a light moved, the window
// resized...), undone by going back to the settings before it. The pipeline runs again either
// way and the cursor stays at the same step. A drag of the view is one edit: view changes
// that follow each other within a second merge.
class SettingsEdit : public QUndoCommand {
public:
    enum Kind { Other = -1, View = 1 };

    SettingsEdit(StepController* controller, const Settings& before, const Settings& after,
                 const QString& what, Kind kind = Other);

    void undo() override;
    void redo() override;
    int id() const override { return m_kind; }
    bool mergeWith(const QUndoCommand* other) override;

private:
    StepController* m_controller;
    Settings m_before, m_after;
    Kind m_kind;
    QElapsedTimer m_last; // since the latest change merged into this one
};

} // namespace pipestep
