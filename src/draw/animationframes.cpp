// SPDX-License-Identifier: MIT
#include "animationframes.h"

#include "colourimage.h"
#include "labellayout.h"

#include <QPainter>

#include <algorithm>
#include <cmath>
#include <cstring>

namespace pipestep {

namespace {
const QColor frameBackground(32, 32, 32);
const QColor sceneBackground(48, 48, 48); // around the window, as in the viewport
constexpr int kGap = 8;                   // between views side by side
} // namespace

AnimationFrames::AnimationFrames(std::shared_ptr<const Trace> trace, ViewportView view,
                                 Colormap colormap)
    : m_trace(std::move(trace)), m_cursor(m_trace), m_view(view), m_colormap(colormap)
{
    const Trace& t = *m_trace;
    const QSize window(t.width(), t.height());
    m_factor = enlargement(window, 240);
    const QSize picture = window * m_factor;
    // A caption and a legend read from the back of a lecture hall on a frame of any size.
    m_font = QFont(QStringLiteral("DejaVu Sans"));
    m_font.setPixelSize(std::clamp(picture.height() / 30, 13, 28));
    const QFontMetrics metrics(m_font);
    const bool all = view == ViewportView::All;
    const bool depth = all || view == ViewportView::Depth;
    const int legendWidth = depthLegendWidth(metrics, false);
    const int height =
        std::max(picture.height(), depth ? depthLegendLeastHeight(metrics, legendWidth) : 0);
    int x = 0;
    if (all || view == ViewportView::Image) {
        m_image = QRect(QPoint(x, 0), picture);
        x += picture.width() + kGap;
    }
    if (depth) {
        m_depth = QRect(QPoint(x, 0), picture);
        m_legend = QRect(x + picture.width(), 0, legendWidth, height);
        x += picture.width() + legendWidth + kGap;
    }
    if (all || view == ViewportView::Scene) {
        m_scene = QRect(QPoint(x, 0), picture);
        x += picture.width() + kGap;
    }
    // One line for the step and its number when the longest this run can have fits, else the
    // name on as many lines as it takes and the number below.
    // The longest caption this run can have, each number as wide as its largest.
    auto nines = [](int64_t largest) {
        return QString(static_cast<int>(QString::number(largest).size()), QChar('9'));
    };
    const QString polygons = nines(t.polygonCount());
    const QString longest = QStringLiteral("Z-buffer, polygon %1 (%1 of %1), scanline %2")
                                .arg(polygons, nines(t.height()));
    const QString number = QStringLiteral("step %1 of %1").arg(nines(t.stepCount));
    const int pad = m_font.pixelSize() / 2;
    const int room = x - kGap - 2 * pad;
    if (metrics.horizontalAdvance(longest + "    " + number) <= room) {
        m_captionLines = 1;
    } else {
        // Word-wrapped on as many lines as the narrowest frame needs, never cut.
        const QRect wrapped =
            metrics.boundingRect(QRect(0, 0, std::max(room, 1), 100000), Qt::TextWordWrap, longest);
        m_captionLines = (wrapped.height() + metrics.height() - 1) / metrics.height() + 1;
    }
    m_captionHeight = metrics.height() * m_captionLines + pad;
    m_base = QImage(x - kGap, height + m_captionHeight, QImage::Format_RGB32);
    m_base.fill(frameBackground);
    m_palette = ownerPalette(t);
    m_range = drawableDepthRange(t);
}

QRect AnimationFrames::pictureRect(ViewportView view) const
{
    switch (view) {
    case ViewportView::Image:
        return m_image;
    case ViewportView::Depth:
        return m_depth;
    case ViewportView::Scene:
        return m_scene;
    case ViewportView::All:
    case ViewportView::Difference: // (no animation's: it is the window's alone)
        break;
    }
    return QRect(QPoint(0, 0), QSize(m_base.width(), m_base.height() - m_captionHeight));
}

void AnimationFrames::drawPixels(const QRect& window)
{
    const FrameBuffer& buffers = m_cursor.buffers();
    const int f = m_factor;
    // The heatmap's range is known from the Cull step on; before it the z-buffer is empty.
    const DepthRange range = m_cursor.hasCulled() ? m_range : DepthRange();
    const int cell = emptyCheckerCell(f);
    for (int y = window.top(); y <= window.bottom(); ++y) {
        const size_t row = static_cast<size_t>(y) * buffers.width;
        for (int j = y * f; j < (y + 1) * f; ++j) {
            if (!m_image.isEmpty()) {
                auto* line =
                    reinterpret_cast<QRgb*>(m_base.scanLine(m_image.top() + j)) + m_image.left();
                for (int x = window.left(); x <= window.right(); ++x) {
                    const QRgb colour = pixelRgb(buffers, row + x, m_palette);
                    std::fill(line + x * f, line + (x + 1) * f, colour);
                }
            }
            if (!m_depth.isEmpty()) {
                auto* line =
                    reinterpret_cast<QRgb*>(m_base.scanLine(m_depth.top() + j)) + m_depth.left();
                for (int i = window.left() * f; i < (window.right() + 1) * f; ++i)
                    line[i] =
                        depthColour(buffers.depth[row + i / f], range, m_colormap, i, j, cell);
            }
        }
    }
}

WindowToDevice AnimationFrames::sceneMap(WireframeSpace space) const
{
    if (space == WireframeSpace::Screen)
        return {static_cast<double>(m_factor), QPointF(m_scene.topLeft())};
    // Before the fit the scene is in its own coordinates: it and the window, fitted.
    const QRectF bounds = wireframeBounds(*m_trace, space);
    const double zoom = 0.96 * std::min(m_scene.width() / std::max(bounds.width(), 1e-9),
                                        m_scene.height() / std::max(bounds.height(), 1e-9));
    return {zoom, QRectF(m_scene).center() - bounds.center() * zoom};
}

void AnimationFrames::drawScene()
{
    QPainter painter(&m_base);
    painter.setClipRect(m_scene);
    painter.fillRect(m_scene, sceneBackground);
    painter.setFont(m_font);
    WireframeStyle style;
    style.space = wireframeSpace(m_cursor.step().stage);
    style.statuses = m_cursor.hasCulled();
    style.normals = false;
    style.lineWidth = std::max(1.0, m_font.pixelSize() / 14.0);
    const WindowToDevice map = sceneMap(style.space);
    style.seen = QRectF((QPointF(m_scene.topLeft()) - map.offset) / map.scale,
                        (QPointF(m_scene.bottomRight()) - map.offset) / map.scale);
    LabelLayout labels(QRectF(m_scene), labelBacking(style));
    if (!drawWireframe(painter, *m_trace, map, style, 20000, &labels)) {
        painter.setPen(Qt::white);
        painter.drawText(QRectF(m_scene).adjusted(8, 8, -8, -8), Qt::AlignCenter | Qt::TextWordWrap,
                         QStringLiteral("Over 20000 polygons: the wireframe is not drawn"));
    }
    labels.paint(painter);
}

void AnimationFrames::drawLegend()
{
    QPainter painter(&m_base);
    painter.setFont(m_font);
    drawDepthLegend(painter, m_legend, m_cursor.hasCulled() ? m_range : DepthRange(), m_colormap);
}

void AnimationFrames::drawOverlays(int64_t index)
{
    const Trace& t = *m_trace;
    const Step step = Cursor::stepAt(t, index);
    const bool whole = m_wholePolygons && polygonDrawn(t, index);
    QPainter painter(&m_frame);
    // Not smoothed: the marks stay in their own few colours, so that a frame stays exact.
    painter.setRenderHint(QPainter::Antialiasing, false);
    const double width = std::max(1.0, m_font.pixelSize() / 14.0);
    for (const QRect& panel : {m_image, m_depth, m_scene}) {
        if (panel.isEmpty())
            continue;
        painter.setClipRect(panel);
        const QPointF origin(panel.topLeft());
        // The polygon the step is at, as the viewport outlines the one selected.
        if (step.polygon >= 0) {
            QPolygonF outline;
            for (int k = 0; k < t.polygonVertexCount(step.polygon); ++k) {
                const glm::dvec3& v = t.screenVertex(step.polygon, k);
                outline << origin + QPointF(v.x, v.y) * m_factor;
            }
            painter.setPen(QPen(QColor(255, 235, 0), width * 2.5));
            painter.drawPolygon(outline);
        }
        // The scanline being drawn.
        if (step.stage == Stage::ZBuffer && step.scanline >= 0 && !whole) {
            painter.setPen(QPen(QColor(255, 60, 200), width * 1.5));
            const double y = origin.y() + (step.scanline + 0.5) * m_factor;
            painter.drawLine(QPointF(panel.left(), y), QPointF(panel.right() + 1, y));
        }
    }
}

void AnimationFrames::drawCaption(const QString& left, const QString& right)
{
    QPainter painter(&m_frame);
    const QRect strip(0, m_frame.height() - m_captionHeight, m_frame.width(), m_captionHeight);
    painter.fillRect(strip, QColor(0, 0, 0));
    painter.setFont(m_font);
    painter.setPen(Qt::white);
    const int pad = m_font.pixelSize() / 2;
    const QFontMetrics metrics(m_font);
    const QRect text = strip.adjusted(pad, pad / 2, -pad, -pad / 2);
    if (m_captionLines == 1) {
        // The step's name, then its number at the right.
        const int rightWidth = metrics.horizontalAdvance(right);
        painter.drawText(text, Qt::AlignVCenter | Qt::AlignRight, right);
        const QRect room = text.adjusted(0, 0, -rightWidth - m_font.pixelSize(), 0);
        painter.drawText(room, Qt::AlignVCenter | Qt::AlignLeft,
                         metrics.elidedText(left, Qt::ElideRight, room.width()));
    } else {
        const int nameLines = m_captionLines - 1;
        const QRect name(text.left(), text.top(), text.width(), metrics.height() * nameLines);
        painter.drawText(name, Qt::AlignTop | Qt::AlignLeft | Qt::TextWordWrap, left);
        painter.drawText(QRect(text.left(), name.bottom() + 1, text.width(), metrics.height()),
                         Qt::AlignVCenter | Qt::AlignLeft, right);
    }
    painter.end();
    // Its text in 16 greys: smoothed edges, yet few colours, so that the frames stay exact in
    // a GIF's 256 (white on black, every channel alike).
    for (int y = strip.top(); y <= strip.bottom(); ++y) {
        auto* line = reinterpret_cast<QRgb*>(m_frame.scanLine(y));
        for (int x = 0; x < m_frame.width(); ++x) {
            const int grey = (qGreen(line[x]) + 8) / 17 * 17;
            line[x] = qRgb(grey, grey, grey);
        }
    }
}

const QImage& AnimationFrames::frameAt(int64_t index, const QString& caption)
{
    const Trace& t = *m_trace;
    m_cursor.seek(index);
    const size_t log = m_cursor.logPosition();
    if (!m_image.isEmpty() || !m_depth.isEmpty()) {
        // Only the pixels written since the frame before, unless this one is earlier.
        QRect window;
        if (!m_drawn || log < m_baseLog) {
            window = QRect(0, 0, t.width(), t.height());
        } else {
            int left = t.width(), right = -1, top = t.height(), bottom = -1;
            for (size_t p = m_baseLog; p < log; ++p) {
                const DepthWrite write = t.log.at(p);
                if (!write.passed)
                    continue;
                const int x = static_cast<int>(write.pixel % t.width());
                const int y = static_cast<int>(write.pixel / t.width());
                left = std::min(left, x);
                right = std::max(right, x);
                top = std::min(top, y);
                bottom = std::max(bottom, y);
            }
            if (right >= 0)
                window = QRect(QPoint(left, top), QPoint(right, bottom));
        }
        // The heatmap's colours take their range from the Cull step on.
        const int legendKey = m_cursor.hasCulled() ? 1 : 0;
        if (!m_depth.isEmpty() && legendKey != m_legendKey) {
            window = QRect(0, 0, t.width(), t.height());
            drawLegend();
            m_legendKey = legendKey;
        }
        if (!window.isEmpty())
            drawPixels(window);
    }
    if (!m_scene.isEmpty()) {
        const int key = static_cast<int>(wireframeSpace(m_cursor.step().stage)) * 2 +
                        (m_cursor.hasCulled() ? 1 : 0);
        if (key != m_sceneKey) {
            drawScene();
            m_sceneKey = key;
        }
    }
    m_drawn = true;
    m_baseLog = log;

    if (m_frame.size() != m_base.size())
        m_frame = m_base.copy();
    else
        std::memcpy(m_frame.bits(), m_base.constBits(), m_base.sizeInBytes());
    drawOverlays(index);
    drawCaption(caption.isEmpty() ? stepCaption(t, index, m_wholePolygons) : caption,
                QStringLiteral("step %1 of %2").arg(index + 1).arg(t.stepCount));
    return m_frame;
}

bool AnimationFrames::polygonDrawn(const Trace& trace, int64_t index)
{
    const Step step = Cursor::stepAt(trace, index);
    return step.stage == Stage::ZBuffer &&
           Cursor::indexOf(trace, {Stage::ZBuffer, step.polygon, -1}) == index;
}

QString AnimationFrames::stepCaption(const Trace& trace, int64_t index, bool wholePolygons)
{
    const Step step = Cursor::stepAt(trace, index);
    QString caption = QString::fromStdString(stageTitle(step.stage));
    if (step.stage == Stage::Cull)
        caption += QStringLiteral(": %1 of %2 polygons visible")
                       .arg(trace.statusCount(PolygonStatus::Visible))
                       .arg(trace.polygonCount());
    if (step.polygon >= 0) {
        // Its place among the visible polygons, drawn in file order.
        const auto& visible = trace.visiblePolygons;
        const auto at = std::lower_bound(visible.begin(), visible.end(), step.polygon);
        caption += QStringLiteral(", polygon %1 (%2 of %3)")
                       .arg(step.polygon)
                       .arg(at - visible.begin() + 1)
                       .arg(visible.size());
    }
    if (wholePolygons && polygonDrawn(trace, index))
        return caption + QStringLiteral(" drawn");
    if (step.scanline >= 0)
        caption += QStringLiteral(", scanline %1").arg(step.scanline);
    return caption;
}

} // namespace pipestep
