// SPDX-License-Identifier: MIT
#pragma once

#include "fittedcolumns.h"
#include "panel.h"
#include "pixelhistorymodel.h"

namespace Ui {
class PixelPanel;
}

namespace pipestep {

class ImageCompare;

class StepController;

// A pixel's history: every polygon that covered it up to the current step, in order, its
// depth against what the z-buffer held, whether it was written, and the winner.
class PixelPanel : public Panel {
    Q_OBJECT
public:
    std::optional<QImage> snapshotPicture(const QString& at) const override;
    explicit PixelPanel(StepController* controller, QWidget* parent = nullptr);
    ~PixelPanel() override;

    PixelHistoryModel& model() { return m_model; }
    // Your image (File > Compare with an image...): the chosen pixel's class against the run's.
    void setImageCompare(ImageCompare* compare);
    QString heading() const;
    QString colourWorking() const; // Gouraud and Phong: the pixel's colour worked out; else ""

private:
    void showStep() override { refresh(); }
    void refresh();

    Ui::PixelPanel* m_ui;
    ImageCompare* m_imageCompare = nullptr;
    FittedColumns* m_columns = nullptr;
    PixelHistoryModel m_model;
};

} // namespace pipestep
