// SPDX-License-Identifier: MIT
// Mistakes on purpose: each changes exactly what a student's renderer with it would.
#include "cursor.h"
#include "edgelist.h"
#include "explanation.h"
#include "pipeline.h"
#include "runrules.h"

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
    void lightNotRotatedStaysAsTheFileGaveIt();
    void lightTranslatedMovesWithTheFit();
    void lightNotNormalisedScalesTheCosine();
    void lightReversedShinesFromBehind();
    void normalReversedTurnsCullAndShading();
    void normalNotNormalisedScalesTheCosine();
    void clampBeforeReflectance();
    void depthReversedKeepsTheFarthest();
    void depthStartsAtZeroDrawsOnlyNegativeZ();
    void lastRowDrawnAddsTheBottom();
    void yUpFlipsTheImage();
    void noClampWrapsRoundInEightBits();
    void ambientTwiceAddsItAgain();
    void flatDepthTakesTheFirstVertexZ();
    void lastColumnDrawnTakesThePixelAtXr();
    void eachMistakeChangesItsRule_data();
    void eachMistakeChangesItsRule();
    void mistakesDecidingOneRuleAreNotMadeTogether();
};

namespace {
// One triangle in the plane z = 5, its corners as given, with one light of intensity 1 and the
// given direction; window 20 x 20, no fit unless asked.
struct OneTriangle {
    std::shared_ptr<Scene> scene = std::make_shared<Scene>();
    Settings settings;
    OneTriangle(std::initializer_list<glm::dvec3> corners, glm::dvec3 reflectance, glm::dvec3 light,
                glm::dvec3 ambient)
    {
        scene->addPolygon(corners, reflectance);
        Light l;
        l.direction = light;
        scene->lights.push_back(l);
        settings.width = 20;
        settings.height = 20;
        settings.fit = false;
        settings.ambient = ambient;
    }
    std::shared_ptr<const Trace> with(Mistakes mistakes)
    {
        Settings s = settings;
        s.mistakes = mistakes;
        return run(scene, s);
    }
};

// A scene of polygons given as they lie on the screen: run unfitted in a 20 x 20 window.
std::shared_ptr<const Trace> unfitted(const std::shared_ptr<Scene>& scene, Mistakes mistakes = 0)
{
    Settings settings;
    settings.width = 20;
    settings.height = 20;
    settings.fit = false;
    settings.mistakes = mistakes;
    return run(scene, settings);
}

void compareColour(glm::dvec3 actual, glm::dvec3 expected)
{
    for (int c = 0; c < 3; ++c)
        QVERIFY2(std::abs(actual[c] - expected[c]) < 1e-6,
                 qPrintable(QStringLiteral("channel %1: %2, expected %3")
                                .arg(c)
                                .arg(actual[c], 0, 'g', 9)
                                .arg(expected[c], 0, 'g', 9)));
}
} // namespace

void TestMistakes::lightNotRotatedStaysAsTheFileGaveIt()
{
    // Yaw 180 turns (x, y, z) to (-x, y, -z): the file's triangle at z = -5, facing +z, comes
    // to z = 5 at (0, 0) (0, 10) (10, 0), n = (0, 10, 0) x (10, -10, 0) = (0, 0, -100): seen.
    // The file's light (0, 0, -1) turns with the view to (0, 0, 1), behind the triangle:
    // cos = -1, O = a R = 0.2 (200, 100, 50) / 255. Left unturned it stays (0, 0, -1):
    // cos = 1, O = 1.2 R / 255 = (240, 120, 60) / 255.
    OneTriangle t({{0, 0, -5}, {0, 10, -5}, {-10, 0, -5}}, {200, 100, 50}, {0, 0, -1},
                  glm::dvec3(0.2));
    t.settings.viewYawDegrees = 180.0;
    const auto lecture = t.with(0);
    const auto mistaken = t.with(mistakeBit(Mistake::LightNotRotated));
    QVERIFY(lecture && mistaken);
    QCOMPARE(lecture->polygons[0].status, PolygonStatus::Visible);
    QVERIFY(std::abs(lecture->cosine(0, 0) + 1.0) < 1e-12);
    QVERIFY(std::abs(mistaken->cosine(0, 0) - 1.0) < 1e-12);
    QCOMPARE(mistaken->viewLights[0].direction, glm::dvec3(0, 0, -1));
    compareColour(lecture->polygons[0].colour, glm::dvec3(40, 20, 10) / 255.0);
    compareColour(mistaken->polygons[0].colour, glm::dvec3(240, 120, 60) / 255.0);
    // The explanation says whose light it is.
    QVERIFY(explanationText(shadingExplanation(*mistaken, 0))
                .find("as the file gave it: light-not-rotated") != std::string::npos);
}

