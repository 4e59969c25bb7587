// SPDX-License-Identifier: MIT
// Stage 1 and 2 matrices, checked against values worked out by hand from the lecture's
// formulas (cos 0.3 = 0.955336, sin 0.3 = 0.295520, cos 0.6 = 0.825336, sin 0.6 = 0.564642).
#include "explanation.h"
#include "pipeline.h"
#include "transforms.h"

#include <QTest>

#include <glm/gtc/matrix_access.hpp>

using namespace pipestep;

Q_DECLARE_METATYPE(glm::dvec3)
Q_DECLARE_METATYPE(glm::dmat4)

namespace {
bool near(glm::dvec3 a, glm::dvec3 b, double eps = 1e-4)
{
    return glm::all(glm::lessThanEqual(glm::abs(a - b), glm::dvec3(eps)));
}

QByteArray text(glm::dvec3 v)
{
    return QByteArray::number(v.x) + ", " + QByteArray::number(v.y) + ", " +
           QByteArray::number(v.z);
}

// A matrix from its rows, as the slides write it.
glm::dmat4 fromRows(std::initializer_list<std::initializer_list<float>> rows)
{
    glm::dmat4 m(0.0f);
    int r = 0;
    for (auto row : rows) {
        int c = 0;
        for (float v : row)
            m[c++][r] = v;
        ++r;
    }
    return m;
}

bool nearMatrix(const glm::dmat4& a, const glm::dmat4& b)
{
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            if (std::abs(a[c][r] - b[c][r]) > 1e-5f)
                return false;
    return true;
}
} // namespace

class TestTransforms : public QObject {
    Q_OBJECT
private slots:
    void theFitIsWorkedFromTheBox();
    void eachOperationIsShownInMathsForm();
    void aVertexThroughMIsWorkedRowByRow();
    void onePoint_data();
    void onePoint();
    void translationIsInTheLastColumn();
    void translationFollowedByRotation();
    void viewRotationIsPitchAfterYaw();
    void directionsIgnoreTranslation();
    void fitScalesUniformlyAndCentres();
    void fitOfAFlatBoxUsesTheOtherSide();
};

void TestTransforms::onePoint_data()
{
    QTest::addColumn<glm::dmat4>("matrix");
    QTest::addColumn<glm::dvec3>("point");
    QTest::addColumn<glm::dvec3>("expected");

    QTest::newRow("translate (1,2,3) by (10,-5,2)")
        << translation({10, -5, 2}) << glm::dvec3(1, 2, 3) << glm::dvec3(11, -3, 5);
    QTest::newRow("scale (1,2,3) by (2,3,-1)")
        << scaling({2, 3, -1}) << glm::dvec3(1, 2, 3) << glm::dvec3(2, 6, -3);
    QTest::newRow("Ry(0.3 rad) of (10,5,5), the handout's test")
        << rotationY(0.3f) << glm::dvec3(10, 5, 5) << glm::dvec3(11.0310f, 5, 1.8215f);
    QTest::newRow("Rx(0.6 rad) of (10,5,5), the handout's test")
        << rotationX(0.6f) << glm::dvec3(10, 5, 5) << glm::dvec3(10, 1.3035f, 6.9499f);
    QTest::newRow("Rz(90 deg) turns x onto y")
        << rotationZ(toRadians(90)) << glm::dvec3(1, 0, 0) << glm::dvec3(0, 1, 0);
    QTest::newRow("Rx(90 deg) turns y onto z")
        << rotationX(toRadians(90)) << glm::dvec3(0, 1, 0) << glm::dvec3(0, 0, 1);
    QTest::newRow("Ry(90 deg) turns z onto x")
        << rotationY(toRadians(90)) << glm::dvec3(0, 0, 1) << glm::dvec3(1, 0, 0);
    QTest::newRow("rotate-y 30 as an operation")
        << operationMatrix(Operation::rotate(OperationKind::RotateY, 30)) << glm::dvec3(2, 0, 0)
        << glm::dvec3(1.7320508f, 0, -1);
}

void TestTransforms::onePoint()
{
    QFETCH(glm::dmat4, matrix);
    QFETCH(glm::dvec3, point);
    QFETCH(glm::dvec3, expected);
    const glm::dvec3 actual = transformPoint(matrix, point);
    QVERIFY2(near(actual, expected), text(actual));
}

void TestTransforms::translationIsInTheLastColumn()
{
    // Row-major maths form: the row r, column 3 entry is the translation's r-th component.
    const glm::dmat4 t = translation({4, 5, 6});
    QCOMPARE(glm::row(t, 0), glm::dvec4(1, 0, 0, 4));
    QCOMPARE(glm::row(t, 1), glm::dvec4(0, 1, 0, 5));
    QCOMPARE(glm::row(t, 2), glm::dvec4(0, 0, 1, 6));
    QCOMPARE(glm::row(t, 3), glm::dvec4(0, 0, 0, 1));
}

