// SPDX-License-Identifier: MIT
// The convention setting, held to the figures of the COMP261 assignment's own unit tests
// (EdgeListTests, ZBufferTests, ShadingTests, PolygonHidingTests, RotationTests), each worked
// out again here by hand: under comp261 where the figure is the convention's, under both where
// it does not depend on it.
#include "colourimage.h"
#include "cursor.h"
#include "edgelist.h"
#include "pipeline.h"
#include "settingsreader.h"
#include "transforms.h"

#include <QTest>

#include <cmath>

using namespace pipestep;

class TestConvention : public QObject {
    Q_OBJECT
private slots:
    void namesReadBack();
    void edgeListOfTheNiceTriangles();
    void edgeListOfTheMeanTriangle();
    void zBufferFillsAndKeepsTheNearest();
    void zBufferColoursBetweenTheLines();
    void shadingIsTruncatedToEightBits();
    void aTypedFractionGivesTheCoursesWholeNumber();
    void theCoursesAmbientGoesWithItsConvention();
    void hidingIsTheSameUnderBoth();
    void rotationIsTheSameUnderBoth();
    void sharedEdgesStayWatertight();
};

namespace {
const Convention both[] = {Convention::PixelCentres, Convention::Comp261};

// Polygon 0 of a scene, corners as given, for its edge list.
std::vector<EdgeRow> rowsOf(std::initializer_list<glm::dvec3> corners, Convention convention)
{
    std::vector<glm::dvec3> vertices(corners);
    std::vector<uint32_t> indices;
    for (uint32_t k = 0; k < vertices.size(); ++k)
        indices.push_back(k);
    std::vector<EdgeRow> rows;
    edgeList({vertices.data(), indices.data(), static_cast<int>(vertices.size())}, 20, rows,
             nullptr, runRules(0, convention).edgeList);
    return rows;
}

const EdgeRow* rowAt(const std::vector<EdgeRow>& rows, int y)
{
    for (const EdgeRow& row : rows)
        if (row.y == y)
            return &row;
    return nullptr;
}

Settings windowOf(int side, Convention convention)
{
    Settings s;
    s.width = s.height = side;
    s.fit = false;
    s.convention = convention;
    return s;
}
} // namespace

void TestConvention::namesReadBack()
{
    for (const Convention c : both)
        QCOMPARE(conventionFromName(conventionName(c)), std::optional(c));
    QCOMPARE(conventionName(Convention::Comp261), std::string("comp261"));
    QVERIFY(!conventionFromName("centres"));
}

void TestConvention::edgeListOfTheNiceTriangles()
{
    // (0, 0) (0, 10) (10, 0): the edge from (0, 10) to (10, 0) is x = 10 - y. Sampled at y:
    // row 5 runs from 0 to 5, row 0 from 0 to 10, and row 10 is the vertex (0, 10) alone.
    const auto rows = rowsOf({{0, 0, 0}, {0, 10, 0}, {10, 0, 0}}, Convention::Comp261);
    QCOMPARE(rows.size(), size_t(11));
    QCOMPARE(rowAt(rows, 5)->xL, 0.0);
    QCOMPARE(rowAt(rows, 5)->xR, 5.0);
    QCOMPARE(rowAt(rows, 0)->xL, 0.0);
    QCOMPARE(rowAt(rows, 0)->xR, 10.0);
    QCOMPARE(rowAt(rows, 10)->xL, 0.0);
    QCOMPARE(rowAt(rows, 10)->xR, 0.0);
    QVERIFY(rowAt(rows, 10)->endRow); // in the list, not drawn
    QVERIFY(!rowAt(rows, 9)->endRow);
    // At pixel centres the same row is at y = 5.5: xR = 4.5, and there is no row 10.
    const auto centres = rowsOf({{0, 0, 0}, {0, 10, 0}, {10, 0, 0}}, Convention::PixelCentres);
    QCOMPARE(rowAt(centres, 5)->xR, 4.5);
    QVERIFY(!rowAt(centres, 10));

    // (0, 0, 0) (0, 10, 10) (10, 0, 10): z = y along the left edge, 10 along the right.
    const auto z = rowsOf({{0, 0, 0}, {0, 10, 10}, {10, 0, 10}}, Convention::Comp261);
    QCOMPARE(rowAt(z, 5)->zL, 5.0);
    QCOMPARE(rowAt(z, 5)->zR, 10.0);
    QCOMPARE(rowAt(z, 0)->zL, 0.0);
    QCOMPARE(rowAt(z, 0)->zR, 10.0);
    QCOMPARE(rowAt(z, 10)->zL, 10.0);
    QCOMPARE(rowAt(z, 10)->zR, 10.0);
}

