// SPDX-License-Identifier: MIT
#pragma once

#include "answerguard.h"
#include "colormap.h"
#include "panel.h"
#include "viewportview.h"

#include <QImage>
#include <QPoint>

class QHBoxLayout;

namespace Ui {
class ViewportPanel;
}

namespace pipestep {

class ImageCompare;
class RasterView;
class CompareRun;
class CompareView;
class StepController;

// The window the pipeline draws into, at the current step: the image, the depth heatmap and
// the transformed polygons, one at a time or side by side, zoomed and panned together, with
// a readout of the pixel under the pointer.
class ViewportPanel : public Panel {
    Q_OBJECT
public:
    explicit ViewportPanel(StepController* controller, QWidget* parent = nullptr);
    ~ViewportPanel() override;

    Colormap colormap() const;
    void setColormap(Colormap colormap);
    ViewportView view() const;
    void setView(ViewportView view);
    // Compare mode: while it is on, the viewport shows A, B and their difference.
    void setCompare(CompareRun* compare);
    CompareView* compareView() const { return m_compareView; }
    CompareRun* compareRun() const { return m_compare; }
    // Your image (File > Compare with an image...): a fifth choice of view, the difference.
    void setImageCompare(ImageCompare* compare);
    void setPresentation(bool on);
    QImage snapshot(); // the views as shown
    QList<RasterView*> views() const;
    // What a lesson's unanswered questions ask: the views and the readout hide it.
    void setGuard(const AnswerGuard& guard);

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

signals:
    void colormapChanged(Colormap colormap);
    void viewChanged(ViewportView view);

private:
    void showStep() override { refresh(); }
    void showViews(int choice);
    void arrangeControls();
    void syncView(RasterView* from, double zoom, QPointF centre, bool fitted);
    void showReadout(QPoint pixel);
    void rotate(double yawDegrees, double pitchDegrees);
    void refresh();

    Ui::ViewportPanel* m_ui;
    QPoint m_hovered{-1, -1};
    QHBoxLayout* m_secondRow = nullptr; // the controls that do not fit on the first
    bool m_twoRows = false;
    AnswerGuard m_guard;
    CompareRun* m_compare = nullptr;
    CompareView* m_compareView = nullptr;
    RasterView* m_differenceView = nullptr;
    ImageCompare* m_imageCompare = nullptr;
};

} // namespace pipestep
