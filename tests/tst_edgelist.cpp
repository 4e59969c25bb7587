// SPDX-License-Identifier: MIT
// Stage 4b on triangles drawn by hand: which scanlines, and where their centres cross the edges.
#include "cursor.h"
#include "edgelist.h"
#include "explanation.h"
#include "pipeline.h"

#include <QTest>

using namespace pipestep;

namespace {
const uint32_t corners[] = {0, 1, 2}; // the vertices in the order written

bool near(double a, double b)
{
    return std::abs(a - b) < 1e-5f;
}

void verifyRow(const EdgeRow& row, int y, double xL, double zL, double xR, double zR)
{
    QCOMPARE(row.y, y);
    QVERIFY2(
        near(row.xL, xL) && near(row.zL, zL) && near(row.xR, xR) && near(row.zR, zR),
        qPrintable(
            QString("row %1: %2 %3 %4 %5").arg(y).arg(row.xL).arg(row.zL).arg(row.xR).arg(row.zR)));
}
} // namespace

class TestEdgeList : public QObject {
    Q_OBJECT
private slots:
    void aRowIsWorkedOut();
    void rowsOfAHandDrawnTriangle();
    void halfOpenRows();
    void centresOnAnEdgeBelongToOneSide();
    void clippedToTheWindow();
    void attributesAreInterpolated();
    void coveredPixelsOfARow();
};

void TestEdgeList::rowsOfAHandDrawnTriangle()
{
    // (0,0,0), (0,4,4), (4,4,8): the plane z = x + y. ymin = 0, ymax = 4: rows 0..3.
    // Left edge x = 0, z = y; right edge (0,0,0)-(4,4,8): x = y, z = 2y; y at centres y + 0.5.
    const glm::dvec3 v[] = {{0, 0, 0}, {0, 4, 4}, {4, 4, 8}};
    std::vector<EdgeRow> rows;
    edgeList({v, corners, 3}, 600, rows);
    QCOMPARE(rows.size(), size_t(4));
    verifyRow(rows[0], 0, 0, 0.5f, 0.5f, 1.0f);
    verifyRow(rows[1], 1, 0, 1.5f, 1.5f, 3.0f);
    verifyRow(rows[2], 2, 0, 2.5f, 2.5f, 5.0f);
    verifyRow(rows[3], 3, 0, 3.5f, 3.5f, 7.0f);
    // The vertex order does not matter.
    const glm::dvec3 turned[] = {{4, 4, 8}, {0, 0, 0}, {0, 4, 4}};
    edgeList({turned, corners, 3}, 600, rows);
    QCOMPARE(rows.size(), size_t(4));
    verifyRow(rows[2], 2, 0, 2.5f, 2.5f, 5.0f);
}

void TestEdgeList::halfOpenRows()
{
    // ymin = 0.5 lies on row 0's centre: covered (ymin <= y + 0.5). ymax = 3.5 lies on row 3's
    // centre: not covered (y + 0.5 < ymax fails). Rows 0, 1, 2; the right edge x = y + 0.5 - 0.5.
    const glm::dvec3 v[] = {{0, 0.5f, 0}, {0, 3.5f, 0}, {3, 3.5f, 0}};
    std::vector<EdgeRow> rows;
    edgeList({v, corners, 3}, 600, rows);
    QCOMPARE(rows.size(), size_t(3));
    verifyRow(rows[0], 0, 0, 0, 0, 0);
    verifyRow(rows[1], 1, 0, 0, 1, 0);
    verifyRow(rows[2], 2, 0, 0, 2, 0);
    const RowRange range = edgeListRows({v, corners, 3}, 600);
    QCOMPARE(range.first, 0);
    QCOMPARE(range.count, 3);
}

void TestEdgeList::centresOnAnEdgeBelongToOneSide()
{
    // Two triangles sharing the edge x = 2 (from (2,0) to (2,4)): the centre x + 0.5 = 2 is
    // never a centre, so take x = 2.5 instead: left triangle spans [.., 2.5), right [2.5, ..).
    const int left = firstCentreAtOrAfter(2.5f, 600);  // first centre at or after 2.5: x = 2
    const int right = firstCentreAtOrAfter(2.5f, 600); // the right one starts at the same pixel
    QCOMPARE(left, 2);
    QCOMPARE(right, 2);
    QCOMPARE(firstCentreAtOrAfter(2.4999f, 600), 2);
    QCOMPARE(firstCentreAtOrAfter(2.5001f, 600), 3);
    QCOMPARE(firstCentreAtOrAfter(-1e30f, 600), -1);
    QCOMPARE(firstCentreAtOrAfter(1e30f, 600), 601);
}

