#pragma once

#include "pipelinemodel.h"

#include <QDockWidget>

namespace Ui {
class PipelinePanel;
}

namespace pipestep {

class StepController;

// The stages in the lecture's order with their counts, the current step marked; a click on a
// stage or a polygon takes the cursor there.
class PipelinePanel : public QDockWidget {
    Q_OBJECT
public:
    explicit PipelinePanel(StepController* controller, QWidget* parent = nullptr);
    ~PipelinePanel() override;

    PipelineModel& model() { return m_model; }

private:
    void traceChanged();
    void cursorChanged();

    Ui::PipelinePanel* m_ui;
    StepController* m_controller;
    PipelineModel m_model;
};

} // namespace pipestep
