// SPDX-License-Identifier: MIT
// Properties of whole runs on generated scenes, each checked against something that does not
// share the code under test: a brute-force z-buffer, a write count, an untraced render.
#include "bruteforce.h"
#include "cursor.h"
#include "generatedscenes.h"
#include "pipeline.h"

#include <QTest>

#include <cmath>
#include <limits>
#include <memory>
#include <random>

using namespace pipestep;

Q_DECLARE_METATYPE(std::shared_ptr<Scene>)

namespace {

Settings screenSpace(int width, int height)
{
    Settings settings;
    settings.width = width;
    settings.height = height;
    settings.fit = false; // the scene is already in screen space
    return settings;
}

// The z-buffer after the first `position` writes of the log, replayed by hand.
FrameBuffer replayByHand(const Trace& trace, size_t position)
{
    FrameBuffer buffers;
    buffers.reset(trace.width(), trace.height(), false);
    for (int p = 0; p < trace.polygonCount(); ++p)
        for (size_t i = trace.log.polygonBegin(p); i < std::min(position, trace.log.polygonEnd(p));
             ++i) {
            const DepthWrite w = trace.log.at(i);
            if (w.passed) {
                buffers.depth[w.pixel] = w.depth;
                buffers.owner[w.pixel] = p;
            }
        }
    return buffers;
}

// `count` quads covering the window, each nearer than the last.
std::shared_ptr<Scene> layers(int count, int width, int height)
{
    auto scene = std::make_shared<Scene>();
    scene->lights.push_back({{0, 0, -1}, {1, 1, 1}});
    for (int i = 0; i < count; ++i) {
        std::vector<glm::dvec3> v = {{-1, -1, 200 - i},
                                     {width + 1, -1, 200 - i},
                                     {width + 1, height + 1, 200 - i},
                                     {-1, height + 1, 200 - i}};
        generated::faceTheViewer(v);
        generated::add(*scene, v, {100, 100, 100});
    }
    return scene;
}

bool sameBuffers(const FrameBuffer& a, const FrameBuffer& b)
{
    return a.owner == b.owner && a.depth == b.depth;
}

} // namespace

class TestProperties : public QObject {
    Q_OBJECT
private slots:
    void scanlineZBufferMatchesBruteForce_data();
    void scanlineZBufferMatchesBruteForce();
    void sharedEdgesCoverEveryPixelOnce_data();
    void sharedEdgesCoverEveryPixelOnce();
    void steppingMatchesRunningStraightThere_data();
    void steppingMatchesRunningStraightThere();
    void checkpointsStayFewWhateverTheOverdraw();
    void logTakesAtMostTenBytesAWrite_data();
    void logTakesAtMostTenBytesAWrite();
    void polygonEndsMatchAnUntracedRenderOfThatMuch();
    void pixelHistoryEndsInItsOwner();
    void untracedRenderMatchesTheTrace();
    void smoothShadingsReplayTheirColours();
};

void TestProperties::scanlineZBufferMatchesBruteForce_data()
{
    QTest::addColumn<unsigned>("seed");
    QTest::addColumn<int>("polygons");
    QTest::newRow("3 large polygons") << 1u << 3;
    QTest::newRow("12 polygons") << 2u << 12;
    QTest::newRow("40 polygons") << 3u << 40;
    QTest::newRow("40 polygons, other seed") << 4u << 40;
    QTest::newRow("120 polygons") << 5u << 120;
}

void TestProperties::scanlineZBufferMatchesBruteForce()
{
    QFETCH(unsigned, seed);
    QFETCH(int, polygons);
    const int width = 64, height = 48;
    const auto scene = generated::randomPolygons(seed, polygons, width, height);
    const auto trace = run(scene, screenSpace(width, height));
    int compared = 0, ambiguous = 0;
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const bruteforce::Reference ref = bruteforce::nearestPolygon(*scene, x + 0.5, y + 0.5);
            if (ref.ambiguous) {
                ++ambiguous;
                continue;
            }
            const size_t i = static_cast<size_t>(y) * width + x;
            const int owner = trace->finalBuffers.owner[i];
            QVERIFY2(owner == ref.owner,
                     qPrintable(QString("pixel (%1, %2): owner %3, reference %4")
                                    .arg(x)
                                    .arg(y)
                                    .arg(owner)
                                    .arg(ref.owner)));
            if (owner >= 0) {
                const double z = trace->finalBuffers.depth[i];
                QVERIFY2(std::abs(z - ref.depth) <= 1e-4 * std::max(1.0, std::abs(ref.depth)),
                         qPrintable(QString("pixel (%1, %2): z %3, reference %4")
                                        .arg(x)
                                        .arg(y)
                                        .arg(z)
                                        .arg(ref.depth)));
            }
            ++compared;
        }
    QVERIFY2(ambiguous * 20 < width * height, qPrintable(QString::number(ambiguous)));
    QVERIFY(compared > 0);
}

