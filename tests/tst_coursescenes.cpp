// SPDX-License-Identifier: MIT
// Scene files as users open them: the lessons' own and the course's (tests/data/scenes), each
// loaded with its polygon count and rendered,
// every pixel's owner and depth checked against a brute-force z-buffer.
#include "bruteforce.h"
#include "pipeline.h"
#include "sceneloader.h"

#include <QDir>
#include <QTest>

#include <cmath>

using namespace pipestep;

class TestCourseScenes : public QObject {
    Q_OBJECT
private slots:
    void lessonScenesRender_data();
    void lessonScenesRender();
    void loadsAndRenders_data();
    void loadsAndRenders();
    void formatsAAndBAgree();
};

namespace {

// The run's final z-buffer against the brute-force one, worked out on the run's screen-space
// vertices (the transforms are tested on their own): every pixel where the reference is not on
// an edge or a tie has the reference's owner, at its depth.
void matchesBruteForce(const Trace& trace)
{
    Scene screen;
    for (int p = 0; p < trace.polygonCount(); ++p) {
        const int n = static_cast<int>(trace.scene->polygons[p].vertexCount);
        screen.polygons.push_back({static_cast<uint32_t>(screen.indices.size()),
                                   static_cast<uint32_t>(n), trace.scene->polygons[p].reflectance});
        for (int k = 0; k < n; ++k) {
            screen.indices.push_back(static_cast<uint32_t>(screen.vertices.size()));
            screen.vertices.push_back(trace.screenVertex(p, k));
        }
    }
    int compared = 0, ambiguous = 0, drawn = 0;
    for (int y = 0; y < trace.height(); ++y)
        for (int x = 0; x < trace.width(); ++x) {
            const size_t i = static_cast<size_t>(y) * trace.width() + x;
            drawn += trace.finalBuffers.owner[i] >= 0;
            const bruteforce::Reference ref = bruteforce::nearestPolygon(screen, x + 0.5, y + 0.5);
            if (ref.ambiguous) {
                ++ambiguous;
                continue;
            }
            ++compared;
            const int owner = trace.finalBuffers.owner[i];
            QVERIFY2(owner == ref.owner,
                     qPrintable(QString("pixel (%1, %2): owner %3, reference %4")
                                    .arg(x)
                                    .arg(y)
                                    .arg(owner)
                                    .arg(ref.owner)));
            if (owner >= 0)
                QVERIFY2(std::abs(trace.finalBuffers.depth[i] - ref.depth) <=
                             1e-5 * std::max(1.0, std::abs(ref.depth)),
                         qPrintable(QString("pixel (%1, %2): z %3, reference %4")
                                        .arg(x)
                                        .arg(y)
                                        .arg(trace.finalBuffers.depth[i])
                                        .arg(ref.depth)));
        }
    // Edges and ties are few: nearly every pixel is compared, and the picture is not empty.
    QVERIFY2(ambiguous * 20 < compared, qPrintable(QString::number(ambiguous)));
    QVERIFY(drawn > 0);
}

} // namespace

void TestCourseScenes::lessonScenesRender_data()
{
    QTest::addColumn<QString>("file");
    QTest::addColumn<int>("polygons");
    const QString lessons = QStringLiteral(PIPESTEP_SOURCE_DIR "/lessons/");
    QTest::newRow("blocks") << lessons + "08-z-buffer/blocks.txt" << 24;
    QTest::newRow("crossing") << lessons + "08-z-buffer/crossing.txt" << 3;
    QTest::newRow("cube") << lessons + "05-hidden-polygons/cube.txt" << 12;
    QTest::newRow("torus") << lessons + "09-whole-pipeline/torus.txt" << 400;
}

void TestCourseScenes::lessonScenesRender()
{
    QFETCH(QString, file);
    QFETCH(int, polygons);
    auto scene = std::make_shared<Scene>();
    LoadError error;
    QVERIFY2(loadScene(file, *scene, error), qPrintable(error.message()));
    QCOMPARE(static_cast<int>(scene->polygons.size()), polygons);
    Settings settings; // fitted to a smaller window than the course's, for the reference's sake
    settings.width = 320;
    settings.height = 240;
    matchesBruteForce(*run(scene, settings));
    // Turned, so that the view and the fit have work to do.
    Settings turned = settings;
    turned.viewYawDegrees = 35;
    turned.viewPitchDegrees = -20;
    matchesBruteForce(*run(scene, turned));
}

