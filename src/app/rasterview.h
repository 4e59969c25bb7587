// SPDX-License-Identifier: MIT
#pragma once

#include "answerguard.h"
#include "colormap.h"
#include "depthheatmap.h"
#include "trace.h"
#include "wireframe.h"

#include <QImage>
#include <QPoint>
#include <QPointF>
#include <QWidget>

#include <memory>
#include <vector>

namespace pipestep {

class ImageCompare;

class StepController;

// One view of the window the pipeline draws into, at the cursor's step: the transformed
// polygons as wireframe (culled ones marked, the light, the selected polygon's winding and
// normal), the colour image, or the depth heatmap with its legend. Zoom with the wheel or
// +/-, pan by dragging or with the arrow keys, 0 fits; a click selects a pixel.
class RasterView : public QWidget {
    Q_OBJECT
public:
    // Difference: your image against the run's (File > Compare with an image...).
    enum class Mode { Scene, Image, Depth, Difference };

    explicit RasterView(QWidget* parent = nullptr);

    void setController(StepController* controller)
    {
        m_controller = controller;
        refresh();
    }
    void setMode(Mode mode)
    {
        m_mode = mode;
        refresh();
    }
    Mode mode() const { return m_mode; }
    void setColormap(Colormap colormap)
    {
        m_colormap = colormap;
        refresh();
    }
    void setPresentation(bool on)
    {
        m_presentation = on;
        update();
    }
    void setShowNormals(bool on)
    {
        m_showNormals = on;
        update();
    }
    void setImageCompare(const ImageCompare* compare) { m_imageCompare = compare; }
    // What a lesson's unanswered questions ask: the labels show "?" in its place.
    void setGuard(const AnswerGuard& guard)
    {
        m_guard = guard;
        update();
    }
    // The labels the last paint drew (the lights, v1 v2 v3, the normal): what a student reads.
    const QStringList& labelsShown() const { return m_labelsShown; }
    // Depth: keep the legend's room beside the heatmap when fitting (one view), or draw the
    // legend over it (side by side, so all three views fit at the same size).
    void setLegendBeside(bool beside);

    QSize sizeHint() const override { return QSize(600, 600); }
    double zoom() const { return m_zoom; }
    QPointF centre() const { return m_centre; }
    bool fitted() const { return m_fitted; }
    // The window pixel under a widget position (may lie outside the window).
    QPoint pixelAt(QPointF widgetPosition) const;
    QPointF toWidget(QPointF windowPoint) const;

public slots:
    void setView(double zoom, QPointF centre, bool fitted);
    void fitToWidget();
    void zoomBy(double factor);
    void refresh(); // the step or the run changed: draw again

signals:
    void viewChanged(double zoom, QPointF centre, bool fitted);
    void pixelHovered(QPoint pixel); // (-1, -1) when the pointer leaves the window
    void pixelClicked(QPoint pixel);
    // Scene mode: a drag or an arrow key asks to turn the view by these angles.
    void rotateRequested(double yawDegrees, double pitchDegrees);

protected:
    void paintEvent(QPaintEvent* event) override;
    void resizeEvent(QResizeEvent*) override
    {
        if (m_fitted)
            fitToWidget();
    }
    void wheelEvent(QWheelEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;
    void leaveEvent(QEvent*) override { emit pixelHovered(QPoint(-1, -1)); }

private:
    void paintWireframe(class QPainter& painter, LabelLayout& labels);
    void paintRaster(class QPainter& painter);
    bool paintNotice(class QPainter& painter); // why the difference view has no picture yet
    void sampleRaster(QRect target, QRect seen, QSize size); // m_image made for the screen
    bool choosePixelByKey(QKeyEvent* event);
    void paintOverlays(class QPainter& painter, LabelLayout& labels);
    QSize windowSize() const;
    QRectF contentBounds() const;
    WireframeSpace space() const;
    int legendWidth() const;
    double lineWidth() const { return m_presentation ? 2.5 : 1.0; }

    StepController* m_controller = nullptr;
    Mode m_mode = Mode::Image;
    const ImageCompare* m_imageCompare = nullptr;
    Colormap m_colormap = Colormap::Viridis;
    bool m_presentation = false;
    bool m_showNormals = false;
    bool m_legendBeside = true;
    double m_zoom = 1.0;
    QPointF m_centre;
    bool m_fitted = true; // follows the widget's size until zoomed or panned
    QImage m_image;       // Image or Depth at the cursor, rebuilt when stale
    bool m_stale = true;
    double m_imageZoom = 0; // the view m_image was made for
    QPointF m_imageCentre;
    QSize m_imageSize;
    std::weak_ptr<const Trace> m_paletteOf; // the run m_palette and m_range belong to
    std::vector<QRgb> m_palette;
    DepthRange m_range;
    QPoint m_pressAt;
    QPointF m_pressCentre;
    bool m_dragging = false;
    AnswerGuard m_guard;
    QStringList m_labelsShown;
};

} // namespace pipestep
