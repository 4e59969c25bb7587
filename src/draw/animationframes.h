// SPDX-License-Identifier: MIT
#pragma once

#include "colormap.h"
#include "cursor.h"
#include "depthheatmap.h"
#include "viewportview.h"
#include "wireframe.h"

#include <QFont>
#include <QImage>
#include <QRect>
#include <QString>

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace pipestep {

// The frames of an animation of one run: each step drawn as the debugger's viewport draws it
// (the current polygon outlined, the scanline being drawn, the heatmap with its legend of true
// z, the wireframe with culled polygons dashed), one window pixel a picture pixel (a small
// window enlarged by a whole factor, as zbuffer.png is), with a caption in a strip of its own
// below. Steps taken in order are cheap: a frame draws again only the pixels the z-buffer
// wrote since the one before, and the wireframe when the stage changes what it shows.
class AnimationFrames {
public:
    AnimationFrames(std::shared_ptr<const Trace> trace, ViewportView view, Colormap colormap);

    QSize size() const { return m_base.size(); }
    // Where a view's picture (without the heatmap's legend) is in the frame; empty when the
    // frame does not show it.
    QRect pictureRect(ViewportView view) const;
    int factor() const { return m_factor; }
    int captionHeight() const { return m_captionHeight; }

    // For an animation a frame per polygon (or stage): a polygon's last step stands for the
    // polygon drawn whole, so it is captioned "drawn" and its last scanline is not marked.
    void showWholePolygons(bool on) { m_wholePolygons = on; }

    // The frame at step `index` (RGB32), captioned with `caption`, or the step's own caption.
    // Valid until the next call.
    const QImage& frameAt(int64_t index, const QString& caption = {});

    // "Z-buffer, polygon 3 (4 of 12), scanline 296": the 4th of 12 visible polygons; "Cull: 12
    // of 20 polygons visible".
    static QString stepCaption(const Trace& trace, int64_t index, bool wholePolygons = false);

private:
    // Whether step `index` is the last of its polygon's z-buffer steps: the polygon drawn whole.
    static bool polygonDrawn(const Trace& trace, int64_t index);
    void drawPixels(const QRect& window);
    void drawScene();
    void drawLegend();
    void drawOverlays(int64_t index);
    void drawCaption(const QString& left, const QString& right);
    WindowToDevice sceneMap(WireframeSpace space) const;

    std::shared_ptr<const Trace> m_trace;
    Cursor m_cursor;
    ViewportView m_view;
    Colormap m_colormap;
    int m_factor = 1;
    QFont m_font;
    int m_captionHeight = 0;
    int m_captionLines = 1; // the step's name and its number on one line, or the name on
                            // m_captionLines - 1 and the number below
    bool m_wholePolygons = false;
    QRect m_image, m_depth, m_legend, m_scene; // in the frame; empty when not shown
    QImage m_base;                             // the pictures without what marks the step
    QImage m_frame;                            // m_base with the marks and the caption
    std::vector<QRgb> m_palette;
    DepthRange m_range;
    bool m_drawn = false;
    size_t m_baseLog = 0; // the write log position m_base shows
    int m_sceneKey = -1;  // what the wireframe was drawn for: its space and whether culled
    int m_legendKey = -1;
};

} // namespace pipestep
