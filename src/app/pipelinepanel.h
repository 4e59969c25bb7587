// SPDX-License-Identifier: MIT
#pragma once

#include "drawordermodel.h"
#include "panel.h"
#include "pipelinemodel.h"

namespace Ui {
class PipelinePanel;
}

namespace pipestep {

class StepController;

// The stages in the lecture's order with their counts, and stage 4's polygons in the order it
// draws them; the current step is marked, and a click on a stage or a polygon goes there.
class PipelinePanel : public Panel {
    Q_OBJECT
public:
    std::optional<QImage> snapshotPicture(const QString& at) const override;
    explicit PipelinePanel(StepController* controller, QWidget* parent = nullptr);
    ~PipelinePanel() override;

    PipelineModel& model() { return m_model; }
    DrawOrderModel& drawOrder() { return m_order; }

private:
    void traceChanged();
    void cursorChanged();

    Ui::PipelinePanel* m_ui;
    PipelineModel m_model;
    DrawOrderModel m_order;
};

} // namespace pipestep