void TestConvention::edgeListOfTheMeanTriangle()
{
    // (0, 0, 0) (0, 6, 11) (7, 0, 3) at row 4: the left edge x = 0, z = 11 x 4 / 6 = 7.33333;
    // the right one from (7, 0, 3) to (0, 6, 11), t = 4 / 6: x = 7 - 7 t = 2.33333,
    // z = 3 + 8 t = 8.33333.
    const auto rows = rowsOf({{0, 0, 0}, {0, 6, 11}, {7, 0, 3}}, Convention::Comp261);
    const EdgeRow* row = rowAt(rows, 4);
    QVERIFY(row);
    QVERIFY(std::abs(row->xL - 0.0) < 1e-3);
    QVERIFY(std::abs(row->xR - 2.33333) < 1e-3);
    QVERIFY(std::abs(row->zL - 7.33333) < 1e-3);
    QVERIFY(std::abs(row->zR - 8.33333) < 1e-3);
}

void TestConvention::zBufferFillsAndKeepsTheNearest()
{
    // A square over the whole 10 x 10 window at z = 25 writes every pixel; one behind it at
    // z = 75 writes none. The same under both conventions.
    for (const Convention c : both) {
        auto scene = std::make_shared<Scene>();
        scene->addPolygon({{0, 0, 25}, {0, 10, 25}, {10, 10, 25}, {10, 0, 25}}, {100, 0, 0});
        scene->addPolygon({{0, 0, 75}, {0, 10, 75}, {10, 10, 75}, {10, 0, 75}}, {0, 100, 0});
        scene->lights.push_back(Light{});
        const auto trace = run(scene, windowOf(10, c));
        QVERIFY(trace);
        QCOMPARE(trace->polygons[0].pixelsDrawn, 100u);
        QCOMPARE(trace->polygons[1].pixelsDrawn, 0u);
        for (const float depth : trace->finalBuffers.depth)
            QCOMPARE(depth, 25.0f);
    }
}

void TestConvention::zBufferColoursBetweenTheLines()
{
    // (0, 0) (0, 10) (10, 10): row y runs from xL = 0 to xR = y, so pixel (x, y) is drawn iff
    // x < y, and row 0 not at all. Sampled at whole x: x < y; at centres: x + 0.5 < y + 0.5.
    for (const Convention c : both) {
        auto scene = std::make_shared<Scene>();
        scene->addPolygon({{0, 0, 25}, {0, 10, 25}, {10, 10, 25}}, {100, 0, 0});
        scene->lights.push_back(Light{});
        const auto trace = run(scene, windowOf(10, c));
        for (int y = 0; y < 10; ++y)
            for (int x = 0; x < 10; ++x)
                QCOMPARE(trace->finalBuffers.owner[static_cast<size_t>(y) * 10 + x],
                         x < y ? 0 : -1);
    }
}

