// SPDX-License-Identifier: MIT
// Stage 3 on triangles drawn by hand on the y-down screen (x right, y down, z away).
#include "cull.h"
#include "explanation.h"
#include "pipeline.h"

#include <QTest>

using namespace pipestep;

Q_DECLARE_METATYPE(pipestep::PolygonStatus)

class TestCull : public QObject {
    Q_OBJECT
private slots:
    void theNormalAndTheDecisionAreWorkedOut();
    void normalIsTheLecturesCrossProduct();
    void decisions_data();
    void decisions();
    void reasonsGiveTheDecidingNumbers();
    void nComesFromTheFirstThreeCornersNotOnALine();
    void areaIsTheWholePolygons();
    void theDecisionIsTheSameAtAnyScale();
};

void TestCull::normalIsTheLecturesCrossProduct()
{
    // (v2 - v1) = (0, 100, 0), (v3 - v2) = (100, 0, 0):
    // n = (100*0 - 0*0, 0*100 - 0*0, 0*0 - 100*100) = (0, 0, -10000).
    QCOMPARE(polygonNormal({100, 100, 0}, {100, 200, 0}, {200, 200, 0}), glm::dvec3(0, 0, -10000));
    // A tilted one: (v2 - v1) = (1, 0, 2), (v3 - v2) = (0, 1, 3):
    // n = (0*3 - 2*1, 2*0 - 1*3, 1*1 - 0*0) = (-2, -3, 1).
    QCOMPARE(polygonNormal({0, 0, 0}, {1, 0, 2}, {1, 1, 5}), glm::dvec3(-2, -3, 1));
}

void TestCull::decisions_data()
{
    QTest::addColumn<glm::dvec3>("v1");
    QTest::addColumn<glm::dvec3>("v2");
    QTest::addColumn<glm::dvec3>("v3");
    QTest::addColumn<PolygonStatus>("expected");

    // Top-left, bottom-left, bottom-right: anticlockwise as the viewer sees the screen.
    QTest::newRow("anticlockwise on screen faces the viewer")
        << glm::dvec3(100, 100, 0) << glm::dvec3(100, 200, 0) << glm::dvec3(200, 200, 0)
        << PolygonStatus::Visible;
    QTest::newRow("clockwise on screen faces away (n.z = +10000)")
        << glm::dvec3(100, 100, 0) << glm::dvec3(200, 200, 0) << glm::dvec3(100, 200, 0)
        << PolygonStatus::Culled;
    QTest::newRow("depth does not change the decision")
        << glm::dvec3(100, 100, 50) << glm::dvec3(100, 200, -20) << glm::dvec3(200, 200, 90)
        << PolygonStatus::Visible;
    QTest::newRow("edge-on: the three points on one line")
        << glm::dvec3(0, 0, 0) << glm::dvec3(10, 10, 0) << glm::dvec3(20, 20, 0)
        << PolygonStatus::Degenerate;
    QTest::newRow("two vertices the same") << glm::dvec3(5, 5, 1) << glm::dvec3(5, 5, 1)
                                           << glm::dvec3(20, 20, 0) << PolygonStatus::Degenerate;
    // n = (0,0,50) x (20,20,0) = (-1000, 1000, 0): n.z = 0 is not > 0, and the polygon has
    // area in space, so it stays; on screen it is a line and covers no pixel centre.
    QTest::newRow("seen exactly edge-on: n.z = 0 is kept")
        << glm::dvec3(10, 10, 0) << glm::dvec3(10, 10, 50) << glm::dvec3(30, 30, 50)
        << PolygonStatus::Visible;
    QTest::newRow("tiny but real: |n| = 1e-6 against 1e-6 x 1e-6 bound")
        << glm::dvec3(0, 0, 0) << glm::dvec3(0, 0.001f, 0) << glm::dvec3(0.001f, 0.001f, 0)
        << PolygonStatus::Visible;
    // n = (100,0,0) x (100,0.1,0) = (0,0,10): |n| = 10 against 1e-6 * 100 * 100 = 0.01.
    QTest::newRow("a sliver 0.1 high across 200 pixels still has area")
        << glm::dvec3(0, 0, 0) << glm::dvec3(100, 0, 0) << glm::dvec3(200, 0.1f, 0)
        << PolygonStatus::Culled;
    QTest::newRow("degenerate is checked before culling")
        << glm::dvec3(700, 10, 0) << glm::dvec3(700, 10, 0) << glm::dvec3(650, 20, 0)
        << PolygonStatus::Degenerate;
    QTest::newRow("culled is checked before clipping")
        << glm::dvec3(700, 100, 0) << glm::dvec3(800, 200, 0) << glm::dvec3(700, 200, 0)
        << PolygonStatus::Culled;
    QTest::newRow("right of a 600-wide window is clipped")
        << glm::dvec3(700, 100, 0) << glm::dvec3(700, 200, 0) << glm::dvec3(800, 200, 0)
        << PolygonStatus::Clipped;
    QTest::newRow("above the window is clipped")
        << glm::dvec3(10, -90, 0) << glm::dvec3(10, -10, 0) << glm::dvec3(90, -10, 0)
        << PolygonStatus::Clipped;
    QTest::newRow("touching x = 0 from outside has no area inside")
        << glm::dvec3(-50, 10, 0) << glm::dvec3(-50, 90, 0) << glm::dvec3(0, 90, 0)
        << PolygonStatus::Clipped;
    QTest::newRow("partly inside stays visible")
        << glm::dvec3(550, 100, 0) << glm::dvec3(550, 200, 0) << glm::dvec3(650, 200, 0)
        << PolygonStatus::Visible;
}