void TestTransforms::translationFollowedByRotation()
{
    // The lecture: translate by (dx, dy, dz), then rotate about x, is the one matrix Rx * T.
    // Rx leaves x alone, so the top row keeps dx on its own: (1, 0, 0, dx); the other two rows
    // carry the rotated translation (c dy - s dz, s dy + c dz).
    const float c = 0.825336f, s = 0.564642f; // 0.6 rad
    const glm::dmat4 rxT = rotationX(0.6f) * translation({1, 2, 3});
    const glm::dmat4 expected =
        fromRows({{1, 0, 0, 1}, {0, c, -s, c * 2 - s * 3}, {0, s, c, s * 2 + c * 3}, {0, 0, 0, 1}});
    QVERIFY(nearMatrix(rxT, expected));

    // The other order rotates first and then translates: the translation column stays (1,2,3).
    const glm::dmat4 tRx = translation({1, 2, 3}) * rotationX(0.6f);
    const glm::dmat4 other = fromRows({{1, 0, 0, 1}, {0, c, -s, 2}, {0, s, c, 3}, {0, 0, 0, 1}});
    QVERIFY(nearMatrix(tRx, other));
    QVERIFY(!nearMatrix(rxT, tRx));

    // And on a point: (0,0,0) -> T -> (1,2,3) -> Rx -> (1, 2c - 3s, 2s + 3c).
    QVERIFY(near(transformPoint(rxT, {0, 0, 0}), {1, 2 * c - 3 * s, 2 * s + 3 * c}));
    QVERIFY(near(transformPoint(tRx, {0, 0, 0}), {1, 2, 3}));
}

void TestTransforms::viewRotationIsPitchAfterYaw()
{
    // V = Rx(pitch) * Ry(yaw): (10,5,5) through Ry(0.3 rad) gives (11.0310, 5, 1.8215); then
    // Rx(0.6 rad): y = 5c - 1.8215s = 3.0982, z = 5s + 1.8215c = 4.3265.
    const float degrees03 = 0.3f * 180.0f / 3.14159265f, degrees06 = 0.6f * 180.0f / 3.14159265f;
    const glm::dvec3 v = transformPoint(viewRotation(degrees06, degrees03), {10, 5, 5});
    QVERIFY2(near(v, {11.0310f, 3.0982f, 4.3265f}), text(v));
}

void TestTransforms::directionsIgnoreTranslation()
{
    const glm::dmat4 m = translation({100, 200, 300}) * rotationZ(toRadians(90));
    QVERIFY(near(transformDirection(m, {1, 0, 0}), {0, 1, 0}));
    QVERIFY(near(transformPoint(m, {1, 0, 0}), {100, 201, 300}));
}

void TestTransforms::fitScalesUniformlyAndCentres()
{
    // Box 40 wide, 20 high: s = min(600/40, 600/20) = 15; x fills 0..600; the height 300 is
    // centred: ty = (600 - 300)/2 + 15*20 = 450. z is scaled by the same 15.
    BoundingBox box;
    box.add({-10, -20, 5});
    box.add({30, 0, 7});
    const glm::dmat4 f = fitToWindow(box, 600, 600);
    QCOMPARE(glm::row(f, 0), glm::dvec4(15, 0, 0, 150));
    QCOMPARE(glm::row(f, 1), glm::dvec4(0, 15, 0, 450));
    QCOMPARE(glm::row(f, 2), glm::dvec4(0, 0, 15, 0));
    QVERIFY(near(transformPoint(f, {-10, -20, 5}), {0, 150, 75}));
    QVERIFY(near(transformPoint(f, {30, 0, 7}), {600, 450, 105}));
}

void TestTransforms::fitOfAFlatBoxUsesTheOtherSide()
{
    // All points on one vertical line: only the height can decide the scale.
    BoundingBox box;
    box.add({5, 0, 0});
    box.add({5, 10, 0});
    const glm::dmat4 f = fitToWindow(box, 800, 600);
    QVERIFY(near(transformPoint(f, {5, 0, 0}), {400, 0, 0}));
    QVERIFY(near(transformPoint(f, {5, 10, 0}), {400, 600, 0}));
}

void TestTransforms::theFitIsWorkedFromTheBox()
{
    // The box x -1 to 1 (width 2), y 0 to 1 (height 1) in a 600 x 600 window:
    // s = min(600 / 2, 600 / 1) = 300, t_x = (600 - 300 x 2) / 2 - 300 x (-1) = 300,
    // t_y = (600 - 300 x 1) / 2 - 300 x 0 = 150.
    auto scene = std::make_shared<Scene>();
    scene->addPolygon({{-1, 0, 0}, {1, 0, 0}, {1, 1, 0}}, {200, 200, 200});
    const auto trace = run(scene, Settings());
    const std::string text = explanationText(fitExplanation(*trace));
    QVERIFY2(text.find("s = min(W / width, H / height) = min(600 / 2.0000, 600 / 1.0000) = "
                       "300.0000\n") != std::string::npos,
             text.c_str());
    QVERIFY2(text.find("t_x = (W - s width) / 2 - s x_min = (600 - 300.0000 \u00d7 2.0000) / 2 - "
                       "300.0000 \u00d7 (-1.0000) = 300.0000\n") != std::string::npos,
             text.c_str());
    QVERIFY2(text.find("t_y = (H - s height) / 2 - s y_min = (600 - 300.0000 \u00d7 1.0000) / 2 - "
                       "300.0000 \u00d7 0.0000 = 150.0000\n") != std::string::npos,
             text.c_str());
    // F in maths form: s on the diagonal, the shift in the last column, each column aligned.
    QVERIFY2(text.find("| 300.0000   0.0000   0.0000 300.0000 |\n"
                       "|   0.0000 300.0000   0.0000 150.0000 |\n"
                       "|   0.0000   0.0000 300.0000   0.0000 |\n"
                       "|   0.0000   0.0000   0.0000   1.0000 |\n") != std::string::npos,
             text.c_str());
    QVERIFY2(text.find("M = F V, the combined matrix") != std::string::npos, text.c_str());

    Settings off;
    off.fit = false;
    const std::string none = explanationText(fitScaleExplanation(*run(scene, off)));
    QVERIFY2(none.find("Fit is off: F is the identity") == 0, none.c_str());
}

