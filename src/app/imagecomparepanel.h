// SPDX-License-Identifier: MIT
#pragma once

#include "panel.h"

namespace Ui {
class ImageComparePanel;
}

namespace pipestep {

class ImageCompare;
class StepController;

// Your image: what File > Compare with an image... found, each kind of pixel counted with its
// colour in the difference view, and the mistakes on purpose that would draw it, best first;
// clicking one makes the run with it.
class ImageComparePanel : public Panel {
    Q_OBJECT
public:
    ImageComparePanel(StepController* controller, ImageCompare* compare, QWidget* parent = nullptr);
    ~ImageComparePanel() override;

    QString legendText() const; // as shown, without the markup
    QStringList candidates() const;

signals:
    void openWanted();

private:
    void refresh();
    void turnOn(int row);

    Ui::ImageComparePanel* m_ui;
    ImageCompare* m_compare;
};

} // namespace pipestep