void TestCull::decisions()
{
    QFETCH(glm::dvec3, v1);
    QFETCH(glm::dvec3, v2);
    QFETCH(glm::dvec3, v3);
    QFETCH(PolygonStatus, expected);
    const glm::dvec3 screen[] = {v1, v2, v3};
    const uint32_t corners[] = {0, 1, 2};
    glm::dvec3 normal;
    const PolygonStatus status = classifyPolygon({screen, corners, 3}, 600, 600, normal);
    QCOMPARE(statusName(status), statusName(expected));
}

void TestCull::reasonsGiveTheDecidingNumbers()
{
    auto scene = std::make_shared<Scene>();
    scene->addPolygon({{100, 100, 0}, {100, 200, 0}, {200, 200, 0}}, {255, 0, 0});
    scene->addPolygon({{100, 100, 0}, {200, 200, 0}, {100, 200, 0}}, {255, 0, 0});
    scene->addPolygon({{0, 0, 0}, {10, 10, 0}, {20, 20, 0}}, {255, 0, 0});
    scene->addPolygon({{700, 100, 0}, {700, 200, 0}, {800, 200, 0}}, {255, 0, 0});
    // Tilted away: (v2 - v1) = (100, 100, 100), (v3 - v2) = (-100, 0, -100) gives
    // n = (-10000, 0, 10000).
    scene->addPolygon({{100, 100, 0}, {200, 200, 100}, {100, 200, 0}}, {255, 0, 0});
    scene->lights.push_back(Light{});
    Settings settings;
    settings.fit = false;
    const auto trace = run(scene, settings);
    // Fit off: n of the first is (0, 100, 0) x (100, 0, 0) = (0, 0, -10000).
    QCOMPARE(trace->statusReason(0), std::string("visible: n.z = -10000 <= 0"));
    QCOMPARE(trace->statusReason(1), std::string("culled: n.z = 10000 > 0"));
    QVERIFY(trace->statusReason(2).starts_with("degenerate: |n| = 0 <= 1e-6"));
    QCOMPARE(trace->statusReason(3),
             std::string("clipped: x 700 to 800, y 100 to 200, wholly outside the 600x600 window"));
    QCOMPARE(trace->statusReason(4), std::string("culled: n.z = 10000 > 0"));
    QCOMPARE(trace->statusCount(PolygonStatus::Visible), 1);
    QCOMPARE(trace->statusCount(PolygonStatus::Culled), 2);
    QCOMPARE(trace->statusCount(PolygonStatus::Degenerate), 1);
    QCOMPARE(trace->statusCount(PolygonStatus::Clipped), 1);
}

void TestCull::theNormalAndTheDecisionAreWorkedOut()
{
    // Fit off: v1 (0, 0, 0), v2 (0, 10, 0), v3 (10, 10, 0). a = (0, 10, 0), b = (10, 0, 0):
    // n = (10 x 0 - 0 x 0, 0 x 10 - 0 x 0, 0 x 0 - 10 x 10) = (0, 0, -100), |n| = 100,
    // n^ = (0, 0, -1): n.z <= 0, visible.
    auto scene = std::make_shared<Scene>();
    scene->addPolygon({{0, 0, 0}, {0, 10, 0}, {10, 10, 0}}, {200, 200, 200});
    Settings settings;
    settings.fit = false;
    const auto trace = run(scene, settings);
    const std::string text = explanationText(normalExplanation(*trace, 0));
    for (const char* line :
         {"a = v2 - v1 = (0.0000, 10.0000, 0.0000), b = v3 - v2 = (10.0000, 0.0000, 0.0000)\n",
          "= (0.0000, 0.0000, -100.0000)\n",
          "n.z = a_x b_y - a_y b_x = 0.0000 \u00d7 0.0000 - 10.0000 \u00d7 10.0000 = -100.0000\n",
          "|n| = 100.0000, n^ = n / |n| = (0.0000, 0.0000, -1.0000)\n",
          "visible: n.z = -100 <= 0\n"})
        QVERIFY2(text.find(line) != std::string::npos, text.c_str());
}