void TestTransforms::eachOperationIsShownInMathsForm()
{
    // translate (1, -2, 3): the identity with (1, -2, 3) in the last column; then rotate-z 90
    // about z: rows (0, -1, 0, 0), (1, 0, 0, 0).
    auto scene = std::make_shared<Scene>();
    scene->addPolygon({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}}, {200, 200, 200});
    Settings settings;
    settings.operations = {Operation::translate({1, -2, 3}),
                           Operation::rotate(OperationKind::RotateZ, 90)};
    const auto trace = run(scene, settings);
    const std::string text = explanationText(transformExplanation(*trace));
    QVERIFY2(text.find("Op 1: translate 1, -2, 3\n"
                       "| 1.0000 0.0000 0.0000  1.0000 |\n"
                       "| 0.0000 1.0000 0.0000 -2.0000 |\n"
                       "| 0.0000 0.0000 1.0000  3.0000 |\n"
                       "| 0.0000 0.0000 0.0000  1.0000 |\n") == 0,
             text.c_str());
    QVERIFY2(text.find("Op 2: rotate-z 90\n"
                       "| 0.0000 -1.0000 0.0000 0.0000 |\n"
                       "| 1.0000  0.0000 0.0000 0.0000 |\n") != std::string::npos,
             text.c_str());
    QVERIFY2(text.find("V = Rx(0\u00b0) Ry(0\u00b0), the view rotation\n") != std::string::npos,
             text.c_str());
    // The entries a table shows are read row by row: row 1, column 4 of Op 1 is t_y = -2.
    QCOMPARE(mathsEntry(trace->operationMatrices[0], 1, 3), -2.0);
    // In HTML the matrix is a table of its own, each number right-aligned.
    const std::string html = explanationHtml(transformExplanation(*trace));
    QVERIFY(html.find("<table class='matrix'") != std::string::npos);
    QVERIFY(html.find("<td align='right'>-2.0000</td>") != std::string::npos);
}

void TestTransforms::aVertexThroughMIsWorkedRowByRow()
{
    // Fit off, translate (1, -2, 3) then scale 2: M = S T, rows (2, 0, 0, 2), (0, 2, 0, -4),
    // (0, 0, 2, 6). v1 = (10, -5, 5): x' = 2 x 10 + 2 = 22, y' = 2 x (-5) - 4 = -14,
    // z' = 2 x 5 + 6 = 16.
    auto scene = std::make_shared<Scene>();
    scene->addPolygon({{10, -5, 5}, {10, 25, 5}, {30, 25, 5}}, {200, 200, 200});
    Settings settings;
    settings.fit = false;
    settings.operations = {Operation::translate({1, -2, 3}), Operation::scale({2, 2, 2})};
    const auto trace = run(scene, settings);
    const std::string text = explanationText(vertexExplanation(*trace, 0, 0));
    const std::string x = "x' = 2.0000 \u00d7 10.0000 + 0.0000 \u00d7 (-5.0000) + 0.0000 \u00d7 "
                          "5.0000 + 2.0000 = 22.0000\n";
    const std::string y = "y' = 0.0000 \u00d7 10.0000 + 2.0000 \u00d7 (-5.0000) + 0.0000 \u00d7 "
                          "5.0000 - 4.0000 = -14.0000\n";
    QVERIFY2(text.find("Polygon 0, vertex 1: M (x, y, z, 1)\n(x, y, z, 1) = (10.0000, -5.0000, "
                       "5.0000, 1)\n") == 0,
             text.c_str());
    QVERIFY2(text.find(x) != std::string::npos, text.c_str());
    QVERIFY2(text.find(y) != std::string::npos, text.c_str());
    QVERIFY2(text.find("= 16.0000\n") != std::string::npos, text.c_str());
    // The result in bold where it is shown as HTML.
    QVERIFY(explanationHtml(vertexExplanation(*trace, 0, 0)).find("= <b>22.0000</b>") !=
            std::string::npos);
}

QTEST_APPLESS_MAIN(TestTransforms)
#include "tst_transforms.moc"