void TestMistakes::lightTranslatedMovesWithTheFit()
{
    // (10, 10) (10, 20) (20, 10) in a 20 x 20 window: the box is 10 x 10 from (10, 10), so
    // s = 2 and t = (0 - 2 x 10, 0 - 2 x 10) = (-20, -20). The light (0, 0, -1) moved by t
    // is (-20, -20, -1), of length sqrt(801); n^ = (0, 0, -1), so cos = 1 / sqrt(801).
    OneTriangle t({{10, 10, 5}, {10, 20, 5}, {20, 10, 5}}, {255, 255, 255}, {0, 0, -1},
                  glm::dvec3(0.0));
    t.settings.fit = true;
    const auto lecture = t.with(0);
    const auto mistaken = t.with(mistakeBit(Mistake::LightTranslated));
    QVERIFY(lecture && mistaken);
    QCOMPARE(lecture->fit[3][0], -20.0);
    QVERIFY(std::abs(lecture->cosine(0, 0) - 1.0) < 1e-12);
    const double cosine = 1.0 / std::sqrt(801.0);
    QVERIFY(std::abs(mistaken->cosine(0, 0) - cosine) < 1e-12);
    compareColour(mistaken->polygons[0].colour, glm::dvec3(cosine));
    // With the fit off there is nothing to move it by.
    t.settings.fit = false;
    QVERIFY(std::abs(t.with(mistakeBit(Mistake::LightTranslated))->cosine(0, 0) - 1.0) < 1e-12);
}

void TestMistakes::lightNotNormalisedScalesTheCosine()
{
    // d = (0, 0, -2), twice unit length: cos = n^ . d = 2 instead of 1, so with no ambient
    // O = 2 R / 255 = (200, 100, 40) / 255 instead of (100, 50, 20) / 255.
    OneTriangle t({{0, 0, 5}, {0, 10, 5}, {10, 0, 5}}, {100, 50, 20}, {0, 0, -2}, glm::dvec3(0.0));
    const auto lecture = t.with(0);
    const auto mistaken = t.with(mistakeBit(Mistake::LightNotNormalised));
    QVERIFY(std::abs(lecture->cosine(0, 0) - 1.0) < 1e-12);
    QVERIFY(std::abs(mistaken->cosine(0, 0) - 2.0) < 1e-12);
    compareColour(lecture->polygons[0].colour, glm::dvec3(100, 50, 20) / 255.0);
    compareColour(mistaken->polygons[0].colour, glm::dvec3(200, 100, 40) / 255.0);
    QVERIFY(explanationText(shadingExplanation(*mistaken, 0)).find("cos = n^ . d") !=
            std::string::npos);
}

void TestMistakes::lightReversedShinesFromBehind()
{
    // (0, 0) (0, 10) (10, 0): n = (0, 10, 0) x (10, -10, 0) = (0, 0, -100), n^ = (0, 0, -1),
    // towards the viewer. The light (0.6, 0, -0.8) is on the viewer's side: cos = 0.8, and with
    // ambient 0.1, O = (0.1 + 0.8) R / 255 = 0.9 (200, 100, 50) / 255 = (180, 90, 45) / 255.
    // Taken the other way, d^ = (-0.6, 0, 0.8): cos = -0.8, lit from behind, O = 0.1 R / 255.
    OneTriangle t({{0, 0, 5}, {0, 10, 5}, {10, 0, 5}}, {200, 100, 50}, {0.6, 0, -0.8},
                  glm::dvec3(0.1));
    const auto lecture = t.with(0);
    const auto mistaken = t.with(mistakeBit(Mistake::LightReversed));
    QVERIFY(lecture && mistaken);
    QVERIFY(std::abs(lecture->cosine(0, 0) - 0.8) < 1e-12);
    QVERIFY(std::abs(mistaken->cosine(0, 0) + 0.8) < 1e-12);
    QVERIFY(glm::length(mistaken->viewLights[0].direction - glm::dvec3(-0.6, 0, 0.8)) < 1e-12);
    compareColour(lecture->polygons[0].colour, glm::dvec3(180, 90, 45) / 255.0);
    compareColour(mistaken->polygons[0].colour, glm::dvec3(20, 10, 5) / 255.0);
    // The working says which way its d points, and why.
    const std::string cosine = explanationText(cosineExplanation(*mistaken, 0, 0));
    QVERIFY2(cosine.find("away from the light") != std::string::npos, cosine.c_str());
    QVERIFY(explanationText(shadingExplanation(*mistaken, 0)).find("light-reversed") !=
            std::string::npos);
}