void TestCull::nComesFromTheFirstThreeCornersNotOnALine()
{
    // A rectangle 200 x 100 drawn anticlockwise on screen, with a corner v2 half way along its
    // first side: v1, v2, v3 are on one line, so n is the lecture's from v2, v3, v4:
    // a = v3 - v2 = (0, 50, 0), b = v4 - v3 = (200, 0, 0),
    // n = (50 x 0 - 0 x 0, 0 x 200 - 0 x 0, 0 x 0 - 50 x 200) = (0, 0, -10000): visible.
    auto scene = std::make_shared<Scene>();
    scene->addPolygon({{100, 100, 0}, {100, 150, 0}, {100, 200, 0}, {300, 200, 0}, {300, 100, 0}},
                      {255, 0, 0});
    scene->lights.push_back(Light{});
    Settings settings;
    settings.fit = false;
    const auto trace = run(scene, settings);
    QCOMPARE(statusName(trace->polygons[0].status), std::string("visible"));
    QCOMPARE(trace->polygons[0].normal, glm::dvec3(0, 0, -10000));
    QCOMPARE(trace->statusReason(0), std::string("visible: n.z = -10000 <= 0"));
    const std::string text = explanationText(normalExplanation(*trace, 0));
    for (const char* line : {"v1 to v3 lie on one line, so n is taken from v2, v3 and v4, the "
                             "first three corners in turn that do not:\n",
                             "a = v3 - v2 = (0.0000, 50.0000, 0.0000), b = v4 - v3 = (200.0000, "
                             "0.0000, 0.0000)\n"})
        QVERIFY2(text.find(line) != std::string::npos, text.c_str());
}

void TestCull::areaIsTheWholePolygons()
{
    // Four corners on one line: no area though v2 - v1 is not zero. Twice its area is 0; its
    // two longest edges are 30 (v4 back to v1) and 10, so the bound is 1e-6 x 300 = 0.0003.
    const glm::dvec3 line[] = {{0, 0, 0}, {10, 0, 0}, {20, 0, 0}, {30, 0, 0}};
    const uint32_t corners[] = {0, 1, 2, 3};
    QVERIFY(isDegenerate({line, corners, 4}));
    auto scene = std::make_shared<Scene>();
    scene->addPolygon({line[0], line[1], line[2], line[3]}, {255, 0, 0});
    Settings settings;
    settings.fit = false;
    const auto trace = run(scene, settings);
    QCOMPARE(trace->statusReason(0),
             std::string("degenerate: twice its area (Newell's |N|) = 0 <= 1e-6 times its two "
                         "longest edges = 0.0003"));
    // The same line with one corner 5 off it: area, and a normal from v2 v3 v4.
    const glm::dvec3 bent[] = {{0, 0, 0}, {10, 0, 0}, {20, 0, 0}, {30, 5, 0}};
    QVERIFY(!isDegenerate({bent, corners, 4}));
    QCOMPARE(lectureNormal({bent, corners, 4}).from, 1);
}

void TestCull::theDecisionIsTheSameAtAnyScale()
{
    // The squares of a triangle 1e-300 across underflow a double; the test scales first, so a
    // triangle decides as the same one of size 1 does.
    for (const double scale : {1.0, 1e-300, 1e-150, 1e12}) {
        const glm::dvec3 real[] = {glm::dvec3(0, 0, 0) * scale, glm::dvec3(0, 1, 0) * scale,
                                   glm::dvec3(1, 1, 0) * scale};
        const glm::dvec3 flat[] = {glm::dvec3(0, 0, 0) * scale, glm::dvec3(1, 1, 0) * scale,
                                   glm::dvec3(2, 2, 0) * scale};
        const uint32_t corners[] = {0, 1, 2};
        QVERIFY2(!isDegenerate({real, corners, 3}), qPrintable(QString::number(scale)));
        QVERIFY2(isDegenerate({flat, corners, 3}), qPrintable(QString::number(scale)));
        const glm::dvec3 quad[] = {real[0], real[1], real[2], glm::dvec3(1, 0, 0) * scale};
        const uint32_t four[] = {0, 1, 2, 3};
        QVERIFY2(!isDegenerate({quad, four, 4}), qPrintable(QString::number(scale)));
    }
}

QTEST_APPLESS_MAIN(TestCull)
#include "tst_cull.moc"
