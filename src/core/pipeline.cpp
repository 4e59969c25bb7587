#include "pipeline.h"

#include "transforms.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cstring>
#include <limits>
#include <unordered_map>

namespace pipestep {

namespace {

// Stages 1 and 2: the matrices and the lights in view space.
struct Matrices {
    std::vector<glm::mat4> operations;
    glm::mat4 view{1.0f};
    glm::mat4 fit{1.0f};
    glm::mat4 combined{1.0f};
    BoundingBox viewBox;
    std::vector<ViewLight> viewLights;
};

// Fills `screenVertices` with every vertex through M.
Matrices transformStage(const Scene& scene, const Settings& settings,
                        std::vector<glm::vec3>& screenVertices)
{
    // Stage 1: model operations in the user's order, then the view rotation.
    Matrices m;
    glm::mat4 ops(1.0f);
    for (const Operation& op : settings.operations) {
        m.operations.push_back(operationMatrix(op));
        ops = m.operations.back() * ops;
    }
    m.view = viewRotation(settings.viewPitchDegrees, settings.viewYawDegrees);
    const glm::mat4 modelView = m.view * ops;

    // Lights turn with the view only: they live in the world, not in the model.
    for (const Light& light : effectiveLights(scene, settings)) {
        const glm::vec3 d = transformDirection(m.view, light.direction);
        const float length = glm::length(d);
        m.viewLights.push_back({length > 0.0f ? d / length : glm::vec3(0.0f), light.intensity});
    }

    screenVertices.resize(scene.vertices.size());
    for (size_t i = 0; i < scene.vertices.size(); ++i) {
        screenVertices[i] = transformPoint(modelView, scene.vertices[i]);
        m.viewBox.add(screenVertices[i]);
    }

    // Stage 2: fit the bounding box of every vertex to the window. F is one scale and a
    // translation, so it is applied to the view-space vertices directly: M v = F (V Op v).
    m.fit =
        settings.fit ? fitToWindow(m.viewBox, settings.width, settings.height) : glm::mat4(1.0f);
    m.combined = m.fit * modelView;
    const float scale = m.fit[0][0];
    const glm::vec3 shift(m.fit[3]);
    for (glm::vec3& v : screenVertices)
        v = v * scale + shift;
    return m;
}

struct PositionKey {
    uint32_t x, y, z;
    bool operator==(const PositionKey&) const = default;
};

struct PositionHash {
    size_t operator()(const PositionKey& k) const
    {
        return (static_cast<size_t>(k.x) * 73856093u) ^ (static_cast<size_t>(k.y) * 19349663u) ^
               (static_cast<size_t>(k.z) * 83492791u);
    }
};

PositionKey keyOf(glm::vec3 p)
{
    p += glm::vec3(0.0f); // -0 and +0 are one position
    PositionKey k;
    std::memcpy(&k.x, &p.x, 4);
    std::memcpy(&k.y, &p.y, 4);
    std::memcpy(&k.z, &p.z, 4);
    return k;
}

// Vertex normals for smooth shading: the normalised average of the unit face normals of every
// non-degenerate polygon that has a vertex at that model position.
void computeVertexNormals(const Scene& scene, const std::vector<glm::vec3>& screenVertices,
                          std::vector<glm::vec3>& vertexNormals)
{
    std::unordered_map<PositionKey, glm::vec3, PositionHash> sums;
    sums.reserve(scene.vertices.size());
    std::vector<glm::vec3> faceNormals(scene.polygons.size(), glm::vec3(0.0f));
    for (size_t p = 0; p < scene.polygons.size(); ++p) {
        const Polygon& polygon = scene.polygons[p];
        const glm::vec3* v = &screenVertices[polygon.firstVertex];
        const glm::vec3 n = polygonNormal(v[0], v[1], v[2]);
        if (isDegenerate(n, v[0], v[1], v[2]))
            continue;
        faceNormals[p] = glm::normalize(n);
        for (uint32_t k = 0; k < polygon.vertexCount; ++k)
            sums[keyOf(scene.vertices[polygon.firstVertex + k])] += faceNormals[p];
    }
    vertexNormals.resize(scene.vertices.size());
    for (size_t p = 0; p < scene.polygons.size(); ++p) {
        const Polygon& polygon = scene.polygons[p];
        for (uint32_t k = 0; k < polygon.vertexCount; ++k) {
            const size_t slot = polygon.firstVertex + k;
            const glm::vec3 sum = sums[keyOf(scene.vertices[slot])];
            const float length = glm::length(sum);
            // Opposite faces can cancel out; the face's own normal is the honest fallback.
            vertexNormals[slot] = length > 1e-6f ? sum / length : faceNormals[p];
        }
    }
}

// Stage 4c for one polygon: every pixel centre inside a row's span, z linear between zL and
// zR, written iff nearer than what the z-buffer holds.
template <Shading S, class Recorder>
uint32_t zBuffer(int polygon, const std::vector<EdgeRow>& rows, glm::vec3 flatColour,
                 const std::vector<ViewLight>& lights, glm::vec3 ambient, glm::vec3 reflectance,
                 FrameBuffer& buffers, Recorder& recorder)
{
    const int width = buffers.width;
    float* depth = buffers.depth.data();
    int32_t* owner = buffers.owner.data();
    uint32_t drawn = 0;
    for (const EdgeRow& row : rows) {
        const int xStart = std::max(0, firstCentreAtOrAfter(row.xL, width));
        const int xEnd = std::min(width, firstCentreAtOrAfter(row.xR, width));
        if (xStart >= xEnd)
            continue;
        const float span = row.xR - row.xL;
        const float dzdx = (row.zR - row.zL) / span;
        glm::vec3 dadx(0.0f);
        if constexpr (S != Shading::Flat)
            dadx = (row.aR - row.aL) / span;
        const size_t rowStart = static_cast<size_t>(row.y) * width;
        // The log has room for the whole span before the loop, so the loop only stores.
        typename Recorder::Span log = recorder.span(xEnd - xStart);
        for (int x = xStart; x < xEnd; ++x) {
            const float along = (x + 0.5f) - row.xL;
            const float z = row.zL + along * dzdx;
            const size_t i = rowStart + x;
            glm::vec3 colour = flatColour;
            if constexpr (S == Shading::Gouraud)
                colour = row.aL + along * dadx;
            if constexpr (S == Shading::Phong)
                colour =
                    lambert(glm::normalize(row.aL + along * dadx), lights, ambient, reflectance);
            const bool passed = z < depth[i]; // keep the nearest surface
            if (passed) {
                recorder.overwrite(owner[i]);
                depth[i] = z;
                owner[i] = polygon;
                if constexpr (S != Shading::Flat)
                    buffers.colour[i] = colour;
                ++drawn;
            }
            log.write(static_cast<uint32_t>(i), z, passed, colour);
        }
    }
    return drawn;
}

// Records nothing: the untraced render.
struct NoRecord {
    struct Span {
        void write(uint32_t, float, bool, glm::vec3) {}
    };
    Span span(int) { return {}; }
    void overwrite(int32_t) {}
    void polygon(int, const PolygonRecord&, const float*) {}
    void polygonDone(int, const FrameBuffer&) {}
};

// Fills the Trace as the pipeline goes.
struct TraceRecord {
    Trace& trace;
    size_t lastCheckpoint = 0;