void TestEdgeList::clippedToTheWindow()
{
    // From y = -10 to y = 30 in a 20-high window: only rows 0..19.
    const glm::dvec3 v[] = {{0, -10, 0}, {0, 30, 0}, {40, 30, 0}};
    std::vector<EdgeRow> rows;
    edgeList({v, corners, 3}, 20, rows);
    QCOMPARE(rows.size(), size_t(20));
    QCOMPARE(rows.front().y, 0);
    QCOMPARE(rows.back().y, 19);
    // Row 0's centre y = 0.5 is 10.5 below the top vertex: right edge x = 40 * 10.5 / 40.
    verifyRow(rows[0], 0, 0, 0, 10.5f, 0);
}

void TestEdgeList::attributesAreInterpolated()
{
    const glm::dvec3 v[] = {{0, 0, 0}, {0, 4, 0}, {4, 4, 0}};
    const glm::dvec3 colours[] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    std::vector<EdgeRow> rows;
    edgeList({v, corners, 3}, 600, rows, colours);
    // Row 1, centre y = 1.5: the left edge is 1.5/4 of the way from red to green; the right
    // edge (0,0)-(4,4) is 1.5/4 of the way from red to blue.
    QVERIFY(std::abs(rows[1].aL.x - 0.625f) < 1e-6f && std::abs(rows[1].aL.y - 0.375f) < 1e-6f);
    QVERIFY(std::abs(rows[1].aR.x - 0.625f) < 1e-6f && std::abs(rows[1].aR.z - 0.375f) < 1e-6f);
}

void TestEdgeList::coveredPixelsOfARow()
{
    // xL = 1.5 is pixel 1's centre: covered. xR = 4.5 is pixel 4's centre: not covered.
    EdgeRow row;
    row.xL = 1.5f;
    row.xR = 4.5f;
    QCOMPARE(coveredPixels(row, 10).first, 1);
    QCOMPARE(coveredPixels(row, 10).end, 4);
    QCOMPARE(coveredPixels(row, 10).count(), 3);
    // Clipped to the window: -3 .. 12.2 in a 10-wide window is 0 .. 9.
    row.xL = -3;
    row.xR = 12.2f;
    QCOMPARE(coveredPixels(row, 10).first, 0);
    QCOMPARE(coveredPixels(row, 10).end, 10);
    // No centre inside: 2.6 .. 3.4.
    row.xL = 2.6f;
    row.xR = 3.4f;
    QCOMPARE(coveredPixels(row, 10).count(), 0);
}

void TestEdgeList::aRowIsWorkedOut()
{
    // Lesson 7's polygon 0, fit off in a 12 x 10 window: (1, 1, 1), (1, 9, 1), (10, 9, 10).
    // Row 4, centre 4.5: the left edge v1 - v2 is x = 1, z = 1 (t = 3.5 / 8 = 0.4375); the
    // right edge v3 - v1, from (1, 1, 1) down to (10, 9, 10): x = z = 1 + 0.4375 x 9 = 4.9375.
    // Centres 1.5 .. 4.5 lie in [1, 4.9375): pixels 1 to 4.
    auto scene = std::make_shared<Scene>();
    scene->addPolygon({{1, 1, 1}, {1, 9, 1}, {10, 9, 10}}, {230, 120, 40});
    Settings settings;
    settings.fit = false;
    settings.width = 12;
    settings.height = 10;
    const auto trace = run(scene, settings);
    Cursor cursor(trace);
    cursor.seek(cursor.stepCount() - 1);
    EdgeRow four;
    for (const EdgeRow& row : cursor.edgeList(0))
        if (row.y == 4)
            four = row;
    QCOMPARE(four.y, 4);
    const std::string text = explanationText(rowExplanation(*trace, 0, four));
    for (const char* line :
         {"Scanline 4, centre y + 0.5 = 4.5000\n",
          "left edge v1 - v2, from (1.0000, 1.0000, 1.0000) down to (1.0000, 9.0000, 1.0000): "
          "t = (4.5000 - 1.0000) / (9.0000 - 1.0000) = 0.4375, x = 1.0000 + t (1.0000 - 1.0000) "
          "= 1.0000, z = 1.0000 + t (1.0000 - 1.0000) = 1.0000\n",
          "right edge v3 - v1, from (1.0000, 1.0000, 1.0000) down to (10.0000, 9.0000, 10.0000): "
          "t = (4.5000 - 1.0000) / (9.0000 - 1.0000) = 0.4375, x = 1.0000 + t (10.0000 - 1.0000) "
          "= 4.9375, z = 1.0000 + t (10.0000 - 1.0000) = 4.9375\n",
          "xL = 1.0000, xR = 4.9375: the centres with xL <= x + 0.5 < xR are x = 1 to 4, 4 "
          "pixels\n"})
        QVERIFY2(text.find(line) != std::string::npos, text.c_str());
}

QTEST_APPLESS_MAIN(TestEdgeList)
#include "tst_edgelist.moc"