void TestProperties::sharedEdgesCoverEveryPixelOnce_data()
{
    QTest::addColumn<unsigned>("seed");
    QTest::addColumn<int>("cells");
    QTest::addColumn<bool>("quarters");
    QTest::newRow("4x4 cells, free vertices") << 11u << 4 << false;
    QTest::newRow("9x9 cells, free vertices") << 12u << 9 << false;
    QTest::newRow("9x9 cells, vertices on quarter pixels") << 13u << 9 << true;
    QTest::newRow("20x20 cells, vertices on quarter pixels") << 14u << 20 << true;
    QTest::newRow("30x30 cells, free vertices") << 15u << 30 << false;
}

void TestProperties::sharedEdgesCoverEveryPixelOnce()
{
    QFETCH(unsigned, seed);
    QFETCH(int, cells);
    QFETCH(bool, quarters);
    const int width = 80, height = 60;
    const auto scene = generated::sharedEdgeGrid(seed, cells, width, height, quarters);
    const auto trace = run(scene, screenSpace(width, height));
    // Every attempt is in the log, passed or not: a double write shows as a second attempt.
    std::vector<int> attempts(width * height, 0);
    for (size_t i = 0; i < trace->log.size(); ++i)
        ++attempts[trace->log.at(i).pixel];
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
            QVERIFY2(attempts[y * width + x] == 1,
                     qPrintable(QString("pixel (%1, %2) written %3 times")
                                    .arg(x)
                                    .arg(y)
                                    .arg(attempts[y * width + x])));
}

void TestProperties::steppingMatchesRunningStraightThere_data()
{
    QTest::addColumn<int>("granularity");
    QTest::newRow("by stage") << static_cast<int>(Granularity::Stage);
    QTest::newRow("by polygon") << static_cast<int>(Granularity::Polygon);
    QTest::newRow("by scanline") << static_cast<int>(Granularity::Scanline);
}

void TestProperties::steppingMatchesRunningStraightThere()
{
    QFETCH(int, granularity);
    const Granularity g = static_cast<Granularity>(granularity);
    // Many large overlapping polygons on few pixels: the log is many times the window, so the
    // replay goes through checkpoints, thinned out to stay within their number.
    const auto scene = generated::randomPolygons(21, 300, 32, 24);
    const auto trace = run(scene, screenSpace(32, 24));
    QVERIFY2(trace->checkpoints.size() >= 2,
             qPrintable(QString::number(trace->checkpoints.size())));

    Cursor walker(trace);
    int visited = 0;
    auto check = [&] {
        Cursor straight(trace);
        straight.seek(walker.index());
        const FrameBuffer byHand = replayByHand(*trace, walker.logPosition());
        QVERIFY(sameBuffers(walker.buffers(), byHand));
        QVERIFY(sameBuffers(straight.buffers(), byHand));
        // The pixels each polygon owns, counted as the replay goes, against a count of every
        // pixel of the buffers made by hand.
        std::vector<uint32_t> counted(trace->polygons.size(), 0);
        for (const int32_t owner : byHand.owner)
            if (owner >= 0)
                ++counted[owner];
        QVERIFY(walker.pixelsOwned() == counted);
        QVERIFY(straight.pixelsOwned() == counted);
        ++visited;
    };
    check();
    while (walker.stepForward(g)) {
        check();
        if (QTest::currentTestFailed())
            return;
    }
    QCOMPARE(walker.index(), walker.stepCount() - 1);
    QVERIFY(sameBuffers(walker.buffers(), trace->finalBuffers));
    while (walker.stepBack(g)) {
        check();
        if (QTest::currentTestFailed())
            return;
    }
    QCOMPARE(walker.index(), int64_t(0));
    QVERIFY(visited > 8);

    // Jumps anywhere, back across checkpoints and forward past them, counted as they go.
    std::mt19937 random(5);
    for (int jump = 0; jump < 40; ++jump) {
        walker.seek(static_cast<int64_t>(random() % static_cast<uint32_t>(walker.stepCount())));
        check();
        if (QTest::currentTestFailed())
            return;
    }
}

