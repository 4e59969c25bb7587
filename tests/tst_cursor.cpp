// SPDX-License-Identifier: MIT
// The timeline of a small hand-made run, step by step in every granularity and direction.
#include "cursor.h"
#include "pipeline.h"

#include <QTest>

using namespace pipestep;

namespace {
// p0: rows 0..3; p1 faces away; p2 is too thin to reach a pixel centre (ymin 5.6, ymax 5.9);
// p3: rows 6 and 7. Steps: 0 Input, 1 Transform, 2 Fit, 3 Cull,
// p0: 4 Shade, 5 Edge list, 6..9 Z-buffer rows 0..3; p2: 10, 11, 12 (no row);
// p3: 13, 14, 15..16 rows 6..7; 17 Image.
std::shared_ptr<const Trace> smallRun()
{
    auto scene = std::make_shared<Scene>();
    scene->addPolygon({{0, 0, 1}, {0, 4, 1}, {4, 4, 1}}, {255, 0, 0});
    scene->addPolygon({{0, 0, 1}, {4, 4, 1}, {0, 4, 1}}, {255, 0, 0});
    scene->addPolygon({{5, 5.6f, 1}, {5, 5.9f, 1}, {6, 5.9f, 1}}, {0, 255, 0});
    scene->addPolygon({{0, 6, 1}, {0, 8, 1}, {3, 8, 1}}, {0, 0, 255});
    scene->lights.push_back(Light{});
    Settings settings;
    settings.width = settings.height = 10;
    settings.fit = false;
    return run(scene, settings);
}

std::vector<int64_t> walk(Cursor cursor, Granularity g, bool forward)
{
    std::vector<int64_t> visited{cursor.index()};
    while (forward ? cursor.stepForward(g) : cursor.stepBack(g))
        visited.push_back(cursor.index());
    return visited;
}

using Steps = std::vector<int64_t>;
} // namespace

class TestCursor : public QObject {
    Q_OBJECT
private slots:
    void aStepIsNamedAsTheLectureNamesIt();
    void stepCount();
    void stepsDecode();
    void indexOfIsTheInverse();
    void byScanline();
    void byStage();
    void byPolygon();
    void fromTheMiddleOfAPolygon();
    void logPositions();
    void seekClamps();
    void edgeListOfAPolygon();
    void allCulledRunHasNoLoop();
    void nearestStepInAnotherRun();
};

void TestCursor::stepCount()
{
    const auto trace = smallRun();
    QCOMPARE(trace->stepCount, int64_t(18));
    QCOMPARE(trace->visiblePolygons, std::vector<int32_t>({0, 2, 3}));
}

void TestCursor::stepsDecode()
{
    const auto t = smallRun();
    QCOMPARE(Cursor::stepAt(*t, 0), Step{Stage::Input});
    QCOMPARE(Cursor::stepAt(*t, 3), Step{Stage::Cull});
    QCOMPARE(Cursor::stepAt(*t, 4), (Step{Stage::Shade, 0}));
    QCOMPARE(Cursor::stepAt(*t, 5), (Step{Stage::EdgeList, 0}));
    QCOMPARE(Cursor::stepAt(*t, 6), (Step{Stage::ZBuffer, 0, 0}));
    QCOMPARE(Cursor::stepAt(*t, 7), (Step{Stage::ZBuffer, 0, 1}));
    QCOMPARE(Cursor::stepAt(*t, 10), (Step{Stage::Shade, 2}));
    QCOMPARE(Cursor::stepAt(*t, 12), (Step{Stage::ZBuffer, 2, -1}));
    QCOMPARE(Cursor::stepAt(*t, 15), (Step{Stage::ZBuffer, 3, 6}));
    QCOMPARE(Cursor::stepAt(*t, 16), (Step{Stage::ZBuffer, 3, 7}));
    QCOMPARE(Cursor::stepAt(*t, 17), Step{Stage::Image});
}

