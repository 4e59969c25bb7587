// The course's own scene files, as users will open them: each loads with its polygon count
// and renders. Skipped when ../shared/scenes is not beside the project.
#include "pipeline.h"
#include "sceneloader.h"

#include <QDir>
#include <QTest>

#include <cmath>

using namespace pipestep;

class TestCourseScenes : public QObject {
    Q_OBJECT
private slots:
    void loadsAndRenders_data();
    void loadsAndRenders();
    void formatsAAndBAgree();
};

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
    const QDir scenes(PIPESTEP_SHARED_SCENES);
    if (!scenes.exists())
        QSKIP("../shared/scenes is not beside the project");
    auto scene = std::make_shared<Scene>();
    LoadError error;
    QVERIFY2(loadScene(scenes.filePath(file), *scene, error), qPrintable(error.message()));
    QCOMPARE(static_cast<int>(scene->polygons.size()), polygons);
    QCOMPARE(QString::fromStdString(scene->format), format);
    QCOMPARE(scene->lights.size(), size_t(1));

    const auto trace = run(scene, Settings());
    int counted = 0;
    for (int s = 0; s < 4; ++s)
        counted += trace->statusCounts[s];
    QCOMPARE(counted, polygons);
    // Closed models show about half their faces; something is drawn, nothing is clipped when
    // fitted, and every drawn depth is a real number.
    QVERIFY(trace->statusCount(PolygonStatus::Visible) > 0);
    QVERIFY(trace->statusCount(PolygonStatus::Culled) > 0);
    QCOMPARE(trace->statusCount(PolygonStatus::Clipped), 0);
    QVERIFY(trace->screenBox.min.x >= -1e-3f && trace->screenBox.max.x <= 600.001f);
    QVERIFY(trace->screenBox.min.y >= -1e-3f && trace->screenBox.max.y <= 600.001f);
    size_t drawn = 0;
    for (size_t i = 0; i < trace->finalBuffers.pixelCount(); ++i)
        if (trace->finalBuffers.owner[i] >= 0) {
            ++drawn;
            QVERIFY(std::isfinite(trace->finalBuffers.depth[i]));
        }
    QVERIFY(drawn > 1000);
}

void TestCourseScenes::formatsAAndBAgree()
{
    // The same tetrahedra in both formats: the same polygons, colours and light.
    const QDir scenes(PIPESTEP_SHARED_SCENES);
    if (!scenes.exists())
        QSKIP("../shared/scenes is not beside the project");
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