void TestMistakes::normalReversedTurnsCullAndShading()
{
    // (0, 0) (0, 10) (10, 0): a = (0, 10, 0), b = (10, -10, 0), a x b = (0, 0, -100): the
    // lecture draws it. b x a = (0, 0, 100): n.z > 0, culled. (0, 0) (10, 0) (0, 10): a = (10, 0,
    // 0), b = (-10, 10, 0), a x b = (0, 0, 100), culled by the lecture; b x a = (0, 0, -100)
    // drawn, n^ = (0, 0, -1), and with the light (0.6, 0, -0.8) cos = 0.8: O = (0.1 + 0.8) R /
    // 255 = (180, 90, 45) / 255.
    auto scene = std::make_shared<Scene>();
    scene->addPolygon({{0, 0, 5}, {0, 10, 5}, {10, 0, 5}}, {200, 100, 50});
    scene->addPolygon({{0, 0, 5}, {10, 0, 5}, {0, 10, 5}}, {200, 100, 50});
    Light l;
    l.direction = {0.6, 0, -0.8};
    scene->lights.push_back(l);
    Settings s;
    s.width = s.height = 20;
    s.fit = false;
    s.ambient = glm::dvec3(0.1);
    const auto lecture = run(scene, s);
    s.mistakes = mistakeBit(Mistake::NormalReversed);
    const auto reversed = run(scene, s);
    QVERIFY(lecture && reversed);
    QCOMPARE(lecture->polygons[0].status, PolygonStatus::Visible);
    QCOMPARE(lecture->polygons[1].status, PolygonStatus::Culled);
    QCOMPARE(reversed->polygons[0].status, PolygonStatus::Culled);
    QCOMPARE(reversed->polygons[1].status, PolygonStatus::Visible);
    QCOMPARE(reversed->polygons[0].normal, glm::dvec3(0, 0, 100));
    QCOMPARE(reversed->polygons[1].normal, glm::dvec3(0, 0, -100));
    QVERIFY(std::abs(reversed->cosine(1, 0) - 0.8) < 1e-12);
    compareColour(reversed->polygons[1].colour, glm::dvec3(180, 90, 45) / 255.0);
    // The working says which cross product it took.
    const std::string normal = explanationText(normalExplanation(*reversed, 1));
    QVERIFY2(normal.find("n = b \u00d7 a (the normal-reversed mistake)") != std::string::npos,
             normal.c_str());
    QVERIFY2(normal.find("n.z = a_y b_x - a_x b_y = 0.0000 \u00d7 (-10.0000) - 10.0000 \u00d7 "
                         "10.0000 = -100.0000") != std::string::npos,
             normal.c_str());
}

void TestMistakes::normalNotNormalisedScalesTheCosine()
{
    // (0, 0) (0, 1) (0.5, 0): n = (0, 1, 0) x (0.5, -1, 0) = (0, 0, -0.5), |n| = 0.5. With the
    // light (0, 0, -1): cos = n . d^ = 0.5 instead of n^ . d^ = 1; O = 0.5 R / 255.
    OneTriangle t({{0, 0, 5}, {0, 1, 5}, {0.5, 0, 5}}, {255, 102, 51}, {0, 0, -1}, glm::dvec3(0.0));
    const auto lecture = t.with(0);
    const auto mistaken = t.with(mistakeBit(Mistake::NormalNotNormalised));
    QVERIFY(std::abs(lecture->cosine(0, 0) - 1.0) < 1e-12);
    QVERIFY(std::abs(mistaken->cosine(0, 0) - 0.5) < 1e-12);
    compareColour(mistaken->polygons[0].colour, glm::dvec3(0.5, 0.2, 0.1));
    // A large polygon's raw n saturates: the lecture's triangle of n = (0, 0, -100).
    OneTriangle big({{0, 0, 5}, {0, 10, 5}, {10, 0, 5}}, {100, 50, 20}, {0, 0, -1},
                    glm::dvec3(0.0));
    const auto white = big.with(mistakeBit(Mistake::NormalNotNormalised));
    QVERIFY(std::abs(white->cosine(0, 0) - 100.0) < 1e-9);
    compareColour(white->polygons[0].colour, glm::dvec3(1.0));
}

