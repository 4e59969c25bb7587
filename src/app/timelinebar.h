// SPDX-License-Identifier: MIT
#pragma once

#include <QToolBar>

class QLabel;
class QSlider;

namespace pipestep {

class StepController;

// The toolbar under the stepping one: where the cursor is ("step 12 of 90: Edge list, polygon
// 3") and a slider over every step of the run, to scrub.
class TimelineBar : public QToolBar {
    Q_OBJECT
public:
    TimelineBar(StepController* controller, QWidget* parent);

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    void update();
    void fitLabel();

    StepController* m_controller;
    QLabel* m_label;
    QSlider* m_timeline;
};

} // namespace pipestep
