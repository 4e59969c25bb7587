// SPDX-License-Identifier: MIT
#pragma once

#include "lighttablemodel.h"
#include "panel.h"
#include "settings.h"

#include <QCheckBox>

#include <functional>

class QScrollArea;

namespace Ui {
class ScenePanel;
}

namespace pipestep {

class StepController;

// Everything around the scene a user can change: the view rotation, the window size, fit,
// shading, ambient light and the lights. Each change re-runs the pipeline at the same step.
class ScenePanel : public Panel {
    Q_OBJECT
public:
    std::optional<QImage> snapshotPicture(const QString& at) const override;
    explicit ScenePanel(StepController* controller, QWidget* parent = nullptr);
    ~ScenePanel() override;

    LightTableModel& lights() { return m_lights; }

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    void connectControls();              // each control changes its own setting
    void addMistakes(QWidget* contents); // What if...: a box and its line for each
    void traceChanged();
    // One control's edit of the settings, for the controller to run and undo.
    void change(const QString& what, const std::function<void(Settings&)>& apply,
                bool viewChange = false);
    void editLights();

    Ui::ScenePanel* m_ui;
    LightTableModel m_lights;
    bool m_showing = false; // the controls are being set from the trace
    std::vector<std::pair<Mistake, QCheckBox*>> m_mistakes; // the "What if..." list
    QScrollArea* m_area;
};

} // namespace pipestep
