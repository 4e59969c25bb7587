// SPDX-License-Identifier: MIT
// Whole runs on small hand-made scenes: the matrices the Trace keeps, fit, and smooth shading.
#include "pipeline.h"
#include "transforms.h"

#include <QTest>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_access.hpp>

using namespace pipestep;

namespace {
bool near(glm::dvec3 a, glm::dvec3 b, double eps = 1e-4)
{
    return glm::all(glm::lessThanEqual(glm::abs(a - b), glm::dvec3(eps)));
}

bool nearRow(glm::dvec4 a, glm::dvec4 b)
{
    return glm::all(glm::lessThanEqual(glm::abs(a - b), glm::dvec4(1e-5f)));
}

std::shared_ptr<Scene> oneTriangle()
{
    auto scene = std::make_shared<Scene>();
    scene->addPolygon({{0, 0, 0}, {0, 10, 0}, {20, 10, 0}}, {255, 255, 255});
    scene->lights.push_back(Light{});
    return scene;
}
} // namespace

class TestPipeline : public QObject {
    Q_OBJECT
private slots:
    void operationsApplyInTheUsersOrder();
    void combinedIsFitTimesViewTimesOperations();
    void fitFillsTheWindowInOneDirection();
    void noFitKeepsTheCoordinates();
    void vertexNormalsAverageTheFaces();
    void gouraudOfAFlatFaceIsFlat();
    void smallSceneHasNoCheckpoint();
};

void TestPipeline::operationsApplyInTheUsersOrder()
{
    // translate (1, 2, 3) then rotate-x 90: M = Rx(90) * T. Rx leaves the top row (1, 0, 0, 1);
    // the translation column becomes (1, -3, 2): y' = c*2 - s*3, z' = s*2 + c*3 with c = 0, s = 1.
    Settings settings;
    settings.fit = false;
    settings.operations = {Operation::translate({1, 2, 3}),
                           Operation::rotate(OperationKind::RotateX, 90)};
    const auto trace = run(oneTriangle(), settings);
    QCOMPARE(trace->operationMatrices.size(), size_t(2));
    QVERIFY(nearRow(glm::row(trace->combined, 0), {1, 0, 0, 1}));
    QVERIFY(nearRow(glm::row(trace->combined, 1), {0, 0, -1, -3}));
    QVERIFY(nearRow(glm::row(trace->combined, 2), {0, 1, 0, 2}));
    // The vertex (0, 10, 0): T -> (1, 12, 3); Rx(90) -> (1, -3, 12).
    QVERIFY(near(trace->screenVertices[1], {1, -3, 12}));

    settings.operations = {Operation::rotate(OperationKind::RotateX, 90),
                           Operation::translate({1, 2, 3})};
    const auto other = run(oneTriangle(), settings);
    QVERIFY(nearRow(glm::row(other->combined, 1), {0, 0, -1, 2}));
    QVERIFY(nearRow(glm::row(other->combined, 2), {0, 1, 0, 3}));
}

void TestPipeline::combinedIsFitTimesViewTimesOperations()
{
    Settings settings;
    settings.operations = {Operation::scale({2, 1, 1})};
    settings.viewPitchDegrees = 20;
    settings.viewYawDegrees = -35;
    const auto t = run(oneTriangle(), settings);
    const glm::dmat4 expected = t->fit * viewRotation(20, -35) * scaling({2, 1, 1});
    for (int r = 0; r < 4; ++r)
        QVERIFY(nearRow(glm::row(t->combined, r), glm::row(expected, r)));
    QVERIFY(nearRow(glm::row(t->view, 0), glm::row(viewRotation(20, -35), 0)));
}

