// Mistakes on purpose: each changes exactly what a student's renderer with it would.
#include "cursor.h"
#include "edgelist.h"
#include "explanation.h"
#include "pipeline.h"

#include <QTest>

#include <cmath>

using namespace pipestep;

namespace {
// Lesson 7's pair: two triangles in the plane z = x sharing the edge from (1, 1) to (10, 9).
// On row 4 (y + 0.5 = 4.5) the edge is at x = 1 + 9 (3.5 / 8) = 4.9375; polygon 0 runs from
// xL = 1, polygon 1 to xR = 11 - 3.5 / 8 = 10.5625.
std::shared_ptr<const Trace> pair(Mistakes mistakes)
{
    auto scene = std::make_shared<Scene>();
    scene->addPolygon({{1, 1, 1}, {1, 9, 1}, {10, 9, 10}}, {230, 120, 40});
    scene->addPolygon({{1, 1, 1}, {10, 9, 10}, {11, 1, 11}}, {60, 140, 230});
    scene->lights.push_back(Light{});
    Settings settings;
    settings.width = 12;
    settings.height = 10;
    settings.fit = false;
    settings.mistakes = mistakes;
    return run(scene, settings);
}

size_t at(int x, int y)
{
    return static_cast<size_t>(y) * 12 + x;
}
} // namespace

class TestMistakes : public QObject {
    Q_OBJECT
private slots:
    void namesReadBack();
    void spansOfOneRow();
    void roundedSpansWriteTheSharedEdgeTwice();
    void truncatedSpansLeaveACrack();
    void slideNzCullsOnNy();
};

void TestMistakes::namesReadBack()
{
    for (const MistakeInfo& info : mistakeTable())
        QCOMPARE(mistakeNamed(info.name), std::optional(info.mistake));
    QVERIFY(!mistakeNamed("cull-sine"));
    QCOMPARE(mistakesText(mistakeBit(Mistake::SlideNz) | mistakeBit(Mistake::RoundedSpans)),
             std::string("rounded-spans, slide-nz"));
}

void TestMistakes::spansOfOneRow()
{
    EdgeRow row;
    row.xL = 1.0;
    row.xR = 4.9375;
    // Centres 1.5 .. 4.5 are in [1, 4.9375): 1 to 4.
    QCOMPARE(coveredPixels(row, 12).first, 1);
    QCOMPARE(coveredPixels(row, 12).end, 5);
    // round(1) = 1 to round(4.9375) = 5, both drawn.
    QCOMPARE(coveredPixels(row, 12, SpanRule::Rounded).first, 1);
    QCOMPARE(coveredPixels(row, 12, SpanRule::Rounded).end, 6);
    // ceil(1) = 1 up to (int) 4.9375 = 4, not drawn.
    QCOMPARE(coveredPixels(row, 12, SpanRule::Cut).first, 1);
    QCOMPARE(coveredPixels(row, 12, SpanRule::Cut).end, 4);
    // An empty row of the lecture's rule is a whisker when rounded.
    row.xL = 3.2;
    row.xR = 3.3;
    QCOMPARE(coveredPixels(row, 12).count(), 0);
    QCOMPARE(coveredPixels(row, 12, SpanRule::Rounded).count(), 1);
    QCOMPARE(coveredPixels(row, 12, SpanRule::Cut).count(), 0);
    // Kept in the window.
    row.xL = -3.6;
    row.xR = 40.0;
    QCOMPARE(coveredPixels(row, 12, SpanRule::Rounded).first, 0);
    QCOMPARE(coveredPixels(row, 12, SpanRule::Rounded).end, 12);
}

void TestMistakes::roundedSpansWriteTheSharedEdgeTwice()
{
    // The lecture's rule: pixel 4 of row 4 is polygon 0's (centre 4.5 < 4.9375), pixel 5
    // polygon 1's, each tried once.
    Cursor right(pair(0));
    right.seek(right.stepCount() - 1);
    QCOMPARE(right.pixelHistory(4, 4).attempts.size(), size_t(1));
    QCOMPARE(right.pixelHistory(5, 4).attempts.size(), size_t(1));
    QCOMPARE(right.buffers().owner[at(5, 4)], 1);
    // Rounded: polygon 0 draws 1 to 5 and polygon 1 5 to 11 (round(10.5625) = 11): pixel 5 is
    // tried twice. Both lie in z = x, so the second meets its own z, 5.5, and is not written.
    Cursor rounded(pair(mistakeBit(Mistake::RoundedSpans)));
    rounded.seek(rounded.stepCount() - 1);
    const PixelHistory twice = rounded.pixelHistory(5, 4);
    QCOMPARE(twice.attempts.size(), size_t(2));
    QCOMPARE(twice.attempts[0].polygon, 0);
    QCOMPARE(twice.attempts[1].polygon, 1);
    QVERIFY(!twice.attempts[1].passed);
    QCOMPARE(rounded.buffers().owner[at(5, 4)], 0);
    // And a whisker past the lecture's right end: pixel 11, centre 11.5 > 10.5625.
    QCOMPARE(right.buffers().owner[at(11, 4)], -1);
    QCOMPARE(rounded.buffers().owner[at(11, 4)], 1);
    QCOMPARE(rounded.trace().settings.mistakes, mistakeBit(Mistake::RoundedSpans));
    // Explained, the run says first that it is mistaken; the lecture's says nothing of it.
    QVERIFY(explanationText(inputExplanation(rounded.trace()))
                .find("A mistake on purpose, rounded-spans: for (x = round(xL);") !=
            std::string::npos);
    QVERIFY(explanationText(inputExplanation(right.trace())).find("mistake") == std::string::npos);
}