void TestProperties::checkpointsStayFewWhateverTheOverdraw()
{
    // 150 window-covering quads, each nearer than the last: every write passes, 150 windows
    // of replay. Checkpoints come every 4 windows at first and are thinned to every 8, then
    // 16, so there are never more than Trace::kMaxCheckpoints, nor fewer than half as many.
    const int width = 16, height = 12;
    const auto scene = layers(150, width, height);
    const auto trace = run(scene, screenSpace(width, height));
    QCOMPARE(trace->log.size(), size_t(150 * width * height));
    // So deep a scene has its owners counted in the image at the end: the nearest quad, the
    // last, keeps all 192 pixels, every other one none of the 192 it drew.
    for (int p = 0; p < 150; ++p) {
        QCOMPARE(trace->polygons[p].pixelsDrawn, uint32_t(width * height));
        QCOMPARE(trace->polygons[p].pixelsFinal, p == 149 ? uint32_t(width * height) : 0u);
    }
    const auto& checkpoints = trace->checkpoints;
    QVERIFY2(checkpoints.size() >= Trace::kMaxCheckpoints / 2 &&
                 checkpoints.size() <= Trace::kMaxCheckpoints,
             qPrintable(QString::number(checkpoints.size())));
    for (size_t i = 0; i < checkpoints.size(); ++i) {
        QVERIFY(
            sameBuffers(checkpoints[i].buffers, replayByHand(*trace, checkpoints[i].logPosition)));
        if (i > 0)
            QVERIFY(checkpoints[i].logPosition > checkpoints[i - 1].logPosition);
    }
    // Any step is the replay by hand, reached from anywhere.
    Cursor cursor(trace);
    for (int64_t index : {cursor.stepCount() - 1, int64_t(5), cursor.stepCount() / 2, int64_t(40),
                          cursor.stepCount() - 3, int64_t(4)}) {
        cursor.seek(index);
        QVERIFY(sameBuffers(cursor.buffers(), replayByHand(*trace, cursor.logPosition())));
    }
}

void TestProperties::logTakesAtMostTenBytesAWrite_data()
{
    QTest::addColumn<std::shared_ptr<Scene>>("scene");
    QTest::addColumn<int>("width");
    QTest::addColumn<int>("height");
    // Triangles of two or three pixels: kept write by write, 8 bytes each.
    QTest::newRow("tiny triangles") << generated::sharedEdgeGrid(31, 30, 80, 60, false) << 80 << 60;
    // Rows of 16 pixels and more: kept whole, 40 bytes a row.
    QTest::newRow("window-covering layers") << layers(40, 64, 12) << 64 << 12;
    QTest::newRow("random polygons") << generated::randomPolygons(32, 200, 64, 48) << 64 << 48;
}

void TestProperties::logTakesAtMostTenBytesAWrite()
{
    QFETCH(std::shared_ptr<Scene>, scene);
    QFETCH(int, width);
    QFETCH(int, height);
    // Run twice into the same trace, as the window does: the second writes over the first.
    Trace trace;
    for (int i = 0; i < 2; ++i) {
        QVERIFY(run(scene, screenSpace(width, height), trace).done());
        const uint64_t offsets = 3 * sizeof(size_t) * (scene->polygons.size() + 1);
        QVERIFY(trace.log.size() > 0);
        QVERIFY2(trace.log.bytes() - offsets <= 10 * trace.log.size(),
                 qPrintable(QString("%1 bytes for %2 writes")
                                .arg(trace.log.bytes() - offsets)
                                .arg(trace.log.size())));
        // And each polygon's pixels still owned, whether kept count of as they changed hands
        // (the tiny triangles) or counted at the end (the deep scenes), are the image's.
        std::vector<uint32_t> owned(scene->polygons.size(), 0);
        for (const int32_t owner : trace.finalBuffers.owner)
            if (owner >= 0)
                ++owned[owner];
        for (size_t p = 0; p < owned.size(); ++p)
            QCOMPARE(trace.polygons[p].pixelsFinal, owned[p]);
    }
}

