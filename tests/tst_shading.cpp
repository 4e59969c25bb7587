// SPDX-License-Identifier: MIT
// Stage 4a: O_c = min(1, (a_c + sum_k I_kc max(0, cos_k)) R_c), R_c = reflectance / 255.
#include "explanation.h"
#include "pipeline.h"
#include "shading.h"
#include "shadingbreakdown.h"

#include <QTest>

#include <glm/geometric.hpp>

using namespace pipestep;

namespace {
bool near(glm::dvec3 a, glm::dvec3 b, double eps = 1e-5)
{
    return glm::all(glm::lessThanEqual(glm::abs(a - b), glm::dvec3(eps)));
}
const glm::dvec3 towardsViewer(0, 0, -1); // a face turned to the viewer (n.z < 0)
} // namespace

class TestShading : public QObject {
    Q_OBJECT
private slots:
    void ambientOnly();
    void cosineScalesTheDiffuseTerm();
    void clampsAtOne();
    void faceLitFromBehindGetsAmbientOnly();
    void twoLightsAddPerChannel();
    void lightsTurnWithTheViewNotWithTheModel();
    void nonUnitLightIsNormalised();
    void breakdownShowsEachTerm();
    void theExplanationShowsTheBreakdown();
};

void TestShading::ambientOnly()
{
    // The light grazes the face: cos = 0, so O = a * R = 0.5 * (255, 128, 0) / 255.
    const ViewLight light{{1, 0, 0}, {1, 1, 1}};
    double cosine = 7;
    const glm::dvec3 o =
        lambert(towardsViewer, {&light, 1}, glm::dvec3(0.5f), {255, 128, 0}, {&cosine, 1});
    QCOMPARE(cosine, 0.0);
    QVERIFY(near(o, {0.5f, 0.5f * 128 / 255, 0}));
}

void TestShading::cosineScalesTheDiffuseTerm()
{
    // d = (0, 0.8, -0.6): cos = 0.6; (0.2 + 0.6) * (200, 100, 50) / 255.
    const ViewLight light{{0, 0.8f, -0.6f}, {1, 1, 1}};
    double cosine = 0;
    const glm::dvec3 o =
        lambert(towardsViewer, {&light, 1}, glm::dvec3(0.2f), {200, 100, 50}, {&cosine, 1});
    QVERIFY(std::abs(cosine - 0.6f) < 1e-6f);
    QVERIFY(near(o, {0.627451f, 0.313725f, 0.156863f}));
}

void TestShading::clampsAtOne()
{
    // (0.5 + 1) * 255/255 = 1.5, clamped to 1; the green channel (0.5 + 1) * 100/255 = 0.588.
    const ViewLight light{towardsViewer, {1, 1, 1}};
    const glm::dvec3 o = lambert(towardsViewer, {&light, 1}, glm::dvec3(0.5f), {255, 100, 0});
    QVERIFY(near(o, {1.0f, 0.588235f, 0}));
}

void TestShading::faceLitFromBehindGetsAmbientOnly()
{
    // cos = -0.8 is kept for display, but max(0, cos) adds nothing: O = 0.3 * 255/255.
    const ViewLight light{{0, 0.6f, 0.8f}, {1, 1, 1}};
    double cosine = 0;
    const glm::dvec3 o =
        lambert(towardsViewer, {&light, 1}, glm::dvec3(0.3f), {255, 255, 255}, {&cosine, 1});
    QVERIFY(std::abs(cosine + 0.8f) < 1e-6f);
    QVERIFY(near(o, glm::dvec3(0.3f)));
}

void TestShading::twoLightsAddPerChannel()
{
    // Light 1 head-on, grey 0.5: cos1 = 1. Light 2 red only, d = (0.6, 0, -0.8): cos2 = 0.8.
    // Light per channel: r = 0.1 + 0.5 + 0.8 = 1.4, g = b = 0.1 + 0.5 = 0.6.
    // R = (100, 200, 250)/255: O = (min(1, 0.54902), 0.470588, 0.588235).
    const ViewLight lights[] = {{towardsViewer, {0.5f, 0.5f, 0.5f}}, {{0.6f, 0, -0.8f}, {1, 0, 0}}};
    double cosines[2] = {};
    const glm::dvec3 o = lambert(towardsViewer, lights, glm::dvec3(0.1f), {100, 200, 250}, cosines);
    QVERIFY(std::abs(cosines[0] - 1.0f) < 1e-6f);
    QVERIFY(std::abs(cosines[1] - 0.8f) < 1e-6f);
    QVERIFY(near(o, {0.549020f, 0.470588f, 0.588235f}));
}

