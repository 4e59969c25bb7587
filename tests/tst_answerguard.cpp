// SPDX-License-Identifier: MIT
// What an unanswered question keeps out of every view and every file, kind by kind: the one
// open now hides its panels whole, those further on only their own numbers, and their panels
// while those show their polygon or pixel.
#include "answerguard.h"
#include "quantity.h"

#include <QTest>

#include <algorithm>

using namespace pipestep;

namespace {

Quantity asked(QuantityKind kind)
{
    Quantity q;
    q.kind = kind;
    return q;
}

Quantity ofPolygon(QuantityKind kind, int polygon)
{
    Quantity q = asked(kind);
    q.polygon = polygon;
    return q;
}

Quantity atPixel(QuantityKind kind, int x, int y)
{
    Quantity q = asked(kind);
    q.x = x;
    q.y = y;
    return q;
}

bool has(const std::vector<std::string>& list, const std::string& name)
{
    return std::find(list.begin(), list.end(), name) != list.end();
}

} // namespace

class TestAnswerGuard : public QObject {
    Q_OBJECT
private slots:
    void noQuestionWithholdsNothing();
    void anOpenNormalHidesItsPanelsAndTheirFiles();
    void aLaterNormalHidesOnlyItsPolygonsCells();
    void anOpenDepthHidesThePixelEverywhere();
    void aLaterDepthCoversThePixelPanelOnlyOnItsPixel();
    void aCountHidesTheStatusesAndTheCounts();
    void aMistakeQuestionNamesNoMistake();
    void aLightAfterVHidesThatLightOnly();
    void theEdgeListsQuestionWithholdsEdgesCsv();
    void theQuestionsAreNamedOpenFirst();
};

void TestAnswerGuard::noQuestionWithholdsNothing()
{
    const AnswerGuard guard;
    QVERIFY(guard.empty());
    QVERIFY(!guard.hasOpenQuestion());
    QVERIFY(guard.coveredPanels().empty());
    QVERIFY(guard.withheldFiles().empty());
    QVERIFY(!guard.hidesPixel(0, 0));
    QVERIFY(!guard.hidesCounts() && !guard.hidesStatuses() && !guard.hidesMistakes());
}

void TestAnswerGuard::anOpenNormalHidesItsPanelsAndTheirFiles()
{
    // Lesson 5, step 2: "What is n for polygon 2?". The Shading panel works n out and the
    // ledger lists it: both are covered, their pictures and the ledger's table left out; the
    // matrix, the edge lists and the Pipeline's counts give nothing of n and stay.
    const AnswerGuard guard(ofPolygon(QuantityKind::Normal, 2), {}, {2, std::nullopt});
    QVERIFY(guard.hasOpenQuestion());
    QVERIFY(guard.covers("shading") && guard.coversForTheOpenQuestion("shading"));
    QVERIFY(guard.covers("polygons"));
    QVERIFY(!guard.covers("matrix") && !guard.covers("pipeline") && !guard.covers("pixel"));
    QVERIFY(guard.withholdsFile("panel-shading.png"));
    QVERIFY(guard.withholdsFile("panel-polygons.png"));
    QVERIFY(guard.withholdsFile("polygons.csv"));
    QVERIFY(!guard.withholdsFile("matrix.json") && !guard.withholdsFile("edges.csv"));
    QVERIFY(!guard.withholdsFile("image.png") && !guard.withholdsFile("depth.npy"));
    // The viewport draws no normal for polygon 2, and only for polygon 2.
    QVERIFY(guard.hidesNormal(2) && !guard.hidesNormal(1));
    QVERIFY(!guard.hidesCounts());
}

void TestAnswerGuard::aLaterNormalHidesOnlyItsPolygonsCells()
{
    // Asked two steps on: while another polygon is shown the Shading panel is open, the
    // ledger's row of polygon 2 has its normal's cells hidden; showing polygon 2 covers it.
    const AnswerGuard other(std::nullopt, {ofPolygon(QuantityKind::UnitNormal, 2)},
                            {1, std::nullopt});
    QVERIFY(!other.hasOpenQuestion() && !other.empty());
    QVERIFY(!other.covers("shading") && !other.covers("polygons"));
    const auto cells = other.ledgerCells();
    QCOMPARE(cells.size(), size_t(1));
    QCOMPARE(cells[0].first, 2);
    QCOMPARE(cells[0].second, unsigned(ShowsLedgerNormal));
    QVERIFY(other.hidesNormal(2));
    // The Shading panel's picture of polygon 1 may go; the ledger's table holds every
    // polygon, polygon 2 among them: no table is written with a later question's row in it.
    QVERIFY(!other.withholdsFile("panel-shading.png"));
    QVERIFY(!other.withholdsFile("polygons.csv"));

    const AnswerGuard itself(std::nullopt, {ofPolygon(QuantityKind::UnitNormal, 2)},
                             {2, std::nullopt});
    QVERIFY(itself.covers("shading") && !itself.coversForTheOpenQuestion("shading"));
    QVERIFY(itself.withholdsFile("panel-shading.png"));
}