void TestMistakes::truncatedSpansLeaveACrack()
{
    // Cut: polygon 0 draws 1 to 3 (up to (int) 4.9375 = 4), polygon 1 from ceil(4.9375) = 5 to
    // 9: pixel 4, on the shared edge, is drawn by neither.
    Cursor cut(pair(mistakeBit(Mistake::TruncatedSpans)));
    cut.seek(cut.stepCount() - 1);
    QCOMPARE(cut.pixelHistory(4, 4).attempts.size(), size_t(0));
    QCOMPARE(cut.buffers().owner[at(4, 4)], -1);
    QCOMPARE(cut.buffers().owner[at(3, 4)], 0);
    QCOMPARE(cut.buffers().owner[at(5, 4)], 1);
    QCOMPARE(cut.buffers().owner[at(10, 4)], -1); // 10.5625 cut to 10, not drawn
    // Every row has its crack where the edge is not at a whole x: more pixels are empty than
    // under the lecture's rule.
    const auto empty = [](const Trace& t) {
        return std::count(t.finalBuffers.owner.begin(), t.finalBuffers.owner.end(), -1);
    };
    QVERIFY(empty(cut.trace()) > empty(*pair(0)));
}

void TestMistakes::slideNzCullsOnNy()
{
    // n = (v2 - v1) x (v3 - v2), worked by hand:
    // polygon 0: a = (10, 0, 0), b = (-10, 10, 10): n = (0, -100, 100). n.z > 0: the lecture
    //   culls it; n.y < 0: the slide's 'nz' keeps it.
    // polygon 1: a = (0, 10, 10), b = (10, -10, -10): n = (0, 100, -100). n.z < 0: kept;
    //   n.y > 0: the slide culls it.
    auto scene = std::make_shared<Scene>();
    scene->addPolygon({{0, 0, 0}, {10, 0, 0}, {0, 10, 10}}, {200, 200, 200});
    scene->addPolygon({{0, 0, 0}, {0, 10, 10}, {10, 0, 0}}, {200, 200, 200});
    scene->lights.push_back(Light{});
    Settings settings;
    settings.width = 20;
    settings.height = 20;
    settings.fit = false;
    const auto lecture = run(scene, settings);
    settings.mistakes = mistakeBit(Mistake::SlideNz);
    const auto slide = run(scene, settings);
    QVERIFY(lecture && slide);
    QCOMPARE(lecture->polygons[0].status, PolygonStatus::Culled);
    QCOMPARE(lecture->polygons[1].status, PolygonStatus::Visible);
    QCOMPARE(slide->polygons[0].status, PolygonStatus::Visible);
    QCOMPARE(slide->polygons[1].status, PolygonStatus::Culled);
    QCOMPARE(slide->statusReason(1), std::string("culled (slide-nz mistake): n.y = 100 > 0"));
    QCOMPARE(slide->statusReason(0), std::string("visible (slide-nz mistake): n.y = -100 <= 0"));

    // cull-sign: the test the wrong way round, n.z < 0, keeps polygon 0 and culls polygon 1.
    settings.mistakes = mistakeBit(Mistake::CullSign);
    const auto sign = run(scene, settings);
    QCOMPARE(sign->polygons[0].status, PolygonStatus::Visible);
    QCOMPARE(sign->polygons[1].status, PolygonStatus::Culled);
    QCOMPARE(sign->statusReason(1), std::string("culled (cull-sign mistake): n.z = -100 < 0"));
    QCOMPARE(sign->statusReason(0), std::string("visible (cull-sign mistake): n.z = 100 >= 0"));
    // no-cull: both drawn, the facing never tested.
    settings.mistakes = mistakeBit(Mistake::NoCull);
    const auto none = run(scene, settings);
    QCOMPARE(none->polygons[0].status, PolygonStatus::Visible);
    QCOMPARE(none->polygons[1].status, PolygonStatus::Visible);
    QCOMPARE(none->statusReason(0),
             std::string("visible (no-cull mistake): n.z = 100, not tested"));
}

QTEST_MAIN(TestMistakes)
#include "tst_mistakes.moc"
