// SPDX-License-Identifier: MIT
// fuzz_pipeline: a small scene and its settings made from the bytes (polygons of any shape,
// anywhere, any window up to 48 x 48, operations, lights, shading), run traced; then a Cursor
// moved to steps the bytes choose, every query asked there and every quantity a lesson may ask
// for evaluated. Nothing may crash or read out of bounds, the timeline must hold together, and
// the write log must give back the image, the pixels each polygon still owns and each pixel's
// last write.
#include "cursor.h"
#include "pipeline.h"
#include "quantity.h"

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <vector>

using namespace pipestep;

namespace {

// Reads the bytes in order; past the end, zeros.
class Bytes {
public:
    Bytes(const uint8_t* data, size_t size) : m_data(data), m_size(size) {}
    uint8_t next() { return m_at < m_size ? m_data[m_at++] : 0; }
    int upTo(int n) { return n > 0 ? next() % (n + 1) : 0; }
    // A coordinate on a quarter-pixel grid, some far out: where ties and clipping happen.
    double coordinate()
    {
        const int16_t raw = static_cast<int16_t>(next() | (next() << 8));
        return (next() & 1) ? raw / 4.0 : raw * 1e3;
    }
    double small() { return static_cast<int8_t>(next()) / 8.0; }
    bool done() const { return m_at >= m_size; }

private:
    const uint8_t* m_data;
    size_t m_size;
    size_t m_at = 0;
};

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
    Bytes in(data, size);
    Settings settings;
    settings.width = 1 + in.upTo(47);
    settings.height = 1 + in.upTo(47);
    const uint8_t flags = in.next();
    settings.fit = flags & 1;
    settings.shading = static_cast<Shading>((flags >> 1) % 3);
    for (int i = in.upTo(3); i > 0; --i) {
        const auto kind = static_cast<OperationKind>(in.upTo(4));
        if (kind == OperationKind::Translate || kind == OperationKind::Scale)
            settings.operations.push_back(
                {kind, glm::dvec3(in.small(), in.small(), in.small()), 0.0});
        else
            settings.operations.push_back(Operation::rotate(kind, in.small() * 45));
    }
    settings.viewPitchDegrees = in.small() * 20;
    settings.viewYawDegrees = in.small() * 20;
    if (flags & 8) {
        std::vector<Light> lights;
        for (int i = 1 + in.upTo(2); i > 0; --i) {
            Light light{{in.small(), in.small(), in.small()}, {in.upTo(8) / 4.0, 1.0, 0.5}, 0};
            if (light.direction == glm::dvec3(0.0))
                light.direction.z = -1;
            lights.push_back(light);
        }
        settings.lights = lights;
    }

    auto scene = std::make_shared<Scene>();
    scene->lights.push_back({{0, 0, -1}, {1, 1, 1}, 0});
    for (int p = 1 + in.upTo(23); p > 0 && !in.done(); --p) {
        Polygon polygon;
        polygon.firstIndex = static_cast<uint32_t>(scene->indices.size());
        polygon.vertexCount = 3 + in.upTo(2);
        polygon.reflectance = {in.next(), in.next(), in.next()};
        for (uint32_t k = 0; k < polygon.vertexCount; ++k) {
            // Now and then a vertex another polygon has: shared edges and smooth normals.
            if (!scene->vertices.empty() && in.next() % 3 == 0) {
                scene->indices.push_back(in.next() % scene->vertices.size());
                continue;
            }
            scene->indices.push_back(static_cast<uint32_t>(scene->vertices.size()));
            scene->vertices.push_back({in.coordinate(), in.coordinate(), in.coordinate()});
        }
        scene->polygons.push_back(polygon);
    }

    RunLimits limits;
    limits.maxTraceBytes = 16 << 20;
    RunOutcome outcome;
    const std::shared_ptr<const Trace> trace = run(scene, settings, outcome, nullptr, limits);
    if (!trace)
        return 0;
    Cursor cursor(trace);
    // The timeline holds together: every step is where its index says.
    for (int64_t i = 0; i < cursor.stepCount(); ++i)
        if (Cursor::indexOf(*trace, Cursor::stepAt(*trace, i)) != i)
            std::abort();
    // The log replayed to the end is the image, and each polygon still owns what it shows.
    cursor.seek(cursor.stepCount() - 1);
    if (cursor.buffers().owner != trace->finalBuffers.owner ||
        cursor.buffers().depth != trace->finalBuffers.depth ||
        cursor.buffers().colour != trace->finalBuffers.colour)
        std::abort();
    std::vector<uint32_t> owned(scene->polygons.size(), 0);
    for (const int32_t owner : trace->finalBuffers.owner)
        if (owner >= 0)
            ++owned[owner];
    for (size_t p = 0; p < owned.size(); ++p)
        if (trace->polygons[p].pixelsFinal != owned[p])
            std::abort();
    for (int move = 0; move < 8 && !in.done(); ++move) {
        const uint8_t how = in.next();
        if (how & 1)
            cursor.seek(static_cast<int64_t>(in.next()) * cursor.stepCount() / 256);
        else if (how & 2)
            cursor.stepForward(static_cast<Granularity>(how % 3));
        else
            cursor.stepBack(static_cast<Granularity>(how % 3));
        const FrameBuffer& buffers = cursor.buffers();
        if (buffers.pixelCount() != static_cast<size_t>(settings.width) * settings.height)
            std::abort();
        const int x = in.upTo(settings.width), y = in.upTo(settings.height);
        // A pixel's history ends in what the z-buffer holds there.
        const PixelHistory history = cursor.pixelHistory(x, y);
        if (x < settings.width && y < settings.height) {
            const size_t i = static_cast<size_t>(y) * settings.width + x;
            const int32_t shown =
                history.winner < 0 ? -1 : history.attempts[history.winner].polygon;
            if (shown != buffers.owner[i] ||
                (history.winner >= 0 && history.attempts[history.winner].depth != buffers.depth[i]))
                std::abort();
        }
        cursor.pixelsOwned();
        const int polygon = in.upTo(trace->polygonCount() - 1);
        cursor.pixelsDrawnSoFar(polygon);
        cursor.edgeList(polygon);
        trace->statusReason(polygon);
        for (const QuantityInfo& info : quantityTable()) {
            Quantity q;
            q.kind = info.kind;
            q.polygon = polygon;
            q.vertex = in.upTo(5);
            q.light = in.upTo(3);
            q.row = in.upTo(5);
            q.column = in.upTo(5);
            q.x = x;
            q.y = y;
            q.scanline = in.upTo(settings.height);
            q.status = "culled";
            q.component = in.upTo(3) - 1;
            evaluate(q, cursor);
        }
    }
    return 0;
}
