// SPDX-License-Identifier: MIT
#include "rasterview.h"

#include "colourimage.h"
#include "depthheatmap.h"
#include "imagecompare.h"
#include "numbertext.h"
#include "selectedpolygon.h"
#include "stepcontroller.h"
#include "wireframe.h"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QWheelEvent>

#include <glm/geometric.hpp>

#include <cmath>

namespace pipestep {

namespace {

constexpr int wireframeLimit = 20000; // polygons in view; beyond this the wireframe is a blur
constexpr double gridZoom = 8.0;      // the pixel grid shows from 8 screen pixels a pixel

} // namespace

RasterView::RasterView(QWidget* parent) : QWidget(parent)
{
    setMouseTracking(true);
    setFocusPolicy(Qt::StrongFocus);
    setMinimumSize(160, 120);
    setAttribute(Qt::WA_OpaquePaintEvent);
}

void RasterView::setLegendBeside(bool beside)
{
    m_legendBeside = beside;
    if (m_fitted)
        fitToWidget();
}

void RasterView::refresh()
{
    m_stale = true;
    if (m_fitted)
        fitToWidget();
    update();
}

int RasterView::legendWidth() const
{
    // The full legend while it leaves the heatmap most of the width.
    const int full = depthLegendWidth(fontMetrics(), false);
    return width() >= 3 * full ? full : depthLegendWidth(fontMetrics(), true);
}

QSize RasterView::windowSize() const
{
    if (!m_controller || !m_controller->hasTrace())
        return QSize(600, 600);
    return QSize(m_controller->trace().width(), m_controller->trace().height());
}

QPointF RasterView::toWidget(QPointF windowPoint) const
{
    const QPointF middle(width() / 2.0, height() / 2.0);
    return (windowPoint - m_centre) * m_zoom + middle;
}

QPoint RasterView::pixelAt(QPointF widgetPosition) const
{
    const QPointF middle(width() / 2.0, height() / 2.0);
    const QPointF p = (widgetPosition - middle) / m_zoom + m_centre;
    return QPoint(static_cast<int>(std::floor(p.x())), static_cast<int>(std::floor(p.y())));
}

void RasterView::setView(double zoom, QPointF centre, bool fitted)
{
    if (space() != WireframeSpace::Screen)
        return; // the scene before the fit is in other coordinates: it keeps its own view
    m_zoom = std::clamp(zoom, 1e-6, 256.0);
    m_centre = centre;
    m_fitted = fitted;
    if (m_fitted)
        fitToWidget();
    update();
}

QRectF RasterView::contentBounds() const
{
    // The window; in the scene view before the fit, the scene and the window together.
    if (m_mode == Mode::Scene && m_controller && m_controller->hasTrace())
        return wireframeBounds(m_controller->trace(), space());
    return QRectF(QPointF(0, 0), QSizeF(windowSize()));
}

WireframeSpace RasterView::space() const
{
    if (m_mode != Mode::Scene || !m_controller || !m_controller->hasTrace())
        return WireframeSpace::Screen;
    return wireframeSpace(m_controller->step().stage);
}

void RasterView::fitToWidget()
{
    const QRectF content = contentBounds();
    int room = width();
    if (m_mode == Mode::Depth && m_legendBeside)
        room -= legendWidth();
    m_zoom = std::max(1e-4, 0.96 * std::min(room / content.width(), height() / content.height()));
    // Centred in the room left of the legend.
    m_centre = content.center() + QPointF((width() - room) / (2.0 * m_zoom), 0);
    m_fitted = true;
    update();
}

void RasterView::zoomBy(double factor)
{
    m_zoom = std::clamp(m_zoom * factor, 1e-6, 256.0);
    m_fitted = false;
    emit viewChanged(m_zoom, m_centre, m_fitted);
    update();
}

void RasterView::paintEvent(QPaintEvent*)
{
    QPainter painter(this);
    painter.fillRect(rect(), m_presentation ? QColor(0, 0, 0) : QColor(48, 48, 48));
    if (!m_controller || !m_controller->hasTrace()) {
        painter.setPen(Qt::white);
        painter.drawText(rect(), Qt::AlignCenter, tr("Open a scene: File > Open (Ctrl+O)"));
        return;
    }
    // The scene view's labels (lights, window, v1, v2, ..., n^) kept apart and in sight.
    LabelLayout labels(rect(), QColor(0, 0, 0, 170));
    if (m_mode == Mode::Scene)
        paintWireframe(painter, labels);
    else
        paintRaster(painter);
    paintOverlays(painter, labels);
    labels.paint(painter); // over every line
    m_labelsShown = labels.texts();
}

bool RasterView::paintNotice(QPainter& painter)
{
    if (m_mode != Mode::Difference)
        return false;
    painter.setPen(Qt::white);
    if (!m_imageCompare || m_imageCompare->difference().size() != windowSize()) {
        painter.drawText(rect(), Qt::AlignCenter | Qt::TextWordWrap,
                         tr("File > Compare with an image... shows here how your renderer's "
                            "image differs from this run's"));
        return true;
    }
    // Their image is compared with the run's end: before it, that end is not known yet.
    if (m_controller->step().stage != Stage::Image) {
        painter.drawText(rect().adjusted(12, 0, -12, 0), Qt::AlignCenter | Qt::TextWordWrap,
                         tr("Your image is compared with the image at the end of the run: step "
                            "to 5 Image (End) to see the difference"));
        return true;
    }
    return false;
}

void RasterView::paintRaster(QPainter& painter)
{
    if (paintNotice(painter))
        return;
    const Trace& trace = m_controller->trace();
    if (m_paletteOf.lock().get() != &trace) {
        // What stays the same for the whole run is worked out once for it.
        m_palette = ownerPalette(trace);
        m_range = drawableDepthRange(trace);
        m_paletteOf = m_controller->tracePointer();
        m_stale = true;
    }
    const QRect window(QPoint(0, 0), windowSize());
    const QRect seen = QRect(pixelAt(QPointF(0, 0)), pixelAt(QPointF(width() - 1, height() - 1)))
                           .intersected(window);
    if (seen.isEmpty())
        return;
    const QRectF shown(toWidget(QPointF(seen.topLeft())),
                       toWidget(QPointF(seen.bottomRight() + QPoint(1, 1))));
    const QRect target = shown.toAlignedRect().intersected(rect());
    const double ratio = devicePixelRatioF();
    const QSize size(static_cast<int>(std::ceil(target.width() * ratio)),
                     static_cast<int>(std::ceil(target.height() * ratio)));
    if (m_stale || m_image.size() != size || m_imageZoom != m_zoom || m_imageCentre != m_centre ||
        m_imageSize != this->size())
        sampleRaster(target, seen, size);
    painter.drawImage(target.topLeft(), m_image);

    if (m_zoom >= gridZoom) {
        painter.setPen(QPen(QColor(0, 0, 0, 70), 1));
        for (int x = seen.left(); x <= seen.right() + 1; ++x)
            painter.drawLine(toWidget(QPointF(x, seen.top())),
                             toWidget(QPointF(x, seen.bottom() + 1)));
        for (int y = seen.top(); y <= seen.bottom() + 1; ++y)
            painter.drawLine(toWidget(QPointF(seen.left(), y)),
                             toWidget(QPointF(seen.right() + 1, y)));
    }
    if (m_mode == Mode::Depth) {
        // The range is known from the Cull step on; before it the z-buffer is empty.
        const DepthRange range = m_controller->cursor().hasCulled() ? m_range : DepthRange();
        const int legend = legendWidth();
        const QRect place =
            m_legendBeside ? QRect(width() - legend, 0, legend, std::min(height(), 420))
                           : depthLegendPlace(this->size(), shown, legend,
                                              depthLegendLeastHeight(fontMetrics(), legend), 420);
        drawDepthLegend(painter, place, range, m_colormap);
    }
}

void RasterView::sampleRaster(QRect target, QRect seen, QSize size)
{
    // Only what is in sight, one sample per screen pixel (a device pixel: on a screen of twice
    // the density, twice as many each way, so it stays sharp), however large the window the
    // pipeline drew; enlarged, each pixel a sharp square (nearest sample, never smoothed). An
    // empty depth's checkerboard is the screen's, finer than a pixel once pixels are large.
    const Trace& trace = m_controller->trace();
    const double ratio = devicePixelRatioF();
    const FrameBuffer& buffers = m_controller->cursor().buffers();
    m_image = QImage(size, QImage::Format_RGB32);
    const int cell = emptyCheckerCell(m_zoom * ratio);
    std::vector<int> columns(size.width());
    for (int i = 0; i < size.width(); ++i)
        columns[i] = std::clamp(pixelAt(QPointF(target.left() + (i + 0.5) / ratio, 0)).x(),
                                seen.left(), seen.right());
    const int left = static_cast<int>(std::lround(target.left() * ratio));
    const int top = static_cast<int>(std::lround(target.top() * ratio));
    for (int j = 0; j < size.height(); ++j) {
        const int y = std::clamp(pixelAt(QPointF(0, target.top() + (j + 0.5) / ratio)).y(),
                                 seen.top(), seen.bottom());
        auto* line = reinterpret_cast<QRgb*>(m_image.scanLine(j));
        const size_t row = static_cast<size_t>(y) * trace.width();
        if (m_mode == Mode::Image) {
            for (int i = 0; i < size.width(); ++i)
                line[i] = pixelRgb(buffers, row + columns[i], m_palette);
        } else if (m_mode == Mode::Difference) {
            const auto* difference =
                reinterpret_cast<const QRgb*>(m_imageCompare->difference().constScanLine(y));
            for (int i = 0; i < size.width(); ++i)
                line[i] = difference[columns[i]];
        } else {
            for (int i = 0; i < size.width(); ++i)
                line[i] = depthColour(buffers.depth[row + columns[i]], m_range, m_colormap,
                                      left + i, top + j, cell);
        }
    }
    m_image.setDevicePixelRatio(ratio);
    m_stale = false;
    m_imageZoom = m_zoom;
    m_imageCentre = m_centre;
    m_imageSize = this->size();
}

void RasterView::paintWireframe(QPainter& painter, LabelLayout& labels)
{
    const QPointF origin = toWidget(QPointF(0, 0));
    WireframeStyle style;
    style.space = space();
    // From the Cull step on, unless a question counts them.
    style.statuses = m_controller->cursor().hasCulled() && !m_guard.hidesStatuses();
    style.normals = m_showNormals;
    style.lineWidth = lineWidth();
    style.seen =
        QRectF(QPointF(pixelAt(QPointF(0, 0))), QPointF(pixelAt(QPointF(width(), height()))));
    style.background = m_presentation ? QColor(20, 20, 20) : QColor(64, 64, 64);
    for (int k = 0; k < m_controller->trace().lightCount(); ++k)
        if (m_guard.hidesLight(k))
            style.hiddenLights.push_back(k);
    if (!drawWireframe(painter, m_controller->trace(), {m_zoom, origin}, style, wireframeLimit,
                       &labels)) {
        painter.setPen(Qt::white);
        painter.drawText(
            rect().adjusted(8, 8, -8, -8), Qt::AlignBottom | Qt::AlignLeft,
            tr("Over %1 polygons in sight: zoom in to see the wireframe.").arg(wireframeLimit));
    }
}

void RasterView::paintOverlays(QPainter& painter, LabelLayout& labels)
{
    const Trace& trace = m_controller->trace();
    painter.setRenderHint(QPainter::Antialiasing, true);
    const int selected = m_controller->selectedPolygon();
    if (selected >= 0 && selected < trace.polygonCount()) {
        // Its outline; in the scene view also the winding v1 -> v2 -> v3 and the normal.
        SelectionStyle style;
        style.lineWidth = lineWidth();
        style.winding = m_mode == Mode::Scene;
        style.normalKnown = m_controller->cursor().hasCulled();
        style.normalHidden = m_guard.hidesNormal(selected);
        style.normalLength = 60.0 * (m_presentation ? 1.5 : 1.0);
        drawSelectedPolygon(painter, trace, selected, space(), {m_zoom, toWidget(QPointF(0, 0))},
                            style, labels);
    }

    // The scanline being drawn.
    const Step step = m_controller->step();
    if (step.stage == Stage::ZBuffer && step.scanline >= 0) {
        painter.setPen(QPen(QColor(255, 60, 200), lineWidth() * 1.5));
        const double y = step.scanline + 0.5;
        painter.drawLine(toWidget(QPointF(0, y)), toWidget(QPointF(trace.width(), y)));
    }

    // The selected pixel.
    if (const auto pixel = m_controller->selectedPixel()) {
        painter.setRenderHint(QPainter::Antialiasing, false);
        painter.setPen(QPen(QColor(0, 255, 255), lineWidth() * 2));
        const QPointF corner = toWidget(QPointF(*pixel));
        const double side = std::max(6.0, m_zoom);
        const QPointF middle = corner + QPointF(m_zoom, m_zoom) / 2.0;
        painter.drawRect(QRectF(middle - QPointF(side, side) / 2.0, QSizeF(side, side)));
    }
}

void RasterView::wheelEvent(QWheelEvent* event)
{
    // Zoom about the point under the pointer, so it stays put.
    const QPointF before = (event->position() - QPointF(width() / 2.0, height() / 2.0)) / m_zoom;
    const double factor = std::pow(1.0015, event->angleDelta().y());
    const double zoom = std::clamp(m_zoom * factor, 1e-6, 256.0);
    const QPointF after = before * m_zoom / zoom;
    m_centre += before - after;
    m_zoom = zoom;
    m_fitted = false;
    emit viewChanged(m_zoom, m_centre, m_fitted);
    update();
}

void RasterView::mousePressEvent(QMouseEvent* event)
{
    m_pressAt = event->position().toPoint();
    m_pressCentre = m_centre;
    m_dragging = false;
}

void RasterView::mouseMoveEvent(QMouseEvent* event)
{
    const QPoint pixel = pixelAt(event->position());
    const QSize window = windowSize();
    const bool inside = pixel.x() >= 0 && pixel.y() >= 0 && pixel.x() < window.width() &&
                        pixel.y() < window.height();
    // Pixels are the screen's: the scene before the fit has none.
    emit pixelHovered(inside && space() == WireframeSpace::Screen ? pixel : QPoint(-1, -1));
    if (!(event->buttons() & (Qt::LeftButton | Qt::MiddleButton | Qt::RightButton)))
        return;
    const QPoint moved = event->position().toPoint() - m_pressAt;
    if (!m_dragging && moved.manhattanLength() < 4)
        return;
    m_dragging = true;
    if (m_mode == Mode::Scene && (event->buttons() & Qt::LeftButton)) {
        // Dragging the scene turns the view: right turns the front to the right.
        const QPoint step = event->position().toPoint() - m_pressAt;
        m_pressAt = event->position().toPoint();
        emit rotateRequested(-0.5 * step.x(), 0.5 * step.y());
        return;
    }
    m_centre = m_pressCentre - QPointF(moved) / m_zoom;
    m_fitted = false;
    emit viewChanged(m_zoom, m_centre, m_fitted);
    update();
}

void RasterView::mouseReleaseEvent(QMouseEvent* event)
{
    if (!m_dragging && event->button() == Qt::LeftButton) {
        const QPoint pixel = pixelAt(event->position());
        const QSize window = windowSize();
        if (space() == WireframeSpace::Screen && pixel.x() >= 0 && pixel.y() >= 0 &&
            pixel.x() < window.width() && pixel.y() < window.height())
            emit pixelClicked(pixel);
    }
    m_dragging = false;
}

bool RasterView::choosePixelByKey(QKeyEvent* event)
{
    // A pixel chosen with the keyboard alone: Enter takes the one in the middle of the view,
    // Alt+arrows move it by a pixel (with Shift, by ten), as a click would choose it.
    const QSize window = windowSize();
    if (space() == WireframeSpace::Screen && !window.isEmpty()) {
        const auto chosen = m_controller->selectedPixel();
        QPoint pixel = chosen ? *chosen : pixelAt(QPointF(width() / 2.0, height() / 2.0));
        const int by = (event->modifiers() & Qt::ShiftModifier) ? 10 : 1;
        bool choose = event->key() == Qt::Key_Return || event->key() == Qt::Key_Enter;
        if (event->modifiers() & Qt::AltModifier) {
            choose = true;
            switch (event->key()) {
            case Qt::Key_Left:
                pixel.rx() -= by;
                break;
            case Qt::Key_Right:
                pixel.rx() += by;
                break;
            case Qt::Key_Up:
                pixel.ry() -= by;
                break;
            case Qt::Key_Down:
                pixel.ry() += by;
                break;
            default:
                choose = false;
            }
        }
        if (choose) {
            pixel.setX(std::clamp(pixel.x(), 0, window.width() - 1));
            pixel.setY(std::clamp(pixel.y(), 0, window.height() - 1));
            emit pixelClicked(pixel);
            update();
            return true;
        }
    }
    return false;
}

void RasterView::keyPressEvent(QKeyEvent* event)
{
    if (choosePixelByKey(event))
        return;
    const double step = 40.0 / m_zoom;
    const bool turn = m_mode == Mode::Scene && !(event->modifiers() & Qt::ShiftModifier);
    switch (event->key()) {
    case Qt::Key_Plus:
    case Qt::Key_Equal:
        zoomBy(1.25);
        return;
    case Qt::Key_Minus:
        zoomBy(0.8);
        return;
    case Qt::Key_0:
        fitToWidget();
        emit viewChanged(m_zoom, m_centre, m_fitted);
        return;
    case Qt::Key_Left:
        if (turn)
            emit rotateRequested(5, 0);
        else
            m_centre.rx() -= step;
        break;
    case Qt::Key_Right:
        if (turn)
            emit rotateRequested(-5, 0);
        else
            m_centre.rx() += step;
        break;
    case Qt::Key_Up:
        if (turn)
            emit rotateRequested(0, -5);
        else
            m_centre.ry() -= step;
        break;
    case Qt::Key_Down:
        if (turn)
            emit rotateRequested(0, 5);
        else
            m_centre.ry() += step;
        break;
    default:
        QWidget::keyPressEvent(event);
        return;
    }
    if (!turn) {
        m_fitted = false;
        emit viewChanged(m_zoom, m_centre, m_fitted);
        update();
    }
}

} // namespace pipestep