void TestShading::lightsTurnWithTheViewNotWithTheModel()
{
    // A face towards the viewer, light straight at it: cos = 1.
    auto scene = std::make_shared<Scene>();
    scene->addPolygon({{0, 0, 0}, {0, 10, 0}, {10, 10, 0}}, {255, 255, 255});
    scene->lights.push_back({towardsViewer, {1, 1, 1}});
    Settings settings;
    settings.ambient = glm::dvec3(0);
    QVERIFY(std::abs(run(scene, settings)->cosine(0, 0) - 1.0f) < 1e-6f);

    // Turning the model 60 degrees about y turns the face but not the light: cos = cos 60 = 0.5.
    settings.operations = {Operation::rotate(OperationKind::RotateY, 60)};
    QVERIFY(std::abs(run(scene, settings)->cosine(0, 0) - 0.5f) < 1e-5f);

    // Turning the view turns both: the face still looks straight at its light.
    settings.operations.clear();
    settings.viewYawDegrees = 60;
    const auto viewed = run(scene, settings);
    QVERIFY(std::abs(viewed->cosine(0, 0) - 1.0f) < 1e-5f);
    QVERIFY(near(viewed->viewLights[0].direction, {-0.866025f, 0, -0.5f}));
}

void TestShading::nonUnitLightIsNormalised()
{
    // The course files give (-1, 1, 1); the cosine uses d / |d| = (-1, 1, 1) / sqrt(3).
    auto scene = std::make_shared<Scene>();
    scene->addPolygon({{0, 0, 0}, {0, 10, 0}, {10, 10, 0}}, {255, 255, 255});
    scene->lights.push_back({{-1, 1, -1}, {1, 1, 1}});
    const auto trace = run(scene, Settings());
    QVERIFY(std::abs(trace->cosine(0, 0) - 1.0f / std::sqrt(3.0f)) < 1e-6f);
    QVERIFY(std::abs(glm::length(trace->viewLights[0].direction) - 1.0f) < 1e-6f);
}

void TestShading::breakdownShowsEachTerm()
{
    // Face towards the viewer; light 1 (0, 0.6, -0.8) grey 0.5: cos 0.8, adds 0.4; light 2
    // from behind (0, 0, 1): cos -1, adds 0. Ambient 0.3: light = 0.7 per channel.
    // R = (255, 51, 0): unclamped 0.7, 0.14, 0 - nothing clamps. With ambient 0.9 red clamps.
    auto scene = std::make_shared<Scene>();
    scene->addPolygon({{0, 0, 0}, {0, 10, 0}, {10, 10, 0}}, {255, 51, 0});
    Settings settings;
    settings.ambient = glm::dvec3(0.3f);
    settings.lights =
        std::vector<Light>{{{0, 0.6f, -0.8f}, glm::dvec3(0.5f)}, {{0, 0, 1}, {1, 1, 1}}};
    const auto trace = run(scene, settings);
    const ShadingBreakdown b = shadingBreakdown(*trace, 0);
    QCOMPARE(b.lights.size(), size_t(2));
    QVERIFY(std::abs(b.lights[0].cosine - 0.8f) < 1e-6f);
    QVERIFY(std::abs(b.lights[0].contribution.r - 0.4f) < 1e-6f);
    QVERIFY(std::abs(b.lights[1].cosine + 1.0f) < 1e-6f);
    QCOMPARE(b.lights[1].lit, 0.0f);
    QVERIFY(near(b.light, glm::dvec3(0.7f)));
    QVERIFY(near(b.fraction, {1.0f, 0.2f, 0.0f}));
    QVERIFY(near(b.unclamped, {0.7f, 0.14f, 0.0f}));
    QCOMPARE(b.colour, trace->polygons[0].colour); // exactly the pipeline's colour
    QVERIFY(!b.clamped[0]);

    settings.ambient = glm::dvec3(0.9f);
    const auto bright = run(scene, settings);
    const ShadingBreakdown c = shadingBreakdown(*bright, 0);
    QVERIFY(c.clamped[0] && !c.clamped[1]);
    QVERIFY(std::abs(c.unclamped.r - 1.3f) < 1e-6f);
    QCOMPARE(c.colour.r, 1.0f);
    QCOMPARE(c.colour, bright->polygons[0].colour);
}

