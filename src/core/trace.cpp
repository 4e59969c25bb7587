// SPDX-License-Identifier: MIT
#include "trace.h"

#include "numbertext.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace pipestep {

std::vector<glm::dvec3> Trace::polygonScreenVertices(int polygon) const
{
    std::vector<glm::dvec3> corners(polygonVertexCount(polygon));
    for (size_t k = 0; k < corners.size(); ++k)
        corners[k] = screenVertex(polygon, static_cast<int>(k));
    return corners;
}

namespace {
template <class V>
uint64_t held(const V& v)
{
    return v.capacity() * sizeof(typename V::value_type);
}

uint64_t held(const FrameBuffer& b)
{
    return held(b.depth) + held(b.owner) + held(b.colour);
}
} // namespace

uint64_t Trace::bytes() const
{
    uint64_t copies = held(finalBuffers);
    for (const Checkpoint& checkpoint : checkpoints)
        copies += held(checkpoint.buffers);
    return log.bytes() + copies + held(polygons) + held(cosines) + held(reflections) +
           held(viewVertices) + held(screenVertices) + held(vertexNormals) + held(cornerColours) +
           held(visiblePolygons) + held(visibleFirstStep) + held(operationMatrices);
}

glm::dvec3 Trace::pixelColour(const FrameBuffer& buffers, size_t pixel) const
{
    const int32_t owner = buffers.owner[pixel];
    if (owner < 0)
        return glm::dvec3(backgroundGrey);
    if (!buffers.colour.empty())
        return glm::dvec3(buffers.colour[pixel]);
    return polygons[owner].colour;
}

std::string Trace::imageSummary(const FrameBuffer& buffers) const
{
    std::vector<bool> seen(polygons.size(), false);
    long long drawn = 0;
    for (const int32_t owner : buffers.owner)
        if (owner >= 0) {
            ++drawn;
            seen[static_cast<size_t>(owner)] = true;
        }
    const auto visible = std::count(seen.begin(), seen.end(), true);
    return std::to_string(drawn) + " of " + std::to_string(buffers.pixelCount()) +
           " pixels drawn; " + std::to_string(visible) + " polygons can be seen in it";
}

std::string Trace::statusReason(int polygon) const
{
    const PolygonRecord& record = polygons[polygon];
    const std::vector<glm::dvec3> v = polygonScreenVertices(polygon);
    switch (record.status) {
    // The lecture's n, not the unit normal: the number a student gets by hand.
    case PolygonStatus::Visible:
    case PolygonStatus::Culled: {
        const FacingTest& test = rules.facing;
        const bool culled = record.status == PolygonStatus::Culled;
        std::string reason = culled ? "culled" : "visible";
        if (test.mistake)
            reason += std::string(" (") + test.mistake + " mistake)";
        reason += std::string(": n.") + "xyz"[test.component] + " = " +
                  significantText(record.normal[test.component], 6);
        if (test.sign == 0)
            return reason + ", not tested";
        return reason + (test.sign > 0 ? (culled ? " > 0" : " <= 0") : (culled ? " < 0" : " >= 0"));
    }
    case PolygonStatus::Degenerate: {
        if (v.size() == 3)
            return "degenerate: |n| = " + significantText(glm::length(record.normal)) +
                   " <= 1e-6 |v2 - v1| |v3 - v2| = " +
                   significantText(degenerateTolerance * glm::length(v[1] - v[0]) *
                                   glm::length(v[2] - v[1]));
        std::vector<uint32_t> order(v.size());
        for (size_t i = 0; i < order.size(); ++i)
            order[i] = static_cast<uint32_t>(i);
        const PolygonCorners corners{v.data(), order.data(), static_cast<int>(v.size())};
        int exponent = 0;
        const double area =
            std::ldexp(glm::length(newellNormalScaled(corners, exponent)), exponent * 2);
        const double bound =
            std::ldexp(degenerateTolerance * areaScale(corners, exponent), exponent * 2);
        return "degenerate: twice its area (Newell's |N|) = " + significantText(area) +
               " <= 1e-6 times its two longest edges = " + significantText(bound);
    }
    case PolygonStatus::Clipped: {
        BoundingBox box;
        for (const glm::dvec3& corner : v)
            box.add(corner);
        return "clipped: x " + significantText(box.min.x, 4) + " to " +
               significantText(box.max.x, 4) + ", y " + significantText(box.min.y, 4) + " to " +
               significantText(box.max.y, 4) + ", wholly outside the " + std::to_string(width()) +
               "x" + std::to_string(height()) + " window";
    }
    }
    return {};
}

} // namespace pipestep