    // Where one span's write attempts go, in order.
    struct Span {
        DepthWrite* next;
        glm::vec3* colour; // null for flat shading

        void write(uint32_t pixel, float depth, bool passed, glm::vec3 c)
        {
            next->pixel = pixel;
            next->passed = passed ? 1u : 0u;
            next->depth = depth;
            ++next;
            if (colour)
                *colour++ = c;
        }
    };
    Span span(int count)
    {
        const size_t start = trace.writes.size();
        trace.writes.resize(start + count);
        glm::vec3* colour = nullptr;
        if (trace.settings.shading != Shading::Flat) {
            trace.writeColours.resize(start + count);
            colour = &trace.writeColours[start];
        }
        return {&trace.writes[start], colour};
    }
    // A pixel changes hands: its old owner keeps one pixel fewer at the end.
    void overwrite(int32_t previousOwner)
    {
        if (previousOwner >= 0)
            --trace.polygons[previousOwner].pixelsFinal;
    }
    void polygon(int p, const PolygonRecord& record, const float* cosines)
    {
        trace.polygons[p] = record;
        trace.polygons[p].pixelsFinal = record.pixelsDrawn; // until later polygons take some
        std::copy(cosines, cosines + trace.viewLights.size(),
                  trace.cosines.begin() + p * trace.viewLights.size());
    }
    void polygonDone(int p, const FrameBuffer& buffers)
    {
        trace.writeOffsets[p + 1] = trace.writes.size();
        // A checkpoint costs a copy of the buffers, so take one only after as many writes as
        // the window has pixels: replaying to any step then costs at most about two copies.
        if (trace.writes.size() - lastCheckpoint >= buffers.pixelCount()) {
            lastCheckpoint = trace.writes.size();
            trace.checkpoints.push_back({lastCheckpoint, buffers});
        }
    }
};

struct Scratch {
    std::vector<EdgeRow>& rows;
    std::vector<float>& cosines;
};

// Stages 3 to 4c for every polygon, in file order.
template <class Recorder>
void polygonStages(const Scene& scene, const Settings& settings, const Matrices& m,
                   const std::vector<glm::vec3>& screenVertices, const glm::vec3* attributes,
                   Scratch scratch, FrameBuffer& buffers, std::vector<glm::vec3>* polygonColours,
                   Recorder& recorder)
{
    const int width = settings.width, height = settings.height;
    scratch.cosines.resize(m.viewLights.size());
    for (size_t p = 0; p < scene.polygons.size(); ++p) {
        const Polygon& polygon = scene.polygons[p];
        const int count = static_cast<int>(polygon.vertexCount);
        const glm::vec3* screen = &screenVertices[polygon.firstVertex];

        // Stage 3: remove what cannot be seen.
        PolygonRecord record;
        record.status = classifyPolygon(screen, count, width, height, record.normal);
        std::fill(scratch.cosines.begin(), scratch.cosines.end(), 0.0f);
        if (record.status != PolygonStatus::Degenerate)
            record.unitNormal = glm::normalize(record.normal);
        if (record.status != PolygonStatus::Visible) {
            recorder.polygon(static_cast<int>(p), record, scratch.cosines.data());
            recorder.polygonDone(static_cast<int>(p), buffers);
            continue;
        }

        // Stage 4a: flat Lambert shading.
        record.colour = lambert(record.unitNormal, m.viewLights, settings.ambient,
                                polygon.reflectance, scratch.cosines);
        if (polygonColours)
            (*polygonColours)[p] = record.colour;

        // Stage 4b: the edge list.
        edgeList(screen, count, height, scratch.rows,
                 attributes ? attributes + polygon.firstVertex : nullptr);
        if (!scratch.rows.empty()) {
            record.firstRow = scratch.rows.front().y;
            record.rowCount = static_cast<int>(scratch.rows.size());
        }

        // Stage 4c: the z-buffer.
        const int index = static_cast<int>(p);
        switch (settings.shading) {
        case Shading::Flat:
            record.pixelsDrawn =
                zBuffer<Shading::Flat>(index, scratch.rows, record.colour, m.viewLights,
                                       settings.ambient, polygon.reflectance, buffers, recorder);
            break;
        case Shading::Gouraud:
            record.pixelsDrawn =
                zBuffer<Shading::Gouraud>(index, scratch.rows, record.colour, m.viewLights,
                                          settings.ambient, polygon.reflectance, buffers, recorder);
            break;
        case Shading::Phong:
            record.pixelsDrawn =
                zBuffer<Shading::Phong>(index, scratch.rows, record.colour, m.viewLights,
                                        settings.ambient, polygon.reflectance, buffers, recorder);
            break;
        }
        recorder.polygon(index, record, scratch.cosines.data());
        recorder.polygonDone(index, buffers);
    }
}

// Gouraud interpolates the Lambert colour of each vertex, Phong the vertex normal itself.
void smoothAttributes(const Scene& scene, const Settings& settings, const Matrices& m,
                      const std::vector<glm::vec3>& vertexNormals, std::vector<glm::vec3>& out)
{
    if (settings.shading == Shading::Phong) {
        out = vertexNormals;
        return;
    }
    out.resize(vertexNormals.size());
    for (const Polygon& polygon : scene.polygons)
        for (uint32_t k = 0; k < polygon.vertexCount; ++k) {
            const size_t slot = polygon.firstVertex + k;
            out[slot] =
                lambert(vertexNormals[slot], m.viewLights, settings.ambient, polygon.reflectance);
        }
}

void buildTimeline(Trace& trace)
{
    // Input, Transform, Fit, Cull; then Shade, Edge list and one Z-buffer step per scanline
    // (at least one) for every visible polygon; then Image.
    trace.visiblePolygons.clear();
    trace.visibleFirstStep.clear();
    int64_t step = 4;
    for (int p = 0; p < trace.polygonCount(); ++p) {
        const PolygonRecord& record = trace.polygons[p];
        if (record.status != PolygonStatus::Visible)
            continue;
        trace.visiblePolygons.push_back(p);
        trace.visibleFirstStep.push_back(step);
        step += 2 + std::max(1, record.rowCount);
    }
    trace.stepCount = step + 1;
}

} // namespace

const std::vector<Light>& effectiveLights(const Scene& scene, const Settings& settings)
{
    return settings.lights ? *settings.lights : scene.lights;
}

void run(std::shared_ptr<const Scene> scenePtr, const Settings& settings, Trace& trace)
{
    const Scene& scene = *scenePtr;
    trace.scene = scenePtr;
    trace.settings = settings;
    Matrices m = transformStage(scene, settings, trace.screenVertices);
    trace.operationMatrices = m.operations;
    trace.view = m.view;
    trace.fit = m.fit;
    trace.combined = m.combined;
    trace.viewBox = m.viewBox;
    trace.lights = effectiveLights(scene, settings);
    trace.viewLights = m.viewLights;
    trace.screenBox = BoundingBox();
    for (const glm::vec3& v : trace.screenVertices)
        trace.screenBox.add(v);

    std::vector<glm::vec3> attributes;
    trace.vertexNormals.clear();
    trace.vertexColours.clear();
    if (settings.shading != Shading::Flat) {
        computeVertexNormals(scene, trace.screenVertices, trace.vertexNormals);
        smoothAttributes(scene, settings, m, trace.vertexNormals, attributes);
        if (settings.shading == Shading::Gouraud)
            trace.vertexColours = attributes;
    }

    const size_t n = scene.polygons.size();
    trace.polygons.assign(n, PolygonRecord());
    trace.cosines.assign(n * m.viewLights.size(), 0.0f);
    trace.writes.clear();
    trace.writeColours.clear();
    trace.writeOffsets.assign(n + 1, 0);
    trace.checkpoints.clear();

    std::vector<EdgeRow> rows;
    std::vector<float> cosines;
    trace.finalBuffers.reset(settings.width, settings.height, settings.shading != Shading::Flat);
    TraceRecord recorder{trace};
    polygonStages(scene, settings, m, trace.screenVertices,
                  attributes.empty() ? nullptr : attributes.data(), Scratch{rows, cosines},
                  trace.finalBuffers, nullptr, recorder);

    // Stage 5: the image is the z-buffer, each polygon's pixels counted as they changed hands.
    trace.statusCounts = {};
    for (const PolygonRecord& record : trace.polygons)
        ++trace.statusCounts[static_cast<int>(record.status)];
    buildTimeline(trace);
}

std::shared_ptr<const Trace> run(std::shared_ptr<const Scene> scene, const Settings& settings)
{
    auto trace = std::make_shared<Trace>();
    run(std::move(scene), settings, *trace);
    return trace;
}

void render(const Scene& scene, const Settings& settings, Frame& frame)
{
    const Matrices m = transformStage(scene, settings, frame.screenVertices);
    const bool smooth = settings.shading != Shading::Flat;
    if (smooth) {
        std::vector<glm::vec3> normals;
        computeVertexNormals(scene, frame.screenVertices, normals);
        smoothAttributes(scene, settings, m, normals, frame.vertexAttributes);
    }
    frame.polygonColours.assign(scene.polygons.size(), glm::vec3(0.0f));
    frame.buffers.reset(settings.width, settings.height, smooth);
    NoRecord recorder;
    polygonStages(
        scene, settings, m, frame.screenVertices, smooth ? frame.vertexAttributes.data() : nullptr,
        Scratch{frame.rows, frame.cosines}, frame.buffers, &frame.polygonColours, recorder);
}

} // namespace pipestep