void TestMistakes::clampBeforeReflectance()
{
    // a = 0.5, cos = 1: the light is 1.5. The lecture: O = min(1, 1.5 R / 255) with
    // R = (200, 100, 50): (1, 150 / 255, 75 / 255), red clamped. Clamped first:
    // O = min(1, 1.5) R / 255 = (200, 100, 50) / 255.
    OneTriangle t({{0, 0, 5}, {0, 10, 5}, {10, 0, 5}}, {200, 100, 50}, {0, 0, -1}, glm::dvec3(0.5));
    const auto lecture = t.with(0);
    const auto mistaken = t.with(mistakeBit(Mistake::ClampBeforeReflectance));
    compareColour(lecture->polygons[0].colour, glm::dvec3(1.0, 150 / 255.0, 75 / 255.0));
    compareColour(mistaken->polygons[0].colour, glm::dvec3(200, 100, 50) / 255.0);
    const std::string working = explanationText(shadingExplanation(*mistaken, 0));
    QVERIFY(working.find("clamp-before-reflectance") != std::string::npos);
    // Gouraud's corners are shaded the same way.
    t.settings.shading = Shading::Gouraud;
    const auto smooth = t.with(mistakeBit(Mistake::ClampBeforeReflectance));
    compareColour(smooth->cornerColours[0], glm::dvec3(200, 100, 50) / 255.0);
}

void TestMistakes::depthReversedKeepsTheFarthest()
{
    // Two squares over the same pixels, at z = 5 (polygon 0) and z = 10 (polygon 1): the
    // lecture keeps the nearer, 0; reversed, the farther, 1, the empty pixels at -inf.
    auto scene = std::make_shared<Scene>();
    scene->addPolygon({{0, 0, 5}, {0, 10, 5}, {10, 10, 5}, {10, 0, 5}}, {200, 0, 0});
    scene->addPolygon({{0, 0, 10}, {0, 10, 10}, {10, 10, 10}, {10, 0, 10}}, {0, 200, 0});
    scene->lights.push_back(Light{});
    const auto lecture = unfitted(scene);
    const auto reversed = unfitted(scene, mistakeBit(Mistake::DepthReversed));
    QVERIFY(lecture && reversed);
    QCOMPARE(lecture->finalBuffers.owner[105], 0);
    QCOMPARE(reversed->finalBuffers.owner[105], 1);
    QCOMPARE(reversed->finalBuffers.depth[105], 10.0f);
    QCOMPARE(reversed->finalBuffers.depth[15], -std::numeric_limits<float>::infinity());
    QCOMPARE(lecture->polygons[1].pixelsFinal, 0u);
    QCOMPARE(reversed->polygons[0].pixelsFinal, 0u);
    QCOMPARE(reversed->polygons[1].pixelsFinal, 100u);
    // The pixel's history tells the test the wrong way round.
    Cursor cursor(reversed);
    cursor.seek(cursor.stepCount() - 1);
    const PixelHistory history = cursor.pixelHistory(5, 5);
    QCOMPARE(history.attempts.size(), size_t(2));
    QCOMPARE(history.attempts[0].depthBefore, -std::numeric_limits<float>::infinity());
    QVERIFY(history.attempts[1].passed);
    const std::string text =
        explanationText(depthTestExplanation(*reversed, cursor.buffers(), history, 5, 5));
    QVERIFY(text.find("z > the z-buffer's value (-inf at first)") != std::string::npos);
}

void TestMistakes::depthStartsAtZeroDrawsOnlyNegativeZ()
{
    // A square at z = 5 and one beside it at z = -3: starting at 0, only z < 0 passes.
    auto scene = std::make_shared<Scene>();
    scene->addPolygon({{0, 0, 5}, {0, 10, 5}, {10, 10, 5}, {10, 0, 5}}, {200, 0, 0});
    scene->addPolygon({{10, 0, -3}, {10, 10, -3}, {20, 10, -3}, {20, 0, -3}}, {0, 200, 0});
    scene->lights.push_back(Light{});
    const auto lecture = unfitted(scene);
    const auto zero = unfitted(scene, mistakeBit(Mistake::DepthStartsAtZero));
    QCOMPARE(lecture->polygons[0].pixelsDrawn, 100u);
    QCOMPARE(lecture->polygons[1].pixelsDrawn, 100u);
    QCOMPARE(zero->polygons[0].pixelsDrawn, 0u);
    QCOMPARE(zero->polygons[1].pixelsDrawn, 100u);
    QCOMPARE(zero->polygons[1].pixelsFinal, 100u);
    QCOMPARE(zero->finalBuffers.depth[5 * 20 + 5], 0.0f);
    QCOMPARE(zero->finalBuffers.owner[5 * 20 + 5], -1);
}