void TestConvention::shadingIsTruncatedToEightBits()
{
    // The triangle (0, 0, 5) (5, 10, 5) (10, 0, 5): n = (5, 10, 0) x (5, -10, 0) = (0, 0, -100),
    // n^ = (0, 0, -1). Light colours are intensities of 255.
    struct Case {
        const char* name;
        glm::dvec3 reflectance, direction, light, ambient; // light and ambient 0-255
        QRgb comp261, centres;
    };
    const Case cases[] = {
        // Ambient only: 10 / 255 of 255: 10 either way.
        {"ambient only",
         {255, 255, 255},
         {0, 0, -1},
         {0, 0, 0},
         {10, 10, 10},
         qRgb(10, 10, 10),
         qRgb(10, 10, 10)},
        // Straight on, cos = 1: r = 255 x (100 / 255) (100 / 255) = 39.2 -> 39; g and b 100.
        {"straight on",
         {100, 100, 255},
         {0, 0, -1},
         {100, 255, 100},
         {0, 0, 0},
         qRgb(39, 100, 100),
         qRgb(39, 100, 100)},
        // From behind, cos = -1: the light adds nothing, the ambient 10 stays.
        {"backlit",
         {255, 255, 255},
         {0, 0, 1},
         {255, 0, 0},
         {10, 10, 10},
         qRgb(10, 10, 10),
         qRgb(10, 10, 10)},
        // Angled: cos = 1 / |(-2.5, -1, -1)| = 1 / sqrt(8.25) = 0.348155. r = 255 x 0.392157 x
        // 0.348155 x 0.392157 = 13.65; g = 255 x 0.348155 x 0.392157 = 34.82; b the same.
        // Truncated (13, 34, 34), the course's; rounded (14, 35, 35).
        {"angled",
         {100, 100, 255},
         {-2.5, -1, -1},
         {100, 255, 100},
         {0, 0, 0},
         qRgb(13, 34, 34),
         qRgb(14, 35, 35)},
    };
    for (const Case& k : cases)
        for (const Convention c : both) {
            auto scene = std::make_shared<Scene>();
            scene->addPolygon({{0, 0, 5}, {5, 10, 5}, {10, 0, 5}}, k.reflectance);
            Light light;
            light.direction = k.direction;
            light.intensity = k.light / 255.0;
            scene->lights.push_back(light);
            Settings s = windowOf(12, c);
            s.ambient = k.ambient / 255.0;
            const auto trace = run(scene, s);
            QVERIFY(trace);
            QCOMPARE(trace->polygons[0].status, PolygonStatus::Visible);
            const QImage image = colourImage(*trace, trace->finalBuffers);
            const QRgb expected = c == Convention::Comp261 ? k.comp261 : k.centres;
            QVERIFY2((image.pixel(5, 3) & 0xffffff) == (expected & 0xffffff),
                     qPrintable(QStringLiteral("%1 under %2: (%3, %4, %5)")
                                    .arg(k.name, QString::fromStdString(conventionName(c)))
                                    .arg(qRed(image.pixel(5, 3)))
                                    .arg(qGreen(image.pixel(5, 3)))
                                    .arg(qBlue(image.pixel(5, 3)))));
        }
}

void TestConvention::aTypedFractionGivesTheCoursesWholeNumber()
{
    // The light 100 of 255 typed as a person would, 0.392156862745098, on a reflectance of 255,
    // straight on: the course's whole numbers give 255 x 100 / 255 = 100. In doubles 255 x
    // 0.392156862745098 is just under 100, which truncation would make 99.
    const double typed = 0.392156862745098;
    QVERIFY(typed * 255.0 < 100.0);
    for (const double intensity : {typed, 100.0 / 255.0})
        for (const Convention c : both) {
            auto scene = std::make_shared<Scene>();
            scene->addPolygon({{0, 0, 5}, {5, 10, 5}, {10, 0, 5}}, {255, 255, 255});
            Light light;
            light.direction = {0, 0, -1};
            light.intensity = glm::dvec3(intensity);
            scene->lights.push_back(light);
            Settings s = windowOf(12, c);
            s.ambient = glm::dvec3(0.0);
            const auto trace = run(scene, s);
            QVERIFY(trace);
            const QRgb pixel = colourImage(*trace, trace->finalBuffers).pixel(5, 3);
            QCOMPARE(qRed(pixel), 100);
            QCOMPARE(qBlue(pixel), 100);
            QCOMPARE(colourByte(trace->polygons[0].colour.g, c == Convention::Comp261), 100);
        }
    // A value truly below a whole number still truncates: 99.9 of 255 is 99.
    QCOMPARE(colourByte(99.9 / 255.0, true), 99);
    QCOMPARE(colourByte(99.9 / 255.0, false), 100);
}

