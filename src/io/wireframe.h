#pragma once

#include "trace.h"

#include <QImage>
#include <QPainter>
#include <QPointF>
#include <QRectF>

namespace pipestep {

// Where window coordinates land on the device being drawn: a uniform scale and a shift.
struct WindowToDevice {
    double scale = 1.0;
    QPointF offset;

    QPointF operator()(QPointF p) const { return p * scale + offset; }
    QPointF operator()(glm::vec3 p) const { return (*this)(QPointF(p.x, p.y)); }
};

struct WireframeStyle {
    bool statuses = true; // mark culled, degenerate and clipped polygons (from stage 3 on)
    bool normals = true;  // each unit normal as an arrow from the polygon's middle
    double lineWidth = 1.0;
    QRectF seen; // the part of the window in sight (window coordinates)
    QColor background{64, 64, 64};
};

// The transformed polygons as the scene view draws them: outlines (culled dashed), normals,
// and the lights as arrows from the middle of the window. Returns false, drawing no polygon,
// when more than `limit` are in sight.
bool drawWireframe(QPainter& painter, const Trace& trace, const WindowToDevice& map,
                   const WireframeStyle& style, int limit = 20000);

// An arrow from `from` to `to` with a filled head of `head` device pixels.
void drawArrow(QPainter& painter, QPointF from, QPointF to, double head);

// The wireframe of the whole window as an image, for handouts, with one polygon outlined
// (none when -1).
QImage wireframeImage(const Trace& trace, bool statuses, int highlight);

} // namespace pipestep