void TestCursor::indexOfIsTheInverse()
{
    const auto t = smallRun();
    for (int64_t i = 0; i < t->stepCount; ++i)
        QCOMPARE(Cursor::indexOf(*t, Cursor::stepAt(*t, i)), i);
    QCOMPARE(Cursor::indexOf(*t, {Stage::Shade, 1}), int64_t(-1));      // culled: not in the loop
    QCOMPARE(Cursor::indexOf(*t, {Stage::ZBuffer, 0, -1}), int64_t(9)); // the whole polygon
    QCOMPARE(Cursor::indexOf(*t, {Stage::ZBuffer, 0, 5}), int64_t(-1)); // not one of its rows
}

void TestCursor::byScanline()
{
    Cursor cursor(smallRun());
    Steps all(18);
    std::iota(all.begin(), all.end(), 0);
    QCOMPARE(walk(cursor, Granularity::Scanline, true), all);
    cursor.seek(17);
    std::reverse(all.begin(), all.end());
    QCOMPARE(walk(cursor, Granularity::Scanline, false), all);
}

void TestCursor::byStage()
{
    // A polygon's z-buffer is one stage: stepping by stage lands on it complete.
    Cursor cursor(smallRun());
    QCOMPARE(walk(cursor, Granularity::Stage, true),
             Steps({0, 1, 2, 3, 4, 5, 9, 10, 11, 12, 13, 14, 16, 17}));
    cursor.seek(17);
    QCOMPARE(walk(cursor, Granularity::Stage, false),
             Steps({17, 16, 14, 13, 12, 11, 10, 9, 5, 4, 3, 2, 1, 0}));
}

void TestCursor::byPolygon()
{
    // Before the loop a polygon step is a stage step; in it, each step finishes a polygon.
    Cursor cursor(smallRun());
    QCOMPARE(walk(cursor, Granularity::Polygon, true), Steps({0, 1, 2, 3, 9, 12, 16, 17}));
    cursor.seek(17);
    QCOMPARE(walk(cursor, Granularity::Polygon, false), Steps({17, 16, 12, 9, 3, 2, 1, 0}));
}

void TestCursor::fromTheMiddleOfAPolygon()
{
    Cursor cursor(smallRun());
    cursor.seek(7); // p0, row 1
    QVERIFY(cursor.stepForward(Granularity::Stage));
    QCOMPARE(cursor.index(), int64_t(9)); // finish the z-buffer of p0
    cursor.seek(7);
    QVERIFY(cursor.stepBack(Granularity::Stage));
    QCOMPARE(cursor.index(), int64_t(5)); // back to its edge list
    cursor.seek(7);
    QVERIFY(cursor.stepForward(Granularity::Polygon));
    QCOMPARE(cursor.index(), int64_t(9));
    cursor.seek(7);
    QVERIFY(cursor.stepBack(Granularity::Polygon));
    QCOMPARE(cursor.index(), int64_t(3)); // before the first polygon: the cull stage
    cursor.seek(14);
    QVERIFY(cursor.stepBack(Granularity::Polygon));
    QCOMPARE(cursor.index(), int64_t(12)); // the end of p2
}

void TestCursor::logPositions()
{
    // p0 covers x < y on rows 0..3: 0, 1, 2, 3 pixels. p3's right edge runs from (0,6) to
    // (3,8): x = 0.75 on row 6 (one pixel), 2.25 on row 7 (two).
    const auto t = smallRun();
    QCOMPARE(t->log.size(), size_t(9));
    const std::vector<std::pair<int64_t, size_t>> expected = {{3, 0},  {4, 0},  {6, 0},  {7, 1},
                                                              {8, 3},  {9, 6},  {12, 6}, {13, 6},
                                                              {15, 7}, {16, 9}, {17, 9}};
    for (auto [index, position] : expected)
        QCOMPARE(Cursor::logPositionAt(*t, index), position);
    Cursor cursor(t);
    cursor.seek(8);
    QCOMPARE(cursor.pixelsDrawnSoFar(0), 3u);
    QCOMPARE(cursor.pixelsOwned()[0], 3u);
    QCOMPARE(cursor.pixelsDrawnSoFar(3), 0u);
}