void TestConvention::theCoursesAmbientGoesWithItsConvention()
{
    // The course GUI's ambient slider starts at 128 of 255: under comp261 that is the default,
    // under the lecture's convention 0.5; one given stays as given.
    QCOMPARE(defaultAmbient(Convention::PixelCentres), glm::dvec3(0.5));
    QCOMPARE(defaultAmbient(Convention::Comp261), glm::dvec3(128.0 / 255.0));
    Settings s;
    setConvention(s, Convention::Comp261);
    QCOMPARE(s.ambient, glm::dvec3(128.0 / 255.0));
    setConvention(s, Convention::PixelCentres);
    QCOMPARE(s.ambient, glm::dvec3(0.5));
    s.ambient = glm::dvec3(0.2);
    setConvention(s, Convention::Comp261);
    QCOMPARE(s.ambient, glm::dvec3(0.2));
    // A settings file: the convention alone brings its ambient, with one it keeps that.
    Settings read;
    ReadError error;
    QVERIFY(readSettingsText(R"({"convention": "comp261"})", "a.json", read, error));
    QCOMPARE(read.ambient, glm::dvec3(128.0 / 255.0));
    Settings given;
    QVERIFY(readSettingsText(R"({"ambient": [0.5, 0.5, 0.5], "convention": "comp261"})", "b.json",
                             given, error));
    QCOMPARE(given.ambient, glm::dvec3(0.5));
    // Levels as the course's sliders give them, in settings files and lessons alike.
    Settings sliders;
    QVERIFY(readSettingsText(R"({"ambient": ["128/255", "64/255", 0.25],
        "lights": [{"direction": [0, 0, -1], "intensity": ["100/255", "255/255", 1]}]})",
                             "c.json", sliders, error));
    QCOMPARE(sliders.ambient, glm::dvec3(128.0 / 255.0, 64.0 / 255.0, 0.25));
    QCOMPARE(sliders.lights->at(0).intensity, glm::dvec3(100.0 / 255.0, 1.0, 1.0));
    for (const char* bad : {R"({"ambient": ["128/256", 0, 0]})", R"({"ambient": ["x/255", 0, 0]})",
                            R"({"ambient": ["128", 0, 0]})"}) {
        Settings kept;
        QVERIFY(!readSettingsText(bad, "d.json", kept, error));
        QVERIFY2(error.message().find("must be a number, or N/255 as the course's sliders give "
                                      "it (\"128/255\")") != std::string::npos,
                 error.message().c_str());
        QCOMPARE(kept.ambient, glm::dvec3(0.5)); // nothing taken
    }
    // A white polygon lit edge-on (cos = 0), ambient alone: the course's (int) (255 x 128/255)
    // = 128, where an ambient of 0.5 truncates 127.5 to 127.
    auto scene = std::make_shared<Scene>();
    scene->addPolygon({{0, 0, 5}, {5, 10, 5}, {10, 0, 5}}, {255, 255, 255});
    Light edgeOn;
    edgeOn.direction = {1, 0, 0}; // cos = 0: ambient alone
    scene->lights.push_back(edgeOn);
    Settings course = windowOf(12, Convention::PixelCentres);
    setConvention(course, Convention::Comp261);
    const auto trace = run(scene, course);
    QVERIFY(trace);
    QCOMPARE(qRed(colourImage(*trace, trace->finalBuffers).pixel(5, 3)), 128);
    Settings half = windowOf(12, Convention::Comp261);
    half.ambient = glm::dvec3(0.5);
    const auto halfTrace = run(scene, half);
    QCOMPARE(qRed(colourImage(*halfTrace, halfTrace->finalBuffers).pixel(5, 3)), 127);
}

void TestConvention::hidingIsTheSameUnderBoth()
{
    // n.z = a_x b_y - a_y b_x with a = v2 - v1, b = v3 - v2, hidden iff n.z > 0:
    // (10,5,5) (2,3,2) (9,5,4): a = (-8,-2,-3), b = (7,2,2): -16 + 14 = -2, shown.
    // (-2,6,3) (1,5,7) (3,6,1): a = (3,-1,4), b = (2,1,-6): 3 + 2 = 5, hidden.
    // (1,1,0) (2,1,0) (1,2,0): a = (1,0,0), b = (-1,1,0): 1, hidden.
    // (2,6,3) (1,5,7) (3,6,1): a = (-1,-1,4), b = (2,1,-6): -1 + 2 = 1, hidden.
    for (const Convention c : both) {
        auto scene = std::make_shared<Scene>();
        scene->addPolygon({{10, 5, 5}, {2, 3, 2}, {9, 5, 4}}, {0, 0, 0});
        scene->addPolygon({{-2, 6, 3}, {1, 5, 7}, {3, 6, 1}}, {0, 0, 0});
        scene->addPolygon({{1, 1, 0}, {2, 1, 0}, {1, 2, 0}}, {0, 0, 0});
        scene->addPolygon({{2, 6, 3}, {1, 5, 7}, {3, 6, 1}}, {0, 0, 0});
        scene->lights.push_back(Light{});
        const auto trace = run(scene, windowOf(20, c));
        QCOMPARE(trace->polygons[0].status, PolygonStatus::Visible);
        for (int p = 1; p < 4; ++p)
            QCOMPARE(trace->polygons[p].status, PolygonStatus::Culled);
        QCOMPARE(trace->polygons[0].normal.z, -2.0);
        QCOMPARE(trace->polygons[1].normal.z, 5.0);
    }
}

