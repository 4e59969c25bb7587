// SPDX-License-Identifier: MIT
#include "quantity.h"

#include "explanation.h"
#include "explanationparts.h"

#include <glm/geometric.hpp>

#include <limits>

namespace pipestep {

using explain::vector4;

namespace {

std::vector<double> values(glm::dvec3 v)
{
    return {v.x, v.y, v.z};
}

QuantityValue failed(std::string why)
{
    QuantityValue q;
    q.error = std::move(why);
    return q;
}

QuantityValue vertexValue(const Quantity& q, const Cursor& cursor)
{
    const Trace& t = cursor.trace();
    const int p = q.polygon;
    QuantityValue r;
    if (q.vertex < 1 || q.vertex > t.polygonVertexCount(p))
        return failed(std::string("polygon ") + std::to_string(p) + " has no vertex " +
                      std::to_string(q.vertex));
    const glm::dvec3 model = t.scene->vertex(p, q.vertex - 1);
    const glm::dvec3 screen = t.screenVertex(p, q.vertex - 1);
    if (q.kind == QuantityKind::ModelVertex) {
        r.values = values(model);
        r.worked = std::string("v") + std::to_string(q.vertex) + std::string(" of polygon ") +
                   std::to_string(p) + std::string(" in the scene file: ") + vector4(model);
        return r;
    }
    r.values = values(screen);
    r.worked = explanationText(vertexExplanation(t, p, q.vertex - 1));
    return r;
}

QuantityValue combinedEntryValue(const Quantity& q, const Cursor& cursor)
{
    const Trace& t = cursor.trace();
    QuantityValue r;
    if (q.row < 1 || q.row > 4 || q.column < 1 || q.column > 4)
        return failed("row and column are 1 to 4");
    const double v = mathsEntry(t.combined, q.row - 1, q.column - 1);
    r.values = {v};
    // The factors, so the product can be worked: row r of the left one, column c of the rest.
    r.worked = explanationText(transformExplanation(t)) + explanationText(fitExplanation(t)) +
               "M row " + std::to_string(q.row) + ", column " + std::to_string(q.column) + ": " +
               explain::n4(v);
    return r;
}

QuantityValue fitScaleValue(const Quantity&, const Cursor& cursor)
{
    const Trace& t = cursor.trace();
    QuantityValue r;
    r.values = {t.fit[0][0]};
    r.worked = explanationText(fitScaleExplanation(t));
    return r;
}

QuantityValue viewLightValue(const Quantity& q, const Cursor& cursor)
{
    const Trace& t = cursor.trace();
    QuantityValue r;
    if (q.light < 1 || q.light > t.lightCount())
        return failed(std::string("there is no light ") + std::to_string(q.light));
    const glm::dvec3 d = t.viewLights[q.light - 1].direction;
    r.values = values(d);
    r.worked = std::string("d = ") + vector4(t.lights[q.light - 1].direction) +
               std::string(" in the world, turned by V and made unit length: ") + vector4(d);
    return r;
}

// The number, among the choices, of the one mistake the run is made with.
QuantityValue mistakeValue(const Quantity& q, const Cursor& cursor)
{
    const Mistakes made = cursor.trace().settings.mistakes;
    for (size_t k = 0; k < q.choices.size(); ++k) {
        const auto m = mistakeNamed(q.choices[k]);
        if (m && made == mistakeBit(*m)) {
            QuantityValue r;
            r.values = {static_cast<double>(k + 1)};
            for (const MistakeInfo& info : mistakeTable())
                if (info.mistake == *m)
                    r.worked = "Choice " + std::to_string(k + 1) + ", " + info.name + ": " +
                               info.wrote + ".";
            return r;
        }
    }
    return failed(made ? "the run is made with " + mistakesText(made) +
                             ", which is not one of the choices alone"
                       : std::string("the run is made with no mistake on purpose"));
}

QuantityValue countValue(const Quantity& q, const Cursor& cursor)
{
    const Trace& t = cursor.trace();
    QuantityValue r;
    for (PolygonStatus s : {PolygonStatus::Visible, PolygonStatus::Culled,
                            PolygonStatus::Degenerate, PolygonStatus::Clipped})
        if (statusName(s) == q.status) {
            r.values = {static_cast<double>(t.statusCount(s))};
            r.worked = std::to_string(t.statusCount(s)) + " of the " +
                       std::to_string(t.polygonCount()) + " polygons are " + q.status;
            return r;
        }
    return failed("status must be visible, culled, degenerate or clipped");
}

QuantityValue pixelValue(const Quantity& q, const Cursor& cursor)
{
    const Trace& t = cursor.trace();
    QuantityValue r;
    if (q.x < 0 || q.y < 0 || q.x >= t.width() || q.y >= t.height())
        return failed(std::string("pixel (") + std::to_string(q.x) + std::string(", ") +
                      std::to_string(q.y) + ") is outside the window");
    const FrameBuffer& b = cursor.buffers();
    const size_t i = static_cast<size_t>(q.y) * t.width() + q.x;
    if (q.kind == QuantityKind::PixelColour)
        r.values = values(t.pixelColour(b, i));
    else
        r.values = {q.kind == QuantityKind::Depth ? static_cast<double>(b.depth[i])
                                                  : static_cast<double>(b.owner[i])};
    r.worked = explanationText(depthTestExplanation(t, b, cursor.pixelHistory(q.x, q.y), q.x, q.y));
    if (q.kind != QuantityKind::PixelColour || b.owner[i] < 0)
        return r;
    // The colour it shows: its owner's under flat shading, its own worked out under smooth.
    if (t.perPixelColour())
        r.worked += explanationText(pixelShadingExplanation(t, b, q.x, q.y));
    else
        r.worked += "Flat shading: the pixel shows its owner's colour.\n" +
                    explanationText(shadingExplanation(t, b.owner[i]));
    return r;
}

QuantityValue normalValue(const Quantity& q, const Cursor& cursor)
{
    const Trace& t = cursor.trace();
    const int p = q.polygon;
    QuantityValue r;
    const PolygonRecord& record = t.polygons[p];
    r.values = q.kind == QuantityKind::Normal ? values(record.normal)
                                              : std::vector<double>{record.normal.z};
    r.worked = explanationText(normalExplanation(t, p));
    return r;
}

QuantityValue unitNormalValue(const Quantity& q, const Cursor& cursor)
{
    const Trace& t = cursor.trace();
    const int p = q.polygon;
    QuantityValue r;
    const PolygonRecord& record = t.polygons[p];
    if (record.status == PolygonStatus::Degenerate)
        return failed(std::string("polygon ") + std::to_string(p) +
                      " is degenerate: it has no normal");
    r.values = values(record.unitNormal());
    r.worked = explanationText(normalExplanation(t, p));
    return r;
}

QuantityValue cosineValue(const Quantity& q, const Cursor& cursor)
{
    const Trace& t = cursor.trace();
    const int p = q.polygon;
    QuantityValue r;
    if (q.light < 1 || q.light > t.lightCount())
        return failed(std::string("there is no light ") + std::to_string(q.light));
    r.values = {t.cosine(p, q.light - 1)};
    r.worked = explanationText(cosineExplanation(t, p, q.light - 1));
    return r;
}

QuantityValue vertexNormalValue(const Quantity& q, const Cursor& cursor)
{
    const Trace& t = cursor.trace();
    const int p = q.polygon;
    if (q.vertex < 1 || q.vertex > t.polygonVertexCount(p))
        return failed(std::string("polygon ") + std::to_string(p) + " has no vertex " +
                      std::to_string(q.vertex));
    if (t.vertexNormals.empty())
        return failed("flat shading has no vertex normals: Gouraud and Phong shading make them");
    QuantityValue r;
    const glm::dvec3 normal = t.vertexNormals[t.scene->vertexIndex(p, q.vertex - 1)];
    r.values = values(normal);
    // The polygons with a vertex at the same place, each of whose unit normals counts once.
    const glm::dvec3 at = t.scene->vertex(p, q.vertex - 1);
    std::string worked = std::string("v") + std::to_string(q.vertex) + " of polygon " +
                         std::to_string(p) + " is at " + vector4(at) + " in the scene file.\n";
    glm::dvec3 sum(0.0);
    for (int other = 0; other < t.polygonCount(); ++other) {
        if (t.polygons[other].status == PolygonStatus::Degenerate)
            continue;
        for (int k = 0; k < t.polygonVertexCount(other); ++k)
            if (t.scene->vertex(other, k) == at) {
                const glm::dvec3 unit = t.polygons[other].unitNormal();
                sum += unit;
                worked += "polygon " + std::to_string(other) +
                          " has a vertex there: n^ = " + vector4(unit) + "\n";
                break;
            }
    }
    worked += "sum of the unit normals = " + vector4(sum) + ", length " +
              explain::n4(glm::length(sum)) + "\nvertex normal = sum / length = " + vector4(normal);
    r.worked = worked;
    return r;
}

QuantityValue reflectionValue(const Quantity& q, const Cursor& cursor)
{
    const Trace& t = cursor.trace();
    const int p = q.polygon;
    QuantityValue r;
    if (q.light < 1 || q.light > t.lightCount())
        return failed(std::string("there is no light ") + std::to_string(q.light));
    if (!t.shiny())
        return failed("the surfaces are matte (ks = 0): no highlight, no r . v is worked out");
    r.values = {t.reflection(p, q.light - 1)};
    r.worked = explanationText(shadingExplanation(t, p));
    return r;
}

QuantityValue colourValue(const Quantity& q, const Cursor& cursor)
{
    const Trace& t = cursor.trace();
    const int p = q.polygon;
    QuantityValue r;
    const PolygonRecord& record = t.polygons[p];
    r.values = values(record.colour);
    r.worked = explanationText(shadingExplanation(t, p));
    return r;
}

QuantityValue rowValue(const Quantity& q, const Cursor& cursor)
{
    const Trace& t = cursor.trace();
    const int p = q.polygon;
    QuantityValue r;
    for (const EdgeRow& row : cursor.edgeList(p)) {
        if (row.y != q.scanline)
            continue;
        // The crossings and the span, as the Edge list panel shows them.
        r.values = q.kind == QuantityKind::EdgeRow
                       ? std::vector<double>{row.xL, row.zL, row.xR, row.zR}
                       : std::vector<double>{static_cast<double>(
                             coveredPixels(row, t.width(), t.rules.span).count())};
        r.worked = explanationText(rowExplanation(t, p, row));
        return r;
    }
    return failed(std::string("polygon ") + std::to_string(p) + " has no scanline " +
                  std::to_string(q.scanline));
}

QuantityValue pixelsValue(const Quantity& q, const Cursor& cursor)
{
    const int p = q.polygon;
    QuantityValue r;
    const uint32_t n =
        q.kind == QuantityKind::PixelsDrawn ? cursor.pixelsDrawnSoFar(p) : cursor.pixelsOwned()[p];
    r.values = {static_cast<double>(n)};
    r.worked = std::string("polygon ") + std::to_string(p) +
               (q.kind == QuantityKind::PixelsDrawn ? " has passed the depth test at "
                                                    : " owns, in the z-buffer at this step, ") +
               std::to_string(n) + " pixels";
    return r;
}

} // namespace

QuantityValue evaluate(const Quantity& q, const Cursor& cursor)
{
    const QuantityInfo& info = quantityInfo(q.kind);
    const Trace& t = cursor.trace();
    if ((info.fields & PolygonField) && (q.polygon < 0 || q.polygon >= t.polygonCount()))
        return failed(std::string("polygon ") + std::to_string(q.polygon) +
                      " does not exist (the scene has " + std::to_string(t.polygonCount()) + ")");
    if (info.drawnOnly && t.polygons[q.polygon].status != PolygonStatus::Visible)
        return failed(std::string("polygon ") + std::to_string(q.polygon) + " is " +
                      statusName(t.polygons[q.polygon].status) +
                      ": only visible polygons reach stage 4");
    QuantityValue value = info.evaluate(q, cursor);
    if (!value.ok() || q.component < 0)
        return value;
    if (q.component >= static_cast<int>(value.values.size()))
        return failed(std::string("'") + quantityInfo(q.kind).name + "' has no component " +
                      "xyzw"[q.component]);
    value.values = {value.values[q.component]};
    value.worked +=
        std::string("\nits ") + "xyzw"[q.component] + " component: " + answerText(value.values);
    return value;
}

const std::vector<QuantityInfo>& quantityTable()
{
    using S = QuantityScope;
    using K = QuantityKind;
    constexpr unsigned polygon = PolygonField;
    // kind, name, fields, parts, panels, later panels, later scope, shows, drawn only, evaluate
    static const std::vector<QuantityInfo> table = {
        {K::ModelVertex, "model-vertex", polygon | VertexField, "x y z", "", "", S::All, 0, false,
         vertexValue},
        {K::ScreenVertex, "screen-vertex", polygon | VertexField, "x y z", "matrix", "matrix",
         S::All, 0, false, vertexValue},
        {K::CombinedEntry, "combined-entry", RowField | ColumnField, "", "matrix", "matrix", S::All,
         0, false, combinedEntryValue},
        {K::FitScale, "fit-scale", 0, "", "matrix pipeline", "matrix pipeline", S::All, 0, false,
         fitScaleValue},
        {K::ViewLight, "view-light", LightField, "x y z", "shading", "shading", S::All,
         ShowsViewLight, false, viewLightValue},
        {K::Normal, "normal", polygon, "x y z", "shading polygons", "shading", S::ThePolygon,
         ShowsLedgerNormal | ShowsViewNormal, false, normalValue},
        {K::NormalZ, "normal-z", polygon, "", "shading polygons", "shading", S::ThePolygon,
         ShowsLedgerNormal | ShowsViewNormal, false, normalValue},
        {K::UnitNormal, "unit-normal", polygon, "x y z", "shading polygons", "shading",
         S::ThePolygon, ShowsLedgerNormal | ShowsViewNormal, false, unitNormalValue},
        {K::Cosine, "cosine", polygon | LightField, "", "shading polygons", "shading",
         S::ThePolygon, ShowsLedgerCosine, true, cosineValue},
        {K::Colour, "colour", polygon, "r g b", "shading polygons", "shading", S::ThePolygon,
         ShowsLedgerColour, true, colourValue},
        {K::Count, "count", StatusField, "", "pipeline polygons", "pipeline polygons", S::All,
         ShowsStatuses, false, countValue},
        {K::EdgeRow, "edge-row", polygon | ScanlineField, "xL zL xR zR", "edge-list", "edge-list",
         S::ThePolygon, 0, true, rowValue},
        {K::PixelsInRow, "pixels-in-row", polygon | ScanlineField, "", "edge-list", "edge-list",
         S::ThePolygon, 0, true, rowValue},
        {K::PixelsDrawn, "pixels-drawn", polygon, "", "pipeline polygons", "", S::All,
         ShowsLedgerDrawn, false, pixelsValue},
        {K::PixelsKept, "pixels-kept", polygon, "", "pipeline polygons", "", S::All,
         ShowsLedgerKept, false, pixelsValue},
        {K::Depth, "depth", XField | YField, "", "pixel", "pixel", S::ThePixel, ShowsPixel, false,
         pixelValue},
        {K::Owner, "owner", XField | YField, "", "pixel", "pixel", S::ThePixel, ShowsPixel, false,
         pixelValue},
        {K::Reflection, "reflection", polygon | LightField, "", "shading polygons", "shading",
         S::ThePolygon, ShowsLedgerCosine, true, reflectionValue},
        // (Its owner's colour is in the Shading panel and the ledger too.)
        {K::PixelColour, "pixel-colour", XField | YField, "r g b", "pixel shading polygons",
         "pixel", S::ThePixel, ShowsPixel, false, pixelValue},
        {K::VertexNormal, "vertex-normal", polygon | VertexField, "x y z", "shading", "shading",
         S::ThePolygon, 0, false, vertexNormalValue},
        // Every panel names a run's mistakes somewhere: only the pictures stay in sight.
        {K::Mistake, "mistake", ChoicesField, "",
         "scene pipeline polygons matrix shading edge-list pixel image-compare",
         "scene pipeline polygons matrix shading edge-list pixel image-compare", S::All,
         ShowsMistakes, false, mistakeValue},
    };
    return table;
}

const QuantityInfo& quantityInfo(QuantityKind kind)
{
    return quantityTable()[static_cast<size_t>(kind)];
}

const QuantityInfo* quantityNamed(std::string_view name)
{
    for (const QuantityInfo& info : quantityTable())
        if (name == info.name)
            return &info;
    return nullptr;
}

const std::vector<QuantityFieldInfo>& quantityFieldTable()
{
    // In the order a message lists what a quantity needs.
    static const std::vector<QuantityFieldInfo> table = {
        {PolygonField, "polygon", &Quantity::polygon},
        {VertexField, "vertex", &Quantity::vertex},
        {LightField, "light", &Quantity::light},
        {RowField, "row", &Quantity::row},
        {ColumnField, "column", &Quantity::column},
        {StatusField, "status", nullptr},
        {ChoicesField, "choices", nullptr},
        {ScanlineField, "scanline", &Quantity::scanline},
        {XField, "x", &Quantity::x},
        {YField, "y", &Quantity::y},
    };
    return table;
}

std::vector<std::string> fieldNames(unsigned fields)
{
    std::vector<std::string> out;
    for (const QuantityFieldInfo& field : quantityFieldTable())
        if (fields & field.bit)
            out.push_back(field.name);
    return out;
}

int* quantityFieldMember(Quantity& quantity, std::string_view name)
{
    for (const QuantityFieldInfo& field : quantityFieldTable())
        if (name == field.name && field.member)
            return &(quantity.*field.member);
    return nullptr;
}

} // namespace pipestep