void TestCourseScenes::loadsAndRenders_data()
{
    QTest::addColumn<QString>("file");
    QTest::addColumn<int>("polygons");
    QTest::addColumn<QString>("format");
    QTest::newRow("tetras, format A") << "comp261-a-tetras.txt" << 12 << "comp261-a";
    QTest::newRow("bigboxes, far from the origin") << "comp261-a-bigboxes.txt" << 24 << "comp261-a";
    QTest::newRow("shapes, intersecting blocks") << "comp261-a-shapes.txt" << 144 << "comp261-a";
    QTest::newRow("ball") << "comp261-a-ball.txt" << 320 << "comp261-a";
    QTest::newRow("car, trailing spaces, non-unit light")
        << "comp261-a-car.txt" << 324 << "comp261-a";
    QTest::newRow("monkey") << "comp261-a-monkey.txt" << 968 << "comp261-a";
    QTest::newRow("tetras, format B") << "comp261-b-tetras.txt" << 12 << "comp261-b";
    QTest::newRow("car, format B") << "comp261-b-car.txt" << 324 << "comp261-b";
}

void TestCourseScenes::loadsAndRenders()
{
    QFETCH(QString, file);
    QFETCH(int, polygons);
    QFETCH(QString, format);
    const QDir scenes(PIPESTEP_COURSE_SCENES);
    if (!scenes.exists())
        QFAIL("the course scenes are missing from tests/data/scenes");
    auto scene = std::make_shared<Scene>();
    LoadError error;
    QVERIFY2(loadScene(scenes.filePath(file), *scene, error), qPrintable(error.message()));
    QCOMPARE(static_cast<int>(scene->polygons.size()), polygons);
    QCOMPARE(QString::fromStdString(scene->format), format);
    QCOMPARE(scene->lights.size(), size_t(1));

    Settings settings; // fitted to a window a quarter the course's, for the reference's sake
    settings.width = settings.height = 300;
    const auto trace = run(scene, settings);
    int counted = 0;
    for (int s = 0; s < 4; ++s)
        counted += trace->statusCounts[s];
    QCOMPARE(counted, polygons);
    // Closed models show about half their faces; something is drawn, nothing is clipped when
    // fitted, and every drawn depth is a real number.
    QVERIFY(trace->statusCount(PolygonStatus::Visible) > 0);
    QVERIFY(trace->statusCount(PolygonStatus::Culled) > 0);
    QCOMPARE(trace->statusCount(PolygonStatus::Clipped), 0);
    QVERIFY(trace->screenBox.min.x >= -1e-3f && trace->screenBox.max.x <= 300.001f);
    QVERIFY(trace->screenBox.min.y >= -1e-3f && trace->screenBox.max.y <= 300.001f);
    matchesBruteForce(*trace);
}

void TestCourseScenes::formatsAAndBAgree()
{
    // The same tetrahedra in both formats: the same polygons, colours and light.
    const QDir scenes(PIPESTEP_COURSE_SCENES);
    if (!scenes.exists())
        QFAIL("the course scenes are missing from tests/data/scenes");
    Scene a, b;
    LoadError error;
    QVERIFY(loadScene(scenes.filePath("comp261-a-tetras.txt"), a, error));
    QVERIFY(loadScene(scenes.filePath("comp261-b-tetras.txt"), b, error));
    QCOMPARE(a.vertices, b.vertices);
    QCOMPARE(a.lights[0].direction, b.lights[0].direction);
    for (size_t p = 0; p < a.polygons.size(); ++p)
        QCOMPARE(a.polygons[p].reflectance, b.polygons[p].reflectance);
}

QTEST_APPLESS_MAIN(TestCourseScenes)
#include "tst_coursescenes.moc"