void TestMistakes::lastRowDrawnAddsTheBottom()
{
    // (0, 0) (0, 10) (10, 0): rows 0 to 9 (centres 0.5 .. 9.5 < 10). The row at ymax = 10 is
    // row 10, holding the vertex (0, 10): pixel (0, 10), a whisker.
    OneTriangle pointed({{0, 0, 5}, {0, 10, 5}, {10, 0, 5}}, {200, 200, 200}, {0, 0, -1},
                        glm::dvec3(0.5));
    const auto lecture = pointed.with(0);
    const auto mistaken = pointed.with(mistakeBit(Mistake::LastRowDrawn));
    QCOMPARE(lecture->polygons[0].rowCount, 10);
    QCOMPARE(mistaken->polygons[0].rowCount, 11);
    QCOMPARE(lecture->finalBuffers.owner[10 * 20 + 0], -1);
    QCOMPARE(mistaken->finalBuffers.owner[10 * 20 + 0], 0);
    QCOMPARE(mistaken->polygons[0].pixelsDrawn, lecture->polygons[0].pixelsDrawn + 1);
    // (2, 2) (2, 8) (8, 8): the bottom is the edge y = 8 from x = 2 to 8; the extra row 8
    // draws the pixels 2 to 8 it touches, 7 of them.
    OneTriangle flat({{2, 2, 5}, {2, 8, 5}, {8, 8, 5}}, {200, 200, 200}, {0, 0, -1},
                     glm::dvec3(0.5));
    const auto flatLecture = flat.with(0);
    const auto flatMistaken = flat.with(mistakeBit(Mistake::LastRowDrawn));
    const auto inRow8 = [](const Trace& t) {
        return std::count(t.finalBuffers.owner.begin() + 8 * 20,
                          t.finalBuffers.owner.begin() + 9 * 20, 0);
    };
    QCOMPARE(inRow8(*flatLecture), 0);
    QCOMPARE(inRow8(*flatMistaken), 7);
    Cursor cursor(flatMistaken);
    const std::vector<EdgeRow> rows = cursor.edgeList(0);
    QVERIFY(rows.back().lastRow);
    QCOMPARE(rows.back().y, 8);
    QCOMPARE(rows.back().xL, 2.0);
    QCOMPARE(rows.back().xR, 8.0);
}

void TestMistakes::noClampWrapsRoundInEightBits()
{
    // a = 0.5, cos = 1: the light is 1.5, so O = 1.5 R / 255 with R = (200, 100, 50) is
    // (300, 150, 75) / 255. The lecture clamps red at 1; without the clamp it stays 300 / 255,
    // and a byte holds 300 - 256 = 44 of it.
    OneTriangle t({{0, 0, 5}, {0, 10, 5}, {10, 0, 5}}, {200, 100, 50}, {0, 0, -1}, glm::dvec3(0.5));
    const auto lecture = t.with(0);
    const auto mistaken = t.with(mistakeBit(Mistake::NoClamp));
    compareColour(lecture->polygons[0].colour, glm::dvec3(1.0, 150 / 255.0, 75 / 255.0));
    compareColour(mistaken->polygons[0].colour, glm::dvec3(300, 150, 75) / 255.0);
    QVERIFY(mistaken->rules.zBuffer.wraps && !lecture->rules.zBuffer.wraps);
    QCOMPARE(wrappedByte(300 / 255.0, false), 44);
    QCOMPARE(wrappedByte(300 / 255.0, true), 44);
    QCOMPARE(wrappedByte(150 / 255.0, true), 150);
    QCOMPARE(wrappedByte(-0.5, false), 0);
    const std::string working = explanationText(shadingExplanation(*mistaken, 0));
    QVERIFY(working.find("O, not clamped: the no-clamp mistake") != std::string::npos);
    QVERIFY(working.find("mod 256") != std::string::npos);
}

