// SPDX-License-Identifier: MIT
#pragma once

#include "drawordermodel.h"
#include "pipelinemodel.h"

#include <QDockWidget>

namespace Ui {
class PipelinePanel;
}

namespace pipestep {

class StepController;

// The stages in the lecture's order with their counts, and stage 4's polygons in the order it
// draws them; the current step is marked, and a click on a stage or a polygon goes there.
class PipelinePanel : public QDockWidget {
    Q_OBJECT
public:
    explicit PipelinePanel(StepController* controller, QWidget* parent = nullptr);
    ~PipelinePanel() override;

    PipelineModel& model() { return m_model; }
    DrawOrderModel& drawOrder() { return m_order; }

private:
    void traceChanged();
    void cursorChanged();

    Ui::PipelinePanel* m_ui;
    StepController* m_controller;
    PipelineModel m_model;
    DrawOrderModel m_order;
};

} // namespace pipestep