void TestShading::theExplanationShowsTheBreakdown()
{
    // The scene above with ambient 0.9: light 1 cos 0.8 adds 0.4, light 2 from behind adds 0;
    // light = 1.3 per channel; R = (255, 51, 0)/255 = (1, 0.2, 0): 1.3, 0.26, 0 before the
    // clamp, (1, 0.26, 0) after it, red clamped.
    auto scene = std::make_shared<Scene>();
    scene->addPolygon({{0, 0, 0}, {0, 10, 0}, {10, 10, 0}}, {255, 51, 0});
    Settings settings;
    settings.ambient = glm::dvec3(0.9);
    settings.lights = std::vector<Light>{{{0, 0.6, -0.8}, glm::dvec3(0.5)}, {{0, 0, 1}, {1, 1, 1}}};
    const auto trace = run(scene, settings);
    const Explanation e = shadingExplanation(*trace, 0);
    // The lights' table, a dot product a light, the formula, the sum.
    QCOMPARE(e.blocks.size(), size_t(5));
    QCOMPARE(e.blocks[1].paragraph, std::string("cos_{1} = n^ . d^_{1} = 0.0000 \u00d7 0.0000 + "
                                                "0.0000 \u00d7 0.6000 - 1.0000 \u00d7 (-0.8000) "
                                                "= **0.8000**"));
    QCOMPARE(e.blocks[2].paragraph, std::string("cos_{2} = n^ . d^_{2} = 0.0000 \u00d7 0.0000 + "
                                                "0.0000 \u00d7 0.0000 - 1.0000 \u00d7 1.0000 = "
                                                "**-1.0000**"));
    const auto& lights = e.blocks[0].rows;
    QCOMPARE(lights.size(), size_t(2));
    QCOMPARE(lights[0][3].text, std::string("0.8000"));
    QCOMPARE(lights[1][3].text, std::string("-1.0000"));
    QCOMPARE(lights[1][4].text, std::string("0.0000"));
    QCOMPARE(lights[1][4].note, std::string("lit from behind"));
    const auto& sum = e.blocks.back().rows;
    // ambient, two lights, light, R, before the clamp, O, and O in the image's 8 bits
    QCOMPARE(sum.size(), size_t(8));
    // round(255 x 1) = 255, round(255 x 0.26) = round(66.3) = 66, 0.
    QCOMPARE(sum[7][0].text, std::string("in 8 bits: round(255 O)"));
    QCOMPARE(sum[7][1].text, std::string("255"));
    QCOMPARE(sum[7][2].text, std::string("66"));
    QCOMPARE(sum[7][3].text, std::string("0"));
    QCOMPARE(sum[1][1].text, std::string("+ 0.5000 \u00d7 0.8000"));
    QCOMPARE(sum[3][1].text, std::string("1.3000"));
    QCOMPARE(sum[4][2].text, std::string("51/255 = 0.2000"));
    QCOMPARE(sum[5][2].text, std::string("0.2600"));
    const std::vector<ExplanationCell>& result = sum[6];
    QCOMPARE(result[1].text, std::string("1.0000"));
    QCOMPARE(result[1].note, std::string("clamped"));
    QVERIFY(result[1].result && result[2].note.empty());
    QCOMPARE(result[2].text, std::string("0.2600"));
    // One renderer, two forms.
    const std::string html = explanationHtml(e), text = explanationText(e);
    QVERIFY(html.find("O<sub>c</sub> = min(1") != std::string::npos);
    QVERIFY(html.find("<b>1.0000</b> (clamped)") != std::string::npos);
    QVERIFY(text.find("O_c = min(1") != std::string::npos);
    QVERIFY2(text.find("O = min(1, \u00b7): 1.0000 (clamped), 0.2600, 0.0000\n") !=
                 std::string::npos,
             text.c_str());

    // Flat shading has no vertex normals to show. Gouraud: a lone triangle's vertices have its
    // own normal (0, 0, -1) and its own colour (1, 0.26, 0) at each corner.
    QVERIFY(smoothShadingExplanation(*trace, 0).blocks.empty());
    settings.shading = Shading::Gouraud;
    const std::string smooth = explanationText(smoothShadingExplanation(*run(scene, settings), 0));
    for (const char* vertex : {"v1", "v2", "v3"})
        QVERIFY2(smooth.find(std::string(vertex) +
                             ": n^ at the vertex = (0.0000, 0.0000, -1.0000), colour there = "
                             "(1.0000, 0.2600, 0.0000)\n") != std::string::npos,
                 smooth.c_str());
}

QTEST_APPLESS_MAIN(TestShading)
#include "tst_shading.moc"