void TestProperties::polygonEndsMatchAnUntracedRenderOfThatMuch()
{
    // After polygon K - 1 the z-buffer is what rendering only polygons 0..K-1 gives.
    const auto scene = generated::randomPolygons(31, 30, 40, 30);
    const Settings settings = screenSpace(40, 30);
    const auto trace = run(scene, settings);
    Cursor cursor(trace);
    for (int k = 1; k <= static_cast<int>(scene->polygons.size()); ++k) {
        Scene firstK = *scene;
        firstK.polygons.resize(k);
        Frame frame;
        render(firstK, settings, frame);
        Step end{Stage::Cull};
        for (int p = k - 1; p >= 0; --p)
            if (trace->polygons[p].status == PolygonStatus::Visible) {
                end = {Stage::ZBuffer, p, -1};
                break;
            }
        cursor.seek(Cursor::indexOf(*trace, end));
        QVERIFY2(sameBuffers(cursor.buffers(), frame.buffers), qPrintable(QString::number(k)));
    }
}

void TestProperties::pixelHistoryEndsInItsOwner()
{
    const auto scene = generated::randomPolygons(41, 25, 24, 18);
    const auto trace = run(scene, screenSpace(24, 18));
    Cursor cursor(trace);
    std::mt19937 random(7);
    for (int round = 0; round < 12; ++round) {
        cursor.seek(round == 0 ? cursor.stepCount() - 1 : random() % cursor.stepCount());
        const FrameBuffer buffers = cursor.buffers();
        for (int y = 0; y < 18; ++y)
            for (int x = 0; x < 24; ++x) {
                const PixelHistory h = cursor.pixelHistory(x, y);
                const int owner = buffers.owner[y * 24 + x];
                if (owner < 0) {
                    QCOMPARE(h.winner, -1);
                    continue;
                }
                QVERIFY(h.winner >= 0);
                QCOMPARE(h.attempts[h.winner].polygon, owner);
                QCOMPARE(h.attempts[h.winner].depth, buffers.depth[y * 24 + x]);
                for (size_t i = h.winner + 1; i < h.attempts.size(); ++i)
                    QVERIFY(!h.attempts[i].passed);
                for (int i = 1; i < static_cast<int>(h.attempts.size()); ++i)
                    QVERIFY(h.attempts[i].polygon > h.attempts[i - 1].polygon); // file order
            }
    }
}

void TestProperties::untracedRenderMatchesTheTrace()
{
    for (Shading shading : {Shading::Flat, Shading::Gouraud, Shading::Phong}) {
        const auto scene = generated::randomPolygons(51, 40, 50, 40);
        Settings settings;
        settings.width = 50;
        settings.height = 40;
        settings.shading = shading;
        settings.viewYawDegrees = 20;
        const auto trace = run(scene, settings);
        Frame frame;
        render(*scene, settings, frame);
        QVERIFY(sameBuffers(frame.buffers, trace->finalBuffers));
        QVERIFY(frame.buffers.colour == trace->finalBuffers.colour);
        for (int p = 0; p < trace->polygonCount(); ++p)
            QCOMPARE(frame.polygonColours[p], trace->polygons[p].colour);
    }
}

void TestProperties::smoothShadingsReplayTheirColours()
{
    // Gouraud and Phong keep each write's colour, rows kept whole or write by write: the
    // z-buffer replayed to any polygon's end holds the colours an untraced render of that
    // many polygons draws, and replayed to the end, the image's.
    for (const Shading shading : {Shading::Gouraud, Shading::Phong}) {
        const auto scene = generated::randomPolygons(41, 80, 48, 36);
        Settings settings = screenSpace(48, 36);
        settings.shading = shading;
        const auto trace = run(scene, settings);
        QVERIFY(trace);
        Cursor cursor(trace);
        cursor.seek(cursor.stepCount() - 1);
        QVERIFY(cursor.buffers().colour == trace->finalBuffers.colour);
        QVERIFY(!trace->finalBuffers.colour.empty());
        for (int count : {1, 7, 30, 61}) {
            auto part = std::make_shared<Scene>(*scene);
            part->polygons.resize(count);
            Frame frame;
            QVERIFY(render(*part, settings, frame));
            cursor.seek(Cursor::indexAfterPolygons(*trace, count));
            QVERIFY2(cursor.buffers().colour == frame.buffers.colour &&
                         cursor.buffers().owner == frame.buffers.owner,
                     qPrintable(QString("%1 polygons").arg(count)));
        }
    }
}

QTEST_APPLESS_MAIN(TestProperties)
#include "tst_properties.moc"