void TestMistakes::ambientTwiceAddsItAgain()
{
    // a = 0.25, cos = 1: the lecture's light is 1.25, O = 1.25 (200, 100, 50) / 255 =
    // (250, 125, 62.5) / 255; added twice it is 1.5: (1 clamped, 150 / 255, 75 / 255).
    OneTriangle t({{0, 0, 5}, {0, 10, 5}, {10, 0, 5}}, {200, 100, 50}, {0, 0, -1},
                  glm::dvec3(0.25));
    compareColour(t.with(0)->polygons[0].colour, glm::dvec3(250, 125, 62.5) / 255.0);
    const auto mistaken = t.with(mistakeBit(Mistake::AmbientTwice));
    compareColour(mistaken->polygons[0].colour, glm::dvec3(1.0, 150 / 255.0, 75 / 255.0));
    const std::string working = explanationText(shadingExplanation(*mistaken, 0));
    QVERIFY(working.find("+ a again, the ambient-twice mistake") != std::string::npos);
    QVERIFY(working.find("(2 a_c + ") != std::string::npos);
    // Gouraud's corners too.
    t.settings.shading = Shading::Gouraud;
    compareColour(t.with(mistakeBit(Mistake::AmbientTwice))->cornerColours[0],
                  glm::dvec3(1.0, 150 / 255.0, 75 / 255.0));
}

void TestMistakes::flatDepthTakesTheFirstVertexZ()
{
    // Polygon 0 in the plane z = x + y, its first vertex at z = 0; polygon 1 a square at z = 5
    // over it, drawn after it. At pixel (1, 1), centre (1.5, 1.5), polygon 0 is at z = 3: it
    // stays nearest. At pixel (4, 4), z = 9: the square wins, unless every pixel of polygon 0
    // takes its first vertex's z = 0.
    auto scene = std::make_shared<Scene>();
    scene->addPolygon({{0, 0, 0}, {0, 10, 10}, {10, 0, 10}}, {200, 0, 0});
    scene->addPolygon({{0, 0, 5}, {0, 10, 5}, {10, 10, 5}, {10, 0, 5}}, {0, 200, 0});
    scene->lights.push_back(Light{});
    const auto lecture = unfitted(scene);
    const auto flat = unfitted(scene, mistakeBit(Mistake::FlatDepth));
    QCOMPARE(lecture->finalBuffers.owner[1 * 20 + 1], 0);
    QCOMPARE(lecture->finalBuffers.owner[4 * 20 + 4], 1);
    QCOMPARE(lecture->finalBuffers.depth[1 * 20 + 1], 3.0f);
    QCOMPARE(flat->finalBuffers.owner[4 * 20 + 4], 0);
    QCOMPARE(flat->finalBuffers.depth[4 * 20 + 4], 0.0f);
    Cursor cursor(flat);
    for (const EdgeRow& row : cursor.edgeList(0))
        QVERIFY(row.zL == 0.0 && row.zR == 0.0);
    const std::string working =
        explanationText(rowExplanation(*flat, 0, cursor.edgeList(0).front()));
    QVERIFY2(working.find("flat-depth") != std::string::npos, working.c_str());
}

void TestMistakes::lastColumnDrawnTakesThePixelAtXr()
{
    // A 4.5 x 4 rectangle from the origin: the centres x + 0.5 in [0, 4.5) are x = 0 to 3, 4
    // a row on rows 0 to 3, 16 pixels; with x + 0.5 <= xR, x = 4 too, 20. Under comp261 a
    // 4 x 4 square: whole x in [0, 4), 0 to 3; with x <= 4, 0 to 4.
    OneTriangle centres({{0, 0, 5}, {0, 4, 5}, {4.5, 4, 5}, {4.5, 0, 5}}, {200, 200, 200},
                        {0, 0, -1}, glm::dvec3(0.5));
    QCOMPARE(centres.with(0)->polygons[0].pixelsDrawn, 16u);
    const auto mistaken = centres.with(mistakeBit(Mistake::LastColumnDrawn));
    QCOMPARE(mistaken->polygons[0].pixelsDrawn, 20u);
    QCOMPARE(mistaken->finalBuffers.owner[2 * 20 + 4], 0);
    Cursor cursor(mistaken);
    const std::string working =
        explanationText(rowExplanation(*mistaken, 0, cursor.edgeList(0).front()));
    QVERIFY2(working.find("xL <= x + 0.5 <= xR (last-column-drawn)") != std::string::npos,
             working.c_str());
    OneTriangle whole({{0, 0, 5}, {0, 4, 5}, {4, 4, 5}, {4, 0, 5}}, {200, 200, 200}, {0, 0, -1},
                      glm::dvec3(0.5));
    whole.settings.convention = Convention::Comp261;
    QCOMPARE(whole.with(0)->polygons[0].pixelsDrawn, 16u);
    QCOMPARE(whole.with(mistakeBit(Mistake::LastColumnDrawn))->polygons[0].pixelsDrawn, 20u);
    QVERIFY(runRules(mistakeBit(Mistake::LastColumnDrawn), Convention::Comp261).span ==
            SpanRule::WholeThrough);
}