void TestConvention::rotationIsTheSameUnderBoth()
{
    // Ry(0.3) (10, 5, 5) = (10 cos 0.3 + 5 sin 0.3, 5, -10 sin 0.3 + 5 cos 0.3)
    //                    = (11.03097, 5, 1.82148);
    // Rx(0.6) (10, 5, 5) = (10, 5 cos 0.6 - 5 sin 0.6, 5 sin 0.6 + 5 cos 0.6)
    //                    = (10, 1.30347, 6.94989).
    const glm::dvec3 y = transformPoint(rotationY(0.3), {10, 5, 5});
    const glm::dvec3 x = transformPoint(rotationX(0.6), {10, 5, 5});
    QVERIFY(std::abs(y.x - 11.03097) < 1e-4 && y.y == 5.0 && std::abs(y.z - 1.82148) < 1e-4);
    QVERIFY(x.x == 10.0 && std::abs(x.y - 1.30347) < 1e-4 && std::abs(x.z - 6.94989) < 1e-4);
    // And the pipeline's view rotation turns a vertex so, whatever the convention.
    for (const Convention c : both) {
        auto scene = std::make_shared<Scene>();
        scene->addPolygon({{10, 5, 5}, {0, 0, 0}, {1, 0, 0}}, {0, 0, 0});
        scene->lights.push_back(Light{});
        Settings s = windowOf(20, c);
        s.viewYawDegrees = 0.3 * 180.0 / M_PI;
        const auto trace = run(scene, s);
        QVERIFY(std::abs(trace->viewVertices[0].x - 11.03097) < 1e-4);
        QVERIFY(std::abs(trace->viewVertices[0].z - 1.82148) < 1e-4);
    }
}

void TestConvention::sharedEdgesStayWatertight()
{
    // Two triangles sharing the edge (1, 1) - (10, 9), and the quad they make drawn whole:
    // every pixel of the quad is drawn by exactly one of the two, none twice, none left, under
    // both conventions.
    for (const Convention c : both) {
        auto pair = std::make_shared<Scene>();
        pair->addPolygon({{1, 1, 1}, {1, 9, 1}, {10, 9, 1}}, {230, 120, 40});
        pair->addPolygon({{1, 1, 1}, {10, 9, 1}, {11, 1, 1}}, {60, 140, 230});
        pair->lights.push_back(Light{});
        auto quad = std::make_shared<Scene>();
        quad->addPolygon({{1, 1, 1}, {1, 9, 1}, {10, 9, 1}, {11, 1, 1}}, {230, 120, 40});
        quad->lights.push_back(Light{});
        const auto two = run(pair, windowOf(12, c));
        const auto one = run(quad, windowOf(12, c));
        Cursor cursor(two);
        cursor.seek(cursor.stepCount() - 1);
        int covered = 0;
        for (int y = 0; y < 12; ++y)
            for (int x = 0; x < 12; ++x) {
                const size_t i = static_cast<size_t>(y) * 12 + x;
                const bool inQuad = one->finalBuffers.owner[i] >= 0;
                QCOMPARE(two->finalBuffers.owner[i] >= 0, inQuad);
                QVERIFY(cursor.pixelHistory(x, y).attempts.size() <= 1);
                covered += inQuad;
            }
        QVERIFY(covered > 60);
    }
}

QTEST_MAIN(TestConvention)
#include "tst_convention.moc"