void TestPipeline::fitFillsTheWindowInOneDirection()
{
    // 20 wide, 10 high into 600x600: s = 30, the height 300 centred from y = 150 to 450.
    const auto t = run(oneTriangle(), Settings());
    QVERIFY(near(t->screenBox.min, {0, 150, 0}));
    QVERIFY(near(t->screenBox.max, {600, 450, 0}));
    QVERIFY(nearRow(glm::row(t->fit, 0), {30, 0, 0, 0}));
    QVERIFY(nearRow(glm::row(t->fit, 1), {0, 30, 0, 150}));
    QVERIFY(nearRow(glm::row(t->fit, 2), {0, 0, 30, 0}));
    QCOMPARE(t->polygons[0].rowCount, 300);
}

void TestPipeline::noFitKeepsTheCoordinates()
{
    Settings settings;
    settings.fit = false;
    const auto t = run(oneTriangle(), settings);
    QCOMPARE(t->screenVertices[2], glm::dvec3(20, 10, 0));
    QCOMPARE(t->polygons[0].rowCount, 10);
}

void TestPipeline::vertexNormalsAverageTheFaces()
{
    // A roof: two triangles folded along the ridge from (0,0,0) to (0,10,0), one in the plane
    // z = x, one in z = -x, both facing the viewer.
    auto scene = std::make_shared<Scene>();
    scene->addPolygon({{0, 0, 0}, {0, 10, 0}, {10, 10, 10}}, {255, 255, 255});
    scene->addPolygon({{0, 0, 0}, {-10, 10, 10}, {0, 10, 0}}, {255, 255, 255});
    scene->lights.push_back(Light{});
    Settings settings;
    settings.fit = false;
    settings.shading = Shading::Gouraud;
    const auto t = run(scene, settings);
    // Face 0: (0,10,0) x (10,0,10) = (100, 0, -100). Face 1: (-10,10,10) x (10,0,-10) =
    // (-100, 0, -100). On the shared ridge the average is (0, 0, -1).
    QVERIFY(near(t->polygons[0].unitNormal(), glm::normalize(glm::dvec3(1, 0, -1))));
    QVERIFY(near(t->polygons[1].unitNormal(), glm::normalize(glm::dvec3(-1, 0, -1))));
    QVERIFY(near(t->vertexNormals[0], {0, 0, -1}));
    QVERIFY(near(t->vertexNormals[1], {0, 0, -1}));
    QVERIFY(near(t->vertexNormals[2], glm::normalize(glm::dvec3(1, 0, -1))));
    // Gouraud colour at a ridge vertex: ambient 0.5 + cos 1 = 1.5, clamped to 1.
    QVERIFY(near(t->cornerColours[0], glm::dvec3(1)));
    // At the outer vertex 0.5 + cos 45 = 1.2071 clamps too; with no ambient light the cosine
    // shows: 0.7071 at the outer vertex, 1 on the ridge.
    settings.ambient = glm::dvec3(0);
    const auto dim = run(scene, settings);
    QVERIFY(near(dim->cornerColours[2], glm::dvec3(0.707107f)));
    QVERIFY(near(dim->cornerColours[0], glm::dvec3(1)));
}

void TestPipeline::gouraudOfAFlatFaceIsFlat()
{
    Settings settings;
    settings.ambient = glm::dvec3(0.1f);
    settings.lights = std::vector<Light>{{{0.3f, 0.4f, -1}, {0.7f, 0.8f, 0.9f}}};
    for (Shading shading : {Shading::Gouraud, Shading::Phong}) {
        settings.shading = shading;
        const auto t = run(oneTriangle(), settings);
        const glm::dvec3 flat = t->polygons[0].colour;
        for (size_t i = 0; i < t->finalBuffers.pixelCount(); ++i)
            if (t->finalBuffers.owner[i] == 0)
                QVERIFY(near(glm::dvec3(t->finalBuffers.colour[i]), flat, 1e-5));
    }
}

void TestPipeline::smallSceneHasNoCheckpoint()
{
    const auto t = run(oneTriangle(), Settings());
    QVERIFY(t->log.size() < 600 * 600);
    QVERIFY(t->checkpoints.empty());
    QCOMPARE(t->log.polygonEnd(t->polygonCount() - 1), t->log.size());
}

QTEST_APPLESS_MAIN(TestPipeline)
#include "tst_pipeline.moc"
