// SPDX-License-Identifier: MIT
#pragma once

// What a wireframe's lines mean: the pens of the polygons' statuses and the lights, and the
// legend that names them (wireframe.cpp draws with them).

#include "wireframe.h"

#include <QFont>
#include <QPen>
#include <QPointF>
#include <QString>

#include <glm/vec3.hpp>

#include <cstddef>
#include <vector>

namespace pipestep {

// The pen of a polygon's outline and of a light's arrow in a style.
QPen outlinePen(PolygonStatus status, const WireframeStyle& style);
QPen lightPen(const WireframeStyle& style);

// Light k's direction as the drawing shows it, and its words: "light 1 (0.19, 0.33, -0.93)",
// or "(?, ?, ?)" where a question asks it.
glm::dvec3 shownLight(const Trace& trace, const WireframeStyle& style, int k);
QString lightText(const Trace& trace, const WireframeStyle& style, int k);

// Whether the unit normals are drawn with `inView` polygons in sight.
bool drawsNormals(const WireframeStyle& style, size_t inView);

// The legend, kept clear of `corners` (the polygons' on the device) or in its strip below, its
// box reserved in `labels`.
void drawLegend(QPainter& painter, const Trace& trace, const WireframeStyle& style, bool normals,
                const std::vector<QPointF>& corners, LabelLayout& labels);
// The height of the strip a legend below the drawing takes, in `font`.
double legendStripHeight(const Trace& trace, const WireframeStyle& style, bool normals,
                         const QFont& font);

} // namespace pipestep