void TestMistakes::yUpFlipsTheImage()
{
    // The lecture's pair, rows counted from the bottom: every pixel (x, y) of the lecture's
    // z-buffer is at (x, 9 - y), and the step at a scanline is where its pixels went.
    const auto lecture = pair(0);
    const auto up = pair(mistakeBit(Mistake::YUp));
    QVERIFY(lecture && up);
    int drawn = 0;
    for (int y = 0; y < 10; ++y)
        for (int x = 0; x < 12; ++x) {
            QCOMPARE(up->finalBuffers.owner[at(x, 9 - y)], lecture->finalBuffers.owner[at(x, y)]);
            QCOMPARE(up->finalBuffers.depth[at(x, 9 - y)], lecture->finalBuffers.depth[at(x, y)]);
            drawn += lecture->finalBuffers.owner[at(x, y)] >= 0;
        }
    QVERIFY(drawn > 40);
    // Polygon 0 up to its scanline 4 has drawn into rows 9 - 1 .. 9 - 4 of the buffer.
    Cursor cursor(up);
    Cursor right(lecture);
    for (int k = 0; k < cursor.stepCount(); ++k) {
        cursor.seek(k);
        if (cursor.step().stage == Stage::ZBuffer && cursor.step().polygon == 0 &&
            cursor.step().scanline == 4)
            break;
    }
    QCOMPARE(cursor.step().scanline, 4);
    QCOMPARE(cursor.buffers().owner[at(2, 9 - 4)], 0);
    QCOMPARE(cursor.buffers().owner[at(2, 9 - 5)], -1);
    QCOMPARE(cursor.pixelHistory(2, 9 - 4).attempts.size(), size_t(1));
}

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
    const auto lecture = unfitted(scene);
    const auto slide = unfitted(scene, mistakeBit(Mistake::SlideNz));
    QVERIFY(lecture && slide);
    QCOMPARE(lecture->polygons[0].status, PolygonStatus::Culled);
    QCOMPARE(lecture->polygons[1].status, PolygonStatus::Visible);
    QCOMPARE(slide->polygons[0].status, PolygonStatus::Visible);
    QCOMPARE(slide->polygons[1].status, PolygonStatus::Culled);
    QCOMPARE(slide->statusReason(1), std::string("culled (slide-nz mistake): n.y = 100 > 0"));
    QCOMPARE(slide->statusReason(0), std::string("visible (slide-nz mistake): n.y = -100 <= 0"));

    // cull-sign: the test the wrong way round, n.z < 0, keeps polygon 0 and culls polygon 1.
    const auto sign = unfitted(scene, mistakeBit(Mistake::CullSign));
    QCOMPARE(sign->polygons[0].status, PolygonStatus::Visible);
    QCOMPARE(sign->polygons[1].status, PolygonStatus::Culled);
    QCOMPARE(sign->statusReason(1), std::string("culled (cull-sign mistake): n.z = -100 < 0"));
    QCOMPARE(sign->statusReason(0), std::string("visible (cull-sign mistake): n.z = 100 >= 0"));
    // no-cull: both drawn, the facing never tested.
    const auto none = unfitted(scene, mistakeBit(Mistake::NoCull));
    QCOMPARE(none->polygons[0].status, PolygonStatus::Visible);
    QCOMPARE(none->polygons[1].status, PolygonStatus::Visible);
    QCOMPARE(none->statusReason(0),
             std::string("visible (no-cull mistake): n.z = 100, not tested"));
}