void TestCursor::seekClamps()
{
    Cursor cursor(smallRun());
    cursor.seek(-5);
    QCOMPARE(cursor.index(), int64_t(0));
    QVERIFY(!cursor.stepBack(Granularity::Scanline));
    cursor.seek(1000);
    QCOMPARE(cursor.index(), int64_t(17));
    QVERIFY(cursor.atEnd());
    QVERIFY(!cursor.stepForward(Granularity::Stage));
}

void TestCursor::edgeListOfAPolygon()
{
    Cursor cursor(smallRun());
    const auto rows = cursor.edgeList(3);
    QCOMPARE(rows.size(), size_t(2));
    QCOMPARE(rows[0].y, 6);
    QCOMPARE(rows[0].xR, 0.75f);
    QCOMPARE(rows[1].xR, 2.25f);
    QVERIFY(cursor.edgeList(2).empty());
}

void TestCursor::allCulledRunHasNoLoop()
{
    auto scene = std::make_shared<Scene>();
    scene->addPolygon({{0, 0, 1}, {4, 4, 1}, {0, 4, 1}}, {255, 0, 0});
    const auto t = run(scene, Settings());
    QCOMPARE(t->stepCount, int64_t(5));
    Cursor cursor(t);
    QCOMPARE(walk(cursor, Granularity::Polygon, true), Steps({0, 1, 2, 3, 4}));
    QCOMPARE(walk(cursor, Granularity::Stage, true), Steps({0, 1, 2, 3, 4}));
    cursor.seek(4);
    QCOMPARE(walk(cursor, Granularity::Polygon, false), Steps({4, 3, 2, 1, 0}));
}

void TestCursor::nearestStepInAnotherRun()
{
    const auto t = smallRun();
    // The same polygon, stage and scanline where they still exist.
    QCOMPARE(Cursor::nearestIndex(*t, {Stage::ZBuffer, 3, 7}), int64_t(16));
    QCOMPARE(Cursor::nearestIndex(*t, {Stage::EdgeList, 2}), int64_t(11));
    // A scanline beyond the polygon's rows is brought inside them.
    QCOMPARE(Cursor::nearestIndex(*t, {Stage::ZBuffer, 0, 40}), int64_t(9));
    QCOMPARE(Cursor::nearestIndex(*t, {Stage::ZBuffer, 2, 5}), int64_t(12)); // p2 has no row
    // Polygon 1 is culled in this run: the state after polygon 0, the end of its z-buffer.
    QCOMPARE(Cursor::nearestIndex(*t, {Stage::Shade, 1}), int64_t(9));
    QCOMPARE(Cursor::nearestIndex(*t, {Stage::Fit}), int64_t(2));
    QCOMPARE(Cursor::nearestIndex(*t, {Stage::Image}), int64_t(17));
    QCOMPARE(Cursor::indexAfterPolygons(*t, 0), int64_t(3));
    QCOMPARE(Cursor::indexAfterPolygons(*t, 3), int64_t(12));
    QCOMPARE(Cursor::indexAfterPolygons(*t, 4), int64_t(17));
}

void TestCursor::aStepIsNamedAsTheLectureNamesIt()
{
    QCOMPARE(stepTitle({Stage::Cull}), std::string("Cull"));
    QCOMPARE(stepTitle({Stage::Shade, 4}), std::string("Shade, polygon 4"));
    QCOMPARE(stepTitle({Stage::ZBuffer, 3, 7}), std::string("Z-buffer, polygon 3, scanline 7"));
    QCOMPARE(stepTitle({Stage::EdgeList, 0}), std::string("Edge list, polygon 0"));
}

QTEST_APPLESS_MAIN(TestCursor)
#include "tst_cursor.moc"