void TestAnswerGuard::anOpenDepthHidesThePixelEverywhere()
{
    // Lesson 8, step 3: the depth at pixel (6, 7). The Pixel panel is covered; the depth
    // arrays and the heatmap hide that pixel, and no other.
    const AnswerGuard guard(atPixel(QuantityKind::Depth, 6, 7), {}, {-1, std::pair(6, 7)});
    QVERIFY(guard.covers("pixel"));
    QVERIFY(guard.hidesPixel(6, 7));
    QVERIFY(!guard.hidesPixel(7, 6) && !guard.hidesPixel(6, 8));
    QCOMPARE(guard.hiddenPixels().size(), size_t(1));
    QVERIFY(guard.withholdsFile("panel-pixel.png"));
    QVERIFY(!guard.withholdsFile("polygons.csv"));
}

void TestAnswerGuard::aLaterDepthCoversThePixelPanelOnlyOnItsPixel()
{
    const AnswerGuard elsewhere(std::nullopt, {atPixel(QuantityKind::Owner, 6, 7)},
                                {-1, std::pair(2, 3)});
    QVERIFY(!elsewhere.covers("pixel"));
    QVERIFY(elsewhere.hidesPixel(6, 7)); // the heatmap and the arrays, whatever is selected
    const AnswerGuard there(std::nullopt, {atPixel(QuantityKind::Owner, 6, 7)},
                            {-1, std::pair(6, 7)});
    QVERIFY(there.covers("pixel"));
    const AnswerGuard nothingSelected(std::nullopt, {atPixel(QuantityKind::Owner, 6, 7)},
                                      {-1, std::nullopt});
    QVERIFY(!nothingSelected.covers("pixel"));
}

void TestAnswerGuard::aCountHidesTheStatusesAndTheCounts()
{
    // Lesson 11: how many polygons are culled. The Pipeline panel's counts and the ledger's
    // statuses would say it, now or asked later, whichever polygon is shown.
    Quantity culled = asked(QuantityKind::Count);
    culled.status = "culled";
    for (const AnswerGuard& guard :
         {AnswerGuard(culled, {}, {}), AnswerGuard(std::nullopt, {culled}, {0, std::nullopt})}) {
        QVERIFY(guard.hidesStatuses());
        QVERIFY(guard.hidesCounts());
        QVERIFY(guard.covers("pipeline") && guard.covers("polygons"));
        QVERIFY(guard.withholdsFile("polygons.csv"));
        QVERIFY(!guard.hidesMistakes());
    }
}

void TestAnswerGuard::aMistakeQuestionNamesNoMistake()
{
    // Lesson 14: which mistake the run is made with. Every panel's numbers could tell; the
    // tables go, the pictures of the image and the depth stay, and nothing names the mistake.
    const AnswerGuard guard(asked(QuantityKind::Mistake), {}, {});
    QVERIFY(guard.hidesMistakes());
    for (const char* panel : {"scene", "pipeline", "polygons", "matrix", "shading", "edge-list",
                              "pixel", "image-compare"})
        QVERIFY2(guard.covers(panel), panel);
    for (const char* file : {"matrix.json", "vertices.csv", "polygons.csv", "edges.csv"})
        QVERIFY2(guard.withholdsFile(file), file);
    QVERIFY(!guard.withholdsFile("image.png"));
}

void TestAnswerGuard::aLightAfterVHidesThatLightOnly()
{
    Quantity light = asked(QuantityKind::ViewLight);
    light.light = 2; // lessons count lights from 1
    const AnswerGuard guard(light, {}, {});
    QVERIFY(guard.hidesLight(1) && !guard.hidesLight(0));
    QVERIFY(guard.covers("shading") && !guard.covers("polygons"));
    QVERIFY(!guard.withholdsFile("polygons.csv"));
}

void TestAnswerGuard::theEdgeListsQuestionWithholdsEdgesCsv()
{
    // A row of an edge list asked further on: the table of every polygon's rows goes, the
    // Edge list panel's picture only while it shows that polygon.
    Quantity row = ofPolygon(QuantityKind::EdgeRow, 1);
    row.scanline = 4;
    const AnswerGuard other(std::nullopt, {row}, {0, std::nullopt});
    QVERIFY(other.withholdsFile("edges.csv"));
    QVERIFY(!other.withholdsFile("panel-edge-list.png"));
    const AnswerGuard itself(std::nullopt, {row}, {1, std::nullopt});
    QVERIFY(itself.withholdsFile("panel-edge-list.png"));
}

void TestAnswerGuard::theQuestionsAreNamedOpenFirst()
{
    const AnswerGuard guard(ofPolygon(QuantityKind::Normal, 2),
                            {atPixel(QuantityKind::Depth, 6, 7)}, {});
    const auto questions = guard.questions();
    QCOMPARE(questions.size(), size_t(2));
    QCOMPARE(QString::fromStdString(questions[0]), QString("n of polygon 2"));
    QCOMPARE(QString::fromStdString(questions[1]), QString("the depth at pixel (6, 7)"));
    QVERIFY(has(guard.coveredPanels(), "shading"));
}

QTEST_APPLESS_MAIN(TestAnswerGuard)
#include "tst_answerguard.moc"
