// SPDX-License-Identifier: MIT
// A quantity in words: its label as a prompt or a table names it, and its parts' names.
#include "quantity.h"

#include <algorithm>

namespace pipestep {

std::string quantityLabel(const Quantity& q)
{
    using K = QuantityKind;
    using std::to_string;
    const std::string polygon = "polygon " + to_string(q.polygon);
    const std::string light = "light " + to_string(q.light);
    const std::string pixel = "pixel (" + to_string(q.x) + ", " + to_string(q.y) + ")";
    std::string label;
    switch (q.kind) {
    case K::ModelVertex:
        label = "v" + to_string(q.vertex) + " of " + polygon + " in the scene file";
        break;
    case K::ScreenVertex:
        label = "v" + to_string(q.vertex) + " of " + polygon + " on the screen (M v)";
        break;
    case K::CombinedEntry:
        label = "M, row " + to_string(q.row) + ", column " + to_string(q.column);
        break;
    case K::FitScale:
        label = "the fit's scale s";
        break;
    case K::ViewLight:
        label = light + " after V";
        break;
    case K::Normal:
        label = "n of " + polygon;
        break;
    case K::NormalZ:
        label = "n.z of " + polygon;
        break;
    case K::UnitNormal:
        label = "n^ of " + polygon;
        break;
    case K::Cosine:
        label = "cos of " + polygon + " and " + light;
        break;
    case K::Colour:
        label = "the colour of " + polygon + " (r, g, b)";
        break;
    case K::Count:
        label = "the number of " + q.status + " polygons";
        break;
    case K::EdgeRow:
        label = "row " + to_string(q.scanline) + " of " + polygon + "'s edge list (xL, zL, xR, zR)";
        break;
    case K::PixelsInRow:
        label = "the pixels " + polygon + " covers on row " + to_string(q.scanline);
        break;
    case K::PixelsDrawn:
        label = "the pixels " + polygon + " has written";
        break;
    case K::PixelsKept:
        label = "the pixels of " + polygon + " in the image";
        break;
    case K::Depth:
        label = "the depth at " + pixel;
        break;
    case K::Owner:
        label = "the polygon at " + pixel;
        break;
    case K::Reflection:
        label = "r . v of " + polygon + " and " + light;
        break;
    case K::PixelColour:
        label = "the colour of " + pixel + " (r, g, b)";
        break;
    case K::VertexNormal:
        label = "the vertex normal at v" + to_string(q.vertex) + " of " + polygon;
        break;
    case K::Mistake:
        label = "the mistake the run is made with, by its number among the choices";
        break;
    }
    if (q.component >= 0)
        label += std::string(", its ") + "xyz"[q.component];
    return label;
}

std::vector<std::string> partNames(const Quantity& quantity, size_t count)
{
    std::vector<std::string> names;
    const std::string parts = quantityInfo(quantity.kind).parts;
    for (size_t at = 0; at < parts.size();) {
        const size_t space = std::min(parts.find(' ', at), parts.size());
        names.push_back(parts.substr(at, space - at));
        at = space + 1;
    }
    if (names.size() != count)
        names.clear(); // one part of a vector, or a quantity of plain numbers
    for (size_t i = names.size(); i < count; ++i)
        names.push_back("part " + std::to_string(i + 1));
    return names;
}

} // namespace pipestep