void TestMistakes::eachMistakeChangesItsRule_data()
{
    // What each mistake does to the rules a run's stages take, from the lecture's (the
    // defaults), as its line of code says; every other rule stays the lecture's.
    QTest::addColumn<QString>("name");
    QTest::addColumn<QString>("changed");
    QTest::newRow("rounded-spans: round(xL) to round(xR)") << "rounded-spans"
                                                           << "span";
    QTest::newRow("truncated-spans: ceil(xL) to (int) xR") << "truncated-spans"
                                                           << "span";
    QTest::newRow("slide-nz: cull on n.y") << "slide-nz"
                                           << "facing";
    QTest::newRow("cull-sign: cull on n.z < 0") << "cull-sign"
                                                << "facing";
    QTest::newRow("no-cull: no test") << "no-cull"
                                      << "facing";
    QTest::newRow("light-not-rotated") << "light-not-rotated"
                                       << "light";
    QTest::newRow("light-translated") << "light-translated"
                                      << "light";
    QTest::newRow("light-not-normalised") << "light-not-normalised"
                                          << "light";
    QTest::newRow("light-reversed") << "light-reversed"
                                    << "light";
    QTest::newRow("normal-not-normalised") << "normal-not-normalised"
                                           << "shade";
    QTest::newRow("clamp-before-reflectance") << "clamp-before-reflectance"
                                              << "shade";
    QTest::newRow("depth-reversed") << "depth-reversed"
                                    << "z-buffer";
    QTest::newRow("depth-starts-at-zero") << "depth-starts-at-zero"
                                          << "z-buffer";
    QTest::newRow("last-row-drawn") << "last-row-drawn"
                                    << "edge list";
    QTest::newRow("y-up") << "y-up"
                          << "z-buffer";
    QTest::newRow("ambient-twice") << "ambient-twice"
                                   << "shade";
    QTest::newRow("flat-depth") << "flat-depth"
                                << "edge list";
    QTest::newRow("last-column-drawn") << "last-column-drawn"
                                       << "span";
    // (no-clamp changes two rules: the sum's clamp, and stage 5's byte that wraps round.)
}

void TestMistakes::eachMistakeChangesItsRule()
{
    QFETCH(QString, name);
    QFETCH(QString, changed);
    const RunRules lecture = runRules(0);
    const RunRules made = runRules(mistakeBit(*mistakeNamed(name.toStdString())));
    const std::pair<const char*, bool> same[] = {
        {"span", made.span == lecture.span},
        {"facing", made.facing == lecture.facing},
        {"light", made.light.turnsWithView == lecture.light.turnsWithView &&
                      made.light.movesWithFit == lecture.light.movesWithFit &&
                      made.light.unitLength == lecture.light.unitLength &&
                      made.light.towardsLight == lecture.light.towardsLight},
        {"shade", made.shade == lecture.shade},
        {"z-buffer", made.zBuffer == lecture.zBuffer},
        {"edge list", made.edgeList == lecture.edgeList},
    };
    for (const auto& [rule, unchanged] : same)
        QVERIFY2(unchanged == (changed != rule), rule);
    // The lecture's own, by hand: n.z > 0 faces away, spans from the centres, depth from +inf.
    QCOMPARE(lecture.facing.component, 2);
    QCOMPARE(lecture.facing.sign, 1);
    QVERIFY(lecture.span == SpanRule::Centres);
    QVERIFY(std::isinf(lecture.zBuffer.empty) && lecture.zBuffer.empty > 0);
    // The comp261 convention changes the sampling only.
    const RunRules course = runRules(0, Convention::Comp261);
    QVERIFY(course.span == SpanRule::Whole && course.edgeList.wholeNumbers &&
            course.zBuffer.wholeNumbers && course.facing == lecture.facing);
}

void TestMistakes::mistakesDecidingOneRuleAreNotMadeTogether()
{
    const auto bits = [](std::initializer_list<const char*> names) {
        Mistakes set = 0;
        for (const char* name : names)
            set |= mistakeBit(*mistakeNamed(name));
        return set;
    };
    Settings settings;
    settings.mistakes = bits({"cull-sign", "no-cull"});
    const auto problem = validate(settings);
    QVERIFY(problem);
    QCOMPARE(problem->field, std::string("mistakes"));
    QCOMPARE(problem->what, std::string("cull-sign and no-cull cannot be made together: both "
                                        "decide which polygons face away"));
    settings.mistakes = bits({"rounded-spans", "truncated-spans"});
    QVERIFY(validate(settings));
    settings.mistakes = bits({"depth-reversed", "depth-starts-at-zero"});
    QVERIFY(validate(settings));
    // Different rules go together.
    settings.mistakes = bits({"cull-sign", "rounded-spans", "y-up", "light-translated"});
    QVERIFY(!validate(settings));
    // One added takes the place of one deciding the same.
    QCOMPARE(withMistakes(bits({"truncated-spans", "y-up"}), bits({"rounded-spans"})),
             bits({"rounded-spans", "y-up"}));
}

QTEST_MAIN(TestMistakes)
#include "tst_mistakes.moc"
