// SPDX-License-Identifier: MIT
// Stage 4c: two triangles that pass through each other.
#include "cursor.h"
#include "explanation.h"
#include "flatrow.h"
#include "pipeline.h"

#include <QTest>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

using namespace pipestep;

namespace {
// Both cover the same pixels: rows 0..9; on row y the right edge crosses the centre line at
// x = y + 0.5, and x + 0.5 < y + 0.5 keeps the pixels x < y: 0 + 1 + ... + 9 = 45 in all. The first
// lies in the plane z = x, the second in z = 5, so they cross at x = 5: the first is nearer where x
// + 0.5 < 5.
std::shared_ptr<const Trace> crossingTriangles()
{
    auto scene = std::make_shared<Scene>();
    scene->addPolygon({{0, 0, 0}, {0, 10, 0}, {10, 10, 10}}, {255, 0, 0});
    scene->addPolygon({{0, 0, 5}, {0, 10, 5}, {10, 10, 5}}, {0, 0, 255});
    scene->lights.push_back(Light{});
    Settings settings;
    settings.width = 12;
    settings.height = 12;
    settings.fit = false;
    return run(scene, settings);
}
} // namespace

class TestZBuffer : public QObject {
    Q_OBJECT
private slots:
    void nearestSurfaceWins();
    void pixelCounts();
    void historyOfAContestedPixel();
    void equalDepthKeepsTheFirst();
    void theDepthTestIsWorkedPerAttempt();
    void fourAtATimeMatchesOneAtATime();
};

void TestZBuffer::nearestSurfaceWins()
{
    const auto trace = crossingTriangles();
    const FrameBuffer& z = trace->finalBuffers;
    auto at = [&](int x, int y) { return static_cast<size_t>(y) * 12 + x; };
    // (2, 5): first z = 2.5, second 5: the first stays.
    QCOMPARE(z.owner[at(2, 5)], 0);
    QCOMPARE(z.depth[at(2, 5)], 2.5f);
    // (7, 8): first z = 7.5, then the second writes 5 over it.
    QCOMPARE(z.owner[at(7, 8)], 1);
    QCOMPARE(z.depth[at(7, 8)], 5.0f);
    // (4, 4)'s centre lies exactly on the diagonal edge: half-open, so not covered; (3, 4) is.
    QCOMPARE(z.owner[at(3, 4)], 0);
    QCOMPARE(z.owner[at(4, 4)], -1);
    QVERIFY(std::isinf(z.depth[at(4, 4)]));
    // Row 10 and beyond are outside ymax = 10.
    QCOMPARE(z.owner[at(0, 10)], -1);
}

void TestZBuffer::pixelCounts()
{
    // The first draws all 45; it keeps the x <= 4 of each row, min(y, 5): 0+1+2+3+4 + 5*5 = 35.
    // The second passes only where x >= 5: 45 - 35 = 10 writes, all kept.
    const auto trace = crossingTriangles();
    QCOMPARE(trace->polygons[0].pixelsDrawn, 45u);
    QCOMPARE(trace->polygons[0].pixelsFinal, 35u);
    QCOMPARE(trace->polygons[1].pixelsDrawn, 10u);
    QCOMPARE(trace->polygons[1].pixelsFinal, 10u);
    QCOMPARE(trace->log.size(), size_t(90));
}

void TestZBuffer::historyOfAContestedPixel()
{
    Cursor cursor(crossingTriangles());
    cursor.seek(cursor.stepCount() - 1);
    const PixelHistory contested = cursor.pixelHistory(7, 8);
    QCOMPARE(contested.attempts.size(), size_t(2));
    QCOMPARE(contested.attempts[0].polygon, 0);
    QCOMPARE(contested.attempts[0].depth, 7.5f);
    QVERIFY(contested.attempts[0].passed);
    QVERIFY(std::isinf(contested.attempts[0].depthBefore)); // the first write meets +inf
    QCOMPARE(contested.attempts[1].polygon, 1);
    QCOMPARE(contested.attempts[1].depthBefore, 7.5f); // 5 < 7.5: written
    QVERIFY(contested.attempts[1].passed);
    QCOMPARE(contested.winner, 1);

    const PixelHistory kept = cursor.pixelHistory(2, 5);
    QCOMPARE(kept.attempts.size(), size_t(2));
    QVERIFY(!kept.attempts[1].passed); // 5 is not < 2.5
    QCOMPARE(kept.attempts[1].depthBefore, 2.5f);
    QCOMPARE(kept.winner, 0);

    QCOMPARE(cursor.pixelHistory(11, 0).attempts.size(), size_t(0));
    QCOMPARE(cursor.pixelHistory(11, 0).winner, -1);
}

