// SPDX-License-Identifier: MIT
#pragma once

#include "labellayout.h"
#include "trace.h"
#include "wireframe.h"

class QPainter;

namespace pipestep {

// How the selected polygon is drawn over a view.
struct SelectionStyle {
    double lineWidth = 1.0;
    bool winding = false;       // the scene view: v1 -> v2 -> v3 and the unit normal too
    bool normalKnown = false;   // from the Cull step on
    bool normalHidden = false;  // a question asks it: "n^ (?, ?, ?)"
    double normalLength = 60.0; // device pixels
};

// The selected polygon's outline, in `space` through `map`; with `winding`, an arrow along
// each edge in the order of its vertices, their names v1, v2, ..., and its unit normal from
// the middle, once known.
void drawSelectedPolygon(QPainter& painter, const Trace& trace, int polygon, WireframeSpace space,
                         const WindowToDevice& map, const SelectionStyle& style,
                         LabelLayout& labels);

} // namespace pipestep
