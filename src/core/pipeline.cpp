// SPDX-License-Identifier: MIT
#include "pipeline.h"

#include "numbertext.h"
#include "positionkey.h"
#include "tracebudget.h"
#include "tracerecord.h"
#include "transforms.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <new>
#include <unordered_map>

namespace pipestep {

namespace {

// Stages 1 and 2: the matrices and the lights in view space.
struct Matrices {
    std::vector<glm::dmat4> operations;
    glm::dmat4 view{1.0};
    glm::dmat4 fit{1.0};
    glm::dmat4 combined{1.0};
    BoundingBox viewBox;
    std::vector<ViewLight> viewLights;
};

// A direction made unit length without its squares overflowing or vanishing: (1e-30, 0, 0) is
// the direction (1, 0, 0).
glm::dvec3 unitDirection(glm::dvec3 d)
{
    const double largest = std::max({std::abs(d.x), std::abs(d.y), std::abs(d.z)});
    if (largest == 0.0)
        return glm::dvec3(0.0);
    return glm::normalize(d / largest);
}

// Fills `screenVertices` with every vertex through M, and `viewVertices`, when given, with
// them before the fit.
Matrices transformStage(const Scene& scene, const Settings& settings, const LightRule& rule,
                        std::vector<glm::dvec3>& screenVertices,
                        std::vector<glm::dvec3>* viewVertices = nullptr)
{
    // Stage 1: model operations in the user's order, then the view rotation.
    Matrices m;
    glm::dmat4 ops(1.0);
    for (const Operation& op : settings.operations) {
        m.operations.push_back(operationMatrix(op));
        ops = m.operations.back() * ops;
    }
    m.view = viewRotation(settings.viewPitchDegrees, settings.viewYawDegrees);
    const glm::dmat4 modelView = m.view * ops;

    // Into the view vertices when they are kept (to show stage 1), else straight into the
    // screen vertices, which the fit then takes from there.
    std::vector<glm::dvec3>& view = viewVertices ? *viewVertices : screenVertices;
    view.resize(scene.vertices.size());
    for (size_t i = 0; i < scene.vertices.size(); ++i) {
        view[i] = transformPoint(modelView, scene.vertices[i]);
        m.viewBox.add(view[i]);
    }

    // Stage 2: fit the bounding box of every vertex to the window. F is one scale and a
    // translation, so it is applied to the view-space vertices directly: M v = F (V Op v).
    m.fit =
        settings.fit ? fitToWindow(m.viewBox, settings.width, settings.height) : glm::dmat4(1.0);
    m.combined = m.fit * modelView;
    const double scale = m.fit[0][0];
    const glm::dvec3 shift(m.fit[3]);
    screenVertices.resize(view.size());
    for (size_t i = 0; i < view.size(); ++i)
        screenVertices[i] = view[i] * scale + shift;

    // Lights turn with the view only: they live in the world, not in the model. A mistaken
    // run leaves them unturned, moves them with the fit, leaves them their file length, or
    // turns them round.
    for (const Light& light : effectiveLights(scene, settings)) {
        const glm::dvec3 file = rule.towardsLight ? light.direction : -light.direction;
        glm::dvec3 d = rule.turnsWithView ? transformDirection(m.view, file) : file;
        if (rule.movesWithFit)
            d += shift;
        if (rule.unitLength)
            d = unitDirection(d);
        m.viewLights.push_back({d, light.intensity});
    }
    return m;
}

// Why the transformed vertices cannot be drawn, if they cannot: one lands past what the
// arithmetic holds (the box of them all says, through F, which is a scale and a shift).
std::string vertexRangeProblem(const Matrices& m)
{
    if (m.viewBox.empty())
        return {};
    const double scale = m.fit[0][0];
    const glm::dvec3 shift(m.fit[3]);
    const glm::dvec3 corners[] = {m.viewBox.min * scale + shift, m.viewBox.max * scale + shift};
    double farthest = 0.0;
    for (const glm::dvec3& c : corners)
        for (int i = 0; i < 3; ++i)
            farthest = std::isfinite(c[i]) ? std::max(farthest, std::abs(c[i]))
                                           : std::numeric_limits<double>::infinity();
    if (farthest <= maxScreenCoordinate)
        return {};
    return "the transforms take a vertex to " + significantText(farthest, 3) + ", beyond the " +
           significantText(maxScreenCoordinate, 3) +
           " the pipeline's arithmetic holds: use smaller operations or turn the fit on";
}

// Vertex normals for smooth shading: the normalised average of the unit face normals of every
// non-degenerate polygon that has a vertex at that model position.
void computeVertexNormals(const Scene& scene, const std::vector<glm::dvec3>& screenVertices,
                          std::vector<glm::dvec3>& vertexNormals, bool rawNormals)
{
    // One group per distinct position: OBJ files repeat a position along texture seams.
    std::unordered_map<PositionKey, uint32_t, PositionHash> groupOf;
    groupOf.reserve(scene.vertices.size());
    std::vector<uint32_t> group(scene.vertices.size());
    for (size_t v = 0; v < scene.vertices.size(); ++v)
        group[v] = groupOf
                       .try_emplace(PositionKey::of(scene.vertices[v]),
                                    static_cast<uint32_t>(groupOf.size()))
                       .first->second;
    std::vector<glm::dvec3> sums(groupOf.size(), glm::dvec3(0.0));
    std::vector<glm::dvec3> fallback(scene.vertices.size(), glm::dvec3(0.0, 0.0, -1.0));
    for (size_t p = 0; p < scene.polygons.size(); ++p) {
        const int index = static_cast<int>(p);
        const PolygonCorners corners = cornersOf(scene, screenVertices, scene.polygons[p]);
        const glm::dvec3 n = lectureNormal(corners).n;
        if (isDegenerate(corners) || n == glm::dvec3(0.0))
            continue;
        // (normal-not-normalised adds the cross products as they are, and keeps the sum.)
        const glm::dvec3 unit = rawNormals ? n : glm::normalize(n);
        for (uint32_t k = 0; k < scene.polygons[p].vertexCount; ++k) {
            const uint32_t v = scene.vertexIndex(index, static_cast<int>(k));
            sums[group[v]] += unit;
            fallback[v] = unit;
        }
    }
    vertexNormals.resize(scene.vertices.size());
    for (size_t v = 0; v < scene.vertices.size(); ++v) {
        const double length = glm::length(sums[group[v]]);
        // Opposite faces can cancel out; a face's own normal is the honest fallback.
        vertexNormals[v] =
            length > 1e-9 ? (rawNormals ? sums[group[v]] : sums[group[v]] / length) : fallback[v];
    }
}

struct Scratch {
    std::vector<EdgeRow>& rows;
    std::vector<double>& cosines;
    std::vector<double>& reflections; // r_k . v, for shiny surfaces
};

// Stage 3 for one polygon: n, and what it decides.
PolygonRecord cull(PolygonCorners screen, int width, int height, const FacingTest& facing)
{
    PolygonRecord record;
    int from = 0;
    record.status = classifyPolygon(screen, width, height, record.normal, facing, &from);
    record.normalFrom = static_cast<uint16_t>(from);
    return record;
}

// Stages 3 to 4c for every polygon, in file order.
template <class Recorder>
void polygonStages(const Scene& scene, const Settings& settings, const RunRules& rules,
                   const Matrices& m, const std::vector<glm::dvec3>& screenVertices,
                   const glm::dvec3* cornerAttributes, Scratch scratch, FrameBuffer& buffers,
                   std::vector<glm::dvec3>* polygonColours, Recorder& recorder,
                   RunControl* control = nullptr)
{
    const int width = settings.width, height = settings.height;
    scratch.cosines.resize(m.viewLights.size());
    scratch.reflections.resize(m.viewLights.size());
    for (size_t p = 0; p < scene.polygons.size(); ++p) {
        if (control && p % 1024 == 0) {
            control->polygonsDone = static_cast<int>(p);
            if (control->cancelled)
                return;
        }
        const Polygon& polygon = scene.polygons[p];
        const PolygonCorners screen = cornersOf(scene, screenVertices, polygon);

        // Stage 3: remove what cannot be seen.
        PolygonRecord record = cull(screen, width, height, rules.facing);
        std::fill(scratch.cosines.begin(), scratch.cosines.end(), 0.0);
        std::fill(scratch.reflections.begin(), scratch.reflections.end(), 0.0);
        if (record.status != PolygonStatus::Visible) {
            recorder.polygon(static_cast<int>(p), record, scratch.cosines.data(),
                             scratch.reflections.data());
            recorder.polygonDone(static_cast<int>(p), buffers);
            continue;
        }

        // Stage 4a: flat shading, Lambert's with Phong's highlight on shiny surfaces.
        record.colour = illumination(record.shadingNormal(rules.shade), m.viewLights,
                                     settings.ambient, polygon.reflectance, settings.specular,
                                     scratch.cosines, scratch.reflections, rules.shade);
        if (polygonColours)
            (*polygonColours)[p] = record.colour;

        // Stage 4b: the edge list.
        edgeList(screen, height, scratch.rows,
                 cornerAttributes ? cornerAttributes + polygon.firstIndex : nullptr,
                 rules.edgeList);
        if (!scratch.rows.empty()) {
            record.firstRow = scratch.rows.front().y;
            record.rowCount = static_cast<int>(scratch.rows.size());
        }

        // Stage 4c: the z-buffer.
        if (!recorder.room(scratch.rows, width))
            return;
        const int index = static_cast<int>(p);
        switch (settings.shading) {
        case Shading::Flat:
            record.pixelsDrawn =
                zBuffer<Shading::Flat>(index, scratch.rows, m.viewLights, settings.ambient,
                                       polygon.reflectance, buffers, recorder);
            break;
        case Shading::Gouraud:
            record.pixelsDrawn =
                zBuffer<Shading::Gouraud>(index, scratch.rows, m.viewLights, settings.ambient,
                                          polygon.reflectance, buffers, recorder);
            break;
        case Shading::Phong:
            record.pixelsDrawn = zBuffer<Shading::Phong>(
                index, scratch.rows, m.viewLights, settings.ambient, polygon.reflectance, buffers,
                recorder, settings.specular, rules.shade);
            break;
        }
        recorder.polygon(index, record, scratch.cosines.data(), scratch.reflections.data());
        recorder.polygonDone(index, buffers);
    }
}

// What smooth shading interpolates at each polygon corner (Scene::indices order): Gouraud the
// colour there (with the highlight on shiny surfaces), Phong the vertex normal itself.
void cornerAttributes(const Scene& scene, const Settings& settings, const RunRules& rules,
                      const Matrices& m, const std::vector<glm::dvec3>& vertexNormals,
                      std::vector<glm::dvec3>& out)
{
    out.resize(scene.indices.size());
    for (const Polygon& polygon : scene.polygons)
        for (uint32_t k = 0; k < polygon.vertexCount; ++k) {
            const uint32_t corner = polygon.firstIndex + k;
            const glm::dvec3& normal = vertexNormals[scene.indices[corner]];
            out[corner] =
                settings.shading == Shading::Phong
                    ? normal
                    : illumination(normal, m.viewLights, settings.ambient, polygon.reflectance,
                                   settings.specular, {}, {}, rules.shade);
        }
}

RunOutcome refused(std::string why)
{
    return {RunStatus::Refused, std::move(why)};
}

} // namespace

const std::vector<Light>& effectiveLights(const Scene& scene, const Settings& settings)
{
    return settings.lights ? *settings.lights : scene.lights;
}

namespace {

// Stages 1 and 2 into the trace: the matrices, the boxes and the lights.
void recordMatrices(Trace& trace, const Matrices& m, const Scene& scene, const Settings& settings)
{
    trace.operationMatrices = m.operations;
    trace.view = m.view;
    trace.fit = m.fit;
    trace.combined = m.combined;
    trace.viewBox = m.viewBox;
    trace.lights = effectiveLights(scene, settings);
    trace.viewLights = m.viewLights;
    // F scales by a positive s and shifts, so it keeps the order of coordinates: the screen box
    // is the view box through F, exactly as each vertex went.
    const double scale = m.fit[0][0];
    const glm::dvec3 shift(m.fit[3]);
    trace.screenBox = BoundingBox();
    if (!m.viewBox.empty())
        trace.screenBox = {m.viewBox.min * scale + shift, m.viewBox.max * scale + shift};
}

// The per-polygon arrays sized for this run. Every polygon's record, cosines and offset are
// written as it is reached, so they need the right size only, not clearing: a reused Trace does
// not write them twice. The last run's checkpoints are given to `spare` to be written over,
// when the window has kept its size.
void prepareTrace(Trace& trace, const Settings& settings, const Matrices& m, size_t n,
                  std::vector<FrameBuffer>& spare)
{
    const bool smooth = settings.shading != Shading::Flat;
    const RunRules& rules = trace.rules;
    trace.cosines.resize(n * m.viewLights.size());
    if (settings.specular.on())
        trace.reflections.resize(n * m.viewLights.size());
    else
        trace.reflections.clear();
    trace.log.clear(n, settings.width, smooth, settings.height, rules.zBuffer.rowsFromBottom);
    const size_t pixels = static_cast<size_t>(settings.width) * settings.height;
    for (Checkpoint& checkpoint : trace.checkpoints)
        if (checkpoint.buffers.pixelCount() == pixels &&
            checkpoint.buffers.colour.empty() != smooth)
            spare.push_back(std::move(checkpoint.buffers));
    trace.checkpoints.clear();
    trace.statusCounts = {};
    trace.visiblePolygons.clear();
    trace.visibleFirstStep.clear();
    trace.stepCount = 4;
    trace.finalBuffers.reset(settings.width, settings.height, smooth, rules.zBuffer);
    trace.polygons.resize(n);
}

} // namespace

RunOutcome run(std::shared_ptr<const Scene> scenePtr, const Settings& settings, Trace& trace,
               RunControl* control, const RunLimits& limits)
{
    if (const auto problem = validate(settings))
        return refused(problem->field + ": " + problem->what);
    const Scene& scene = *scenePtr;
    trace.scene = scenePtr;
    trace.settings = settings;
    trace.rules = runRules(settings.mistakes, settings.convention);
    const RunRules& rules = trace.rules;
    Matrices m =
        transformStage(scene, settings, rules.light, trace.screenVertices, &trace.viewVertices);
    if (std::string problem = vertexRangeProblem(m); !problem.empty())
        return refused(problem);
    recordMatrices(trace, m, scene, settings);

    std::vector<EdgeRow> rows;
    std::vector<double> cosines, reflections;
    const TraceBudget budget =
        traceBudget(scene, settings, rules, trace.screenVertices, limits, rows);
    if (!budget.refusal.empty())
        return refused(budget.refusal);
    try {
        std::vector<glm::dvec3> attributes;
        trace.vertexNormals.clear();
        trace.cornerColours.clear();
        if (settings.shading != Shading::Flat) {
            computeVertexNormals(scene, trace.screenVertices, trace.vertexNormals,
                                 !rules.shade.unitNormal);
            cornerAttributes(scene, settings, rules, m, trace.vertexNormals, attributes);
            if (settings.shading == Shading::Gouraud)
                trace.cornerColours = attributes;
        }
        std::vector<FrameBuffer> spare;
        prepareTrace(trace, settings, m, scene.polygons.size(), spare);
        // Replaying four windows' worth from the checkpoint before costs a few milliseconds
        // at 1080p; taking copies more often would cost the run more than the replays save.
        const size_t pixels = static_cast<size_t>(settings.width) * settings.height;
        const bool smooth = settings.shading != Shading::Flat;
        TraceRecord recorder{trace, std::move(spare), budget.logAllowed,
                             pixels * bufferBytesPerPixel(smooth),
                             std::max<uint64_t>(Trace::kCheckpointWindows * pixels, 1)};
        // A scene expected to cover the window more than twice over has its owners counted
        // at the end (see PixelLog); the boxes' area is up to twice the polygons'.
        recorder.ownersCountedAtEnd = budget.estimate.writes > 4 * pixels;
        polygonStages(scene, settings, rules, m, trace.screenVertices,
                      attributes.empty() ? nullptr : attributes.data(),
                      Scratch{rows, cosines, reflections}, trace.finalBuffers, nullptr, recorder,
                      control);
        if (recorder.over)
            return refused(
                traceTooLarge(scene, settings, rules, trace.screenVertices, limits, rows));
        recorder.finish(trace.finalBuffers);
    } catch (const std::bad_alloc&) {
        return refused("there is not enough memory for the trace of this run (" +
                       byteText(budget.estimatedBytes) + "): try a smaller window");
    }
    if (control && control->cancelled)
        return {RunStatus::Cancelled, {}};

    // Stage 5: the image is the z-buffer, each polygon's pixels counted as they changed hands.
    trace.stepCount += 1;
    return {};
}

std::shared_ptr<const Trace> run(std::shared_ptr<const Scene> scene, const Settings& settings,
                                 RunOutcome& outcome, RunControl* control, const RunLimits& limits)
{
    auto trace = std::make_shared<Trace>();
    outcome = run(std::move(scene), settings, *trace, control, limits);
    if (!outcome.done())
        return nullptr;
    return trace;
}

std::shared_ptr<const Trace> run(std::shared_ptr<const Scene> scene, const Settings& settings)
{
    auto trace = std::make_shared<Trace>();
    if (!run(std::move(scene), settings, *trace).done())
        return nullptr;
    return trace;
}

bool render(const Scene& scene, const Settings& settings, Frame& frame)
{
    if (validate(settings))
        return false;
    const RunRules rules = runRules(settings.mistakes, settings.convention);
    const Matrices m = transformStage(scene, settings, rules.light, frame.screenVertices);
    if (!vertexRangeProblem(m).empty())
        return false;
    const bool smooth = settings.shading != Shading::Flat;
    if (smooth) {
        std::vector<glm::dvec3> normals;
        computeVertexNormals(scene, frame.screenVertices, normals, !rules.shade.unitNormal);
        cornerAttributes(scene, settings, rules, m, normals, frame.vertexAttributes);
    }
    frame.polygonColours.assign(scene.polygons.size(), glm::dvec3(0.0));
    frame.buffers.reset(settings.width, settings.height, smooth, rules.zBuffer);
    NoRecord recorder;
    recorder.rule = rules.span;
    polygonStages(scene, settings, rules, m, frame.screenVertices,
                  smooth ? frame.vertexAttributes.data() : nullptr,
                  Scratch{frame.rows, frame.cosines, frame.reflections}, frame.buffers,
                  &frame.polygonColours, recorder);
    return true;
}

} // namespace pipestep