void TestZBuffer::theDepthTestIsWorkedPerAttempt()
{
    // (2, 5): the first writes 2.5 over +inf; the second's 5 is not < 2.5, so the first shows.
    Cursor cursor(crossingTriangles());
    cursor.seek(cursor.stepCount() - 1);
    const std::string text = explanationText(
        depthTestExplanation(cursor.trace(), cursor.buffers(), cursor.pixelHistory(2, 5), 2, 5));
    QVERIFY2(text.find("Pixel (2, 5), centre (2.5, 5.5). 2 polygon(s) covered it up to this step; "
                       "it shows polygon 0 at depth 2.5") == 0,
             text.c_str());
    QVERIFY2(text.find("\n1: polygon = 0, z at the centre = 2.5, z-buffer held = ") !=
                 std::string::npos,
             text.c_str());
    QVERIFY2(text.find("depth test = written, and shown\n") != std::string::npos, text.c_str());
    QVERIFY2(text.find("\n2: polygon = 1, z at the centre = 5, z-buffer held = 2.5, depth test = "
                       "not written: 5 is not < 2.5\n") != std::string::npos,
             text.c_str());
    // (7, 8): the second writes 5 over 7.5 and is shown; the first was written, then covered.
    const std::string covered = explanationText(
        depthTestExplanation(cursor.trace(), cursor.buffers(), cursor.pixelHistory(7, 8), 7, 8));
    QVERIFY2(covered.find("depth test = written, later covered\n2: polygon = 1, z at the centre = "
                          "5, z-buffer held = 7.5, depth test = written, and shown") !=
                 std::string::npos,
             covered.c_str());
    // Before any polygon is drawn nothing has covered it.
    cursor.seek(0);
    const std::string empty = explanationText(
        depthTestExplanation(cursor.trace(), cursor.buffers(), cursor.pixelHistory(2, 5), 2, 5));
    QVERIFY2(empty.find("No polygon has covered it up to this step: depth +inf, no owner (-1)") !=
                 std::string::npos,
             empty.c_str());
}

void TestZBuffer::equalDepthKeepsTheFirst()
{
    // Write only where z < depth: a second polygon at exactly the same depth loses.
    auto scene = std::make_shared<Scene>();
    scene->addPolygon({{0, 0, 3}, {0, 4, 3}, {4, 4, 3}}, {255, 0, 0});
    scene->addPolygon({{0, 0, 3}, {0, 4, 3}, {4, 4, 3}}, {0, 255, 0});
    Settings settings;
    settings.width = settings.height = 4;
    settings.fit = false;
    const auto trace = run(scene, settings);
    QCOMPARE(trace->polygons[0].pixelsFinal, trace->polygons[0].pixelsDrawn);
    QCOMPARE(trace->polygons[1].pixelsDrawn, 0u);
}

void TestZBuffer::fourAtATimeMatchesOneAtATime()
{
    // Rows of every length from 0 to 37 pixels and every start, over a z-buffer partly empty,
    // partly drawn nearer or farther: the four-lane row gives the z-buffer, the count and the
    // pixels each owner loses that the lecture's pixel loop written out here gives.
    std::mt19937 random(7);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const int width = 48;
    const float empty = std::numeric_limits<float>::infinity();
    for (int trial = 0; trial < 3000; ++trial) {
        FrameBuffer fast, slow;
        fast.reset(width, 1, false);
        for (int x = 0; x < width; ++x)
            if (unit(random) < 0.6) {
                fast.depth[x] = static_cast<float>(100.0 * unit(random));
                fast.owner[x] = static_cast<int32_t>(random() % 5);
            }
        slow = fast;
        EdgeRow row;
        row.y = 0;
        row.xL = 40.0 * unit(random) - 2.0;
        row.xR = row.xL + 40.0 * unit(random);
        row.zL = 100.0 * unit(random);
        row.zR = 100.0 * unit(random);
        const PixelSpan covered = coveredPixels(row, width);
        const double dzdx = (row.zR - row.zL) / (row.xR - row.xL);
        std::vector<uint32_t> lostFast(5, 0), lostSlow(5, 0);
        const uint32_t drawnFast =
            flatRow<true>(9, row, covered, dzdx, fast,
                          [&](int32_t previous, uint32_t pixels) { lostFast[previous] += pixels; });
        uint32_t drawnSlow = 0;
        for (int x = covered.first; x < covered.end; ++x) {
            const float z = static_cast<float>(row.zL + ((x + 0.5) - row.xL) * dzdx);
            if (z < slow.depth[x]) {
                if (slow.depth[x] != empty)
                    ++lostSlow[slow.owner[x]];
                slow.depth[x] = z;
                slow.owner[x] = 9;
                ++drawnSlow;
            }
        }
        QCOMPARE(drawnFast, drawnSlow);
        QCOMPARE(lostFast, lostSlow);
        QVERIFY2(fast.depth == slow.depth && fast.owner == slow.owner,
                 qPrintable(QString("trial %1: xL %2, span %3..%4")
                                .arg(trial)
                                .arg(row.xL)
                                .arg(covered.first)
                                .arg(covered.end)));
    }
}

QTEST_APPLESS_MAIN(TestZBuffer)
#include "tst_zbuffer.moc"
