// SPDX-License-Identifier: MIT
#pragma once

#include "labellayout.h"
#include "step.h"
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
    QPointF operator()(glm::dvec3 p) const { return (*this)(QPointF(p.x, p.y)); }
};

// Which positions the polygons are drawn at: as the file gives them (stage 0), after the
// model operations and the view rotation (stage 1), or on the screen (stage 2 on).
enum class WireframeSpace { Model, View, Screen };
WireframeSpace wireframeSpace(Stage stage);
const std::vector<glm::dvec3>& wireframePositions(const Trace& trace, WireframeSpace space);

// The x, y extent of the polygons in that space together with the window 0..W, 0..H, so a view
// can show where the scene is against the window.
QRectF wireframeBounds(const Trace& trace, WireframeSpace space);

struct WireframeStyle {
    WireframeSpace space = WireframeSpace::Screen;
    bool statuses = true; // mark culled, degenerate and clipped polygons (from stage 3 on)
    bool normals = true;  // each unit normal as an arrow from the polygon's middle
    bool paper = false;   // dark lines on white, for print
    double lineWidth = 1.0;
    QRectF seen; // the part in sight (in the space's coordinates)
    QColor background{64, 64, 64};
    std::vector<int> hiddenLights; // lights (from 0) whose numbers a question asks: "?"
    // Before the fit the window's frame, dotted, where the pipeline will draw. A page leaves it
    // out: there the model's own coordinates are the picture.
    bool windowFrame = true;
    // The legend in a strip of its own under the drawing, which the caller leaves free (see
    // legendStripHeight), with each light's direction in it: on paper nothing drawn crosses its
    // words. Otherwise in the corner of the view with fewest polygons under it.
    bool legendBelow = false;
    // Polygons filled with their flat colour under the outlines (a page from the Shade step on).
    std::vector<int> filled;
};

// The transformed polygons as the scene view draws them: outlines (culled dashed), normals,
// and the lights as arrows from the middle of the window. Returns false, drawing no polygon,
// when more than `limit` are in sight. Its labels go into `labels`, for the caller to place
// its own clear of them; without one they are kept inside the painter's viewport.
bool drawWireframe(QPainter& painter, const Trace& trace, const WindowToDevice& map,
                   const WireframeStyle& style, int limit = 20000, LabelLayout* labels = nullptr);

// The backing of labels drawn on a wireframe of that style.
QColor labelBacking(const WireframeStyle& style);

// An arrow from `from` to `to` with a filled head of `head` device pixels.
void drawArrow(QPainter& painter, QPointF from, QPointF to, double head);

// A direction as a picture labels it, to two decimals: "(0.58, -0.58, 0.58)".
QString vectorText(glm::dvec3 v);

// What a drawing leaves out because a question on the same page asks it.
struct WireframeHidden {
    std::vector<int> lights;  // lights (from 0) whose directions after V are asked
    bool statuses = false;    // polygons of a status are counted: all drawn alike
    std::vector<int> colours; // polygons whose colour (or cosine) is asked: not filled
    bool anyColour = false;   // a pixel's colour is asked: no polygon filled
};

// How large a picture for print is: its longer side, its lines' width and its text's height
// in the picture's pixels (0: the painter's own font).
struct PrintSize {
    int longSide = 400;
    double lineWidth = 1.0;
    int fontPixels = 0;
};

// The wireframe at a step as an image, for handouts, on paper colours, with one polygon
// outlined (none when -1) and, from its shade step on, filled with its colour; the labels
// keep clear of it.
QImage wireframeImage(const Trace& trace, const Step& step, int highlight,
                      const WireframeHidden& hidden = {}, const PrintSize& size = {});

} // namespace pipestep
