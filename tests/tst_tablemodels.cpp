// SPDX-License-Identifier: MIT
// The table and tree models of the panels: Qt's model tester, and what each shows and takes.
#include "cursor.h"
#include "drawordermodel.h"
#include "edgelistmodel.h"
#include "lighttablemodel.h"
#include "operationtablemodel.h"
#include "pipeline.h"
#include "pipelinemodel.h"
#include "pixelhistorymodel.h"
#include "polygonsortmodel.h"
#include "polygontablemodel.h"

#include <QAbstractItemModelTester>
#include <QIcon>
#include <QSignalSpy>
#include <QTest>

using namespace pipestep;

namespace {
// p0 visible (rows 0..3), p1 culled, p2 visible and in front of p0.
std::shared_ptr<const Trace> smallTrace()
{
    auto scene = std::make_shared<Scene>();
    scene->addPolygon({{0, 0, 5}, {0, 4, 5}, {4, 4, 5}}, {255, 128, 0});
    scene->addPolygon({{0, 0, 1}, {4, 4, 1}, {0, 4, 1}}, {10, 20, 30});
    scene->addPolygon({{0, 0, 1}, {0, 4, 1}, {4, 4, 1}}, {0, 0, 255});
    scene->lights.push_back(Light{});
    Settings settings;
    settings.width = settings.height = 6;
    settings.fit = false;
    return run(scene, settings);
}
} // namespace

class TestTableModels : public QObject {
    Q_OBJECT
private slots:
    void polygonLedger();
    void ledgerOrder();
    void edgeList();
    void pixelHistory();
    void operations();
    void lights();
    void pipelineStages();
    void drawOrder();
};

void TestTableModels::polygonLedger()
{
    PolygonTableModel model;
    QAbstractItemModelTester tester(&model, QAbstractItemModelTester::FailureReportingMode::QtTest);
    const auto trace = smallTrace();
    model.setTrace(trace);
    QCOMPARE(model.rowCount(), 3);
    QCOMPARE(model.columnCount(), model.keptColumn() + 1);
    // The steps: 0 Input, 1 Transform, 2 Fit, 3 Cull; p0: 4 Shade, 5 Edge list, 6-9 its rows;
    // p2: 10 Shade, 11 Edge list, 12-15; 16 Image.
    QCOMPARE(trace->stepCount, int64_t(17));
    Cursor cursor(trace);
    auto at = [&](int64_t step) {
        cursor.seek(step);
        model.setStep(step, cursor.pixelsOwned());
    };
    // At the input nothing of stage 3 is known yet, nor any shading, nor any pixel.
    at(0);
    for (int p = 0; p < 3; ++p) {
        QVERIFY(model.index(p, PolygonTableModel::Status).data().isNull());
        QVERIFY(model.index(p, PolygonTableModel::Nz).data().isNull());
        QVERIFY(model.index(p, PolygonTableModel::FirstCosine).data().isNull());
        QVERIFY(model.index(p, model.colourColumn()).data().isNull());
        QCOMPARE(model.index(p, model.drawnColumn()).data().toInt(), 0);
    }
    QCOMPARE(model.index(0, model.reflectanceColumn() + 1).data().toString(), QString("128"));
    // From Cull on: statuses, n and the unit normal; n = (4, 4, 0) x (-4, 0, 0) = (0, 0, 16).
    at(3);
    QCOMPARE(model.index(1, PolygonTableModel::Status).data().toString(), QString("culled"));
    QCOMPARE(model.index(1, PolygonTableModel::Reason).data().toString(),
             QString("culled: n.z = 16 > 0"));
    QCOMPARE(model.index(1, PolygonTableModel::Normal).data().toString(), QString("(0, 0, 16.00)"));
    QCOMPARE(model.index(0, PolygonTableModel::Nz).data().toString(), QString("-1.0000"));
    QVERIFY(model.index(0, PolygonTableModel::FirstCosine).data().isNull());
    // p0's Shade step: its cosine and colour, (0.5 + 1) * 128/255 = 0.7529, red clamped at 1;
    // p2's still to come.
    at(4);
    QCOMPARE(model.index(0, PolygonTableModel::FirstCosine).data().toString(), QString("1.0000"));
    QCOMPARE(model.index(0, model.colourColumn()).data().toString(), QString("1.0000"));
    QCOMPARE(model.index(0, model.colourColumn() + 1).data().toString(), QString("0.7529"));
    QVERIFY(model.index(2, PolygonTableModel::FirstCosine).data().isNull());
    QVERIFY(model.index(2, model.swatchColumn()).data(Qt::DecorationRole).isNull());
    QVERIFY(model.index(1, PolygonTableModel::FirstCosine).data().isNull()); // never shaded
    // p0's rows 0..3 hold 0, 1, 2 and 3 pixel centres: after row 2, 3 written; after its last
    // row 6, all its own; at the end p2, nearer, owns all 6 and p0 none.
    at(8);
    QCOMPARE(model.index(0, model.drawnColumn()).data().toInt(), 3);
    QCOMPARE(model.index(0, model.keptColumn()).data().toInt(), 3);
    at(9);
    QCOMPARE(model.index(0, model.drawnColumn()).data().toInt(), 6);
    QCOMPARE(model.index(0, model.keptColumn()).data().toInt(), 6);
    QCOMPARE(model.index(2, model.drawnColumn()).data().toInt(), 0);
    at(16);
    QCOMPARE(model.index(0, model.drawnColumn()).data().toInt(), 6);
    QCOMPARE(model.index(0, model.keptColumn()).data().toInt(), 0);
    QCOMPARE(model.index(2, model.keptColumn()).data().toInt(), 6);
    // The swatch is the colour itself, selected or not (no tint of the selection over it).
    const QIcon swatch =
        model.index(0, model.swatchColumn()).data(Qt::DecorationRole).value<QIcon>();
    for (QIcon::Mode mode : {QIcon::Normal, QIcon::Selected})
        QCOMPARE(QColor(swatch.pixmap(QSize(14, 14), mode).toImage().pixel(7, 7)),
                 QColor(255, 192, 0));
    QCOMPARE(model.index(0, PolygonTableModel::Nz).data(Qt::UserRole).toDouble(), -1.0);
    model.setTrace(nullptr);
    QCOMPARE(model.rowCount(), 0);
}

void TestTableModels::ledgerOrder()
{
    // At the end p2 owns all 6 pixels, p0 and p1 none. By the number up: file order, 0 1 2;
    // down: 2 1 0; by the pixels kept, most first: p2 first; by the number again: 0 1 2.
    PolygonTableModel model;
    const auto trace = smallTrace();
    model.setTrace(trace);
    Cursor cursor(trace);
    cursor.seek(16);
    model.setStep(16, cursor.pixelsOwned());
    PolygonSortModel proxy;
    proxy.setSourceModel(&model);
    proxy.setSortRole(Qt::UserRole);
    QAbstractItemModelTester tester(&proxy, QAbstractItemModelTester::FailureReportingMode::QtTest);
    auto order = [&] {
        QList<int> rows;
        for (int r = 0; r < proxy.rowCount(); ++r)
            rows << proxy.mapToSource(proxy.index(r, 0)).row();
        return rows;
    };
    proxy.sort(PolygonTableModel::Index, Qt::AscendingOrder);
    QCOMPARE(order(), (QList<int>{0, 1, 2}));
    proxy.sort(PolygonTableModel::Index, Qt::DescendingOrder);
    QCOMPARE(order(), (QList<int>{2, 1, 0}));
    proxy.sort(model.keptColumn(), Qt::DescendingOrder);
    QCOMPARE(order().first(), 2);
    proxy.sort(PolygonTableModel::Index, Qt::AscendingOrder);
    QCOMPARE(order(), (QList<int>{0, 1, 2}));
    // The status filter keeps that order.
    proxy.setFilterKeyColumn(PolygonTableModel::Status);
    proxy.setFilterFixedString("visible");
    QCOMPARE(order(), (QList<int>{0, 2}));
}

void TestTableModels::edgeList()
{
    EdgeListModel model;
    QAbstractItemModelTester tester(&model, QAbstractItemModelTester::FailureReportingMode::QtTest);
    Cursor cursor(smallTrace());
    model.setRows(cursor.edgeList(0), 6, 1, 1);
    QCOMPARE(model.rowCount(), 4);
    QCOMPARE(model.index(2, EdgeListModel::XRight).data().toString(), QString("2.5000"));
    QCOMPARE(model.index(2, EdgeListModel::Pixels).data().toString(), QString("0 to 1 (2)"));
    QCOMPARE(model.index(0, EdgeListModel::Pixels).data().toString(), QString("none"));
    QCOMPARE(model.rowOf(3), 3);
    QCOMPARE(model.rowOf(7), -1);
    QVERIFY(model.index(1, 0).data(Qt::BackgroundRole).isValid()); // the current scanline
    QVERIFY(!model.index(0, 0).data(Qt::BackgroundRole).isValid());
    QVERIFY(model.index(2, 0).data(Qt::ForegroundRole).isValid()); // not drawn yet
}

void TestTableModels::pixelHistory()
{
    PixelHistoryModel model;
    QAbstractItemModelTester tester(&model, QAbstractItemModelTester::FailureReportingMode::QtTest);
    Cursor cursor(smallTrace());
    cursor.seek(cursor.stepCount() - 1);
    model.setHistory(cursor.pixelHistory(0, 3)); // p0 at z 5, then p2 at z 1
    QCOMPARE(model.rowCount(), 2);
    QCOMPARE(model.index(0, PixelHistoryModel::Polygon).data().toInt(), 0);
    QCOMPARE(model.index(0, PixelHistoryModel::Held).data().toString(), QString("+inf"));
    QCOMPARE(model.index(1, PixelHistoryModel::Held).data().toString(), QString("5"));
    QCOMPARE(model.index(1, PixelHistoryModel::Result).data().toString(),
             QString("written, and shown"));
    QCOMPARE(model.index(0, PixelHistoryModel::Result).data().toString(),
             QString("written, later covered"));
    QVERIFY(model.index(1, 0).data(Qt::FontRole).value<QFont>().bold());

    // Behind what is there, a polygon is not written: the test z < depth said no.
    auto behind = std::make_shared<Scene>();
    behind->addPolygon({{0, 0, 1}, {0, 4, 1}, {4, 4, 1}}, {255, 0, 0});
    behind->addPolygon({{0, 0, 5}, {0, 4, 5}, {4, 4, 5}}, {0, 255, 0});
    behind->lights.push_back(Light{});
    Settings settings;
    settings.width = settings.height = 6;
    settings.fit = false;
    Cursor second(run(behind, settings));
    second.seek(second.stepCount() - 1);
    model.setHistory(second.pixelHistory(0, 3));
    QCOMPARE(model.rowCount(), 2);
    QCOMPARE(model.index(1, PixelHistoryModel::Result).data().toString(),
             QString("not written: 5 is not < 1"));
    QVERIFY(model.index(0, 0).data(Qt::FontRole).value<QFont>().bold()); // the winner
}

void TestTableModels::operations()
{
    OperationTableModel model;
    QAbstractItemModelTester tester(&model, QAbstractItemModelTester::FailureReportingMode::QtTest);
    QSignalSpy edited(&model, &OperationTableModel::operationsEdited);
    model.addOperation(OperationKind::Translate);
    model.addOperation(OperationKind::RotateX);
    QCOMPARE(edited.count(), 2);
    QVERIFY(model.flags(model.index(0, OperationTableModel::Z)) & Qt::ItemIsEditable);
    QVERIFY(model.flags(model.index(1, OperationTableModel::Degrees)) & Qt::ItemIsEditable);
    QVERIFY(!(model.flags(model.index(1, OperationTableModel::Y)) & Qt::ItemIsEditable));
    QVERIFY(model.setData(model.index(0, OperationTableModel::Y), 2.5));
    QCOMPARE(model.operations()[0].amount, glm::dvec3(0, 2.5f, 0));
    QVERIFY(!model.setData(model.index(0, OperationTableModel::Y), "a word"));
    QVERIFY(!model.setData(model.index(1, OperationTableModel::Z), 3.0)); // a rotation: degrees
    QVERIFY(model.setData(model.index(1, OperationTableModel::Degrees), 90));
    QCOMPARE(model.operations()[1].degrees, 90.0f);
    QCOMPARE(model.index(1, OperationTableModel::Degrees).data().toString(), QString("90"));
    model.moveOperation(1, 0);
    QCOMPARE(model.operations()[0].kind, OperationKind::RotateX);
    QCOMPARE(model.index(0, OperationTableModel::Kind).data().toString(), QString("rotate-x"));
    model.removeOperation(0);
    QCOMPARE(model.rowCount(), 1);
    QCOMPARE(edited.last().first().value<std::vector<Operation>>().size(), size_t(1));
}

void TestTableModels::lights()
{
    LightTableModel model;
    QAbstractItemModelTester tester(&model, QAbstractItemModelTester::FailureReportingMode::QtTest);
    model.setLights({Light{{0, 0, -1}, {1, 1, 1}}});
    QSignalSpy edited(&model, &LightTableModel::lightsEdited);
    QVERIFY(!model.setData(model.index(0, LightTableModel::Z), 0)); // (0, 0, 0) points nowhere
    QVERIFY(!model.setData(model.index(0, LightTableModel::Red), -1));
    QVERIFY(model.setData(model.index(0, LightTableModel::X), 2));
    QCOMPARE(model.lights()[0].direction, glm::dvec3(2, 0, -1));
    model.addLight();
    QCOMPARE(model.rowCount(), 2);
    model.removeLight(0);
    QCOMPARE(model.lights()[0].direction, glm::dvec3(0, 0, -1));
    QCOMPARE(edited.count(), 3);
}

void TestTableModels::pipelineStages()
{
    PipelineModel model;
    QAbstractItemModelTester tester(&model, QAbstractItemModelTester::FailureReportingMode::QtTest);
    const auto trace = smallTrace();
    model.setTrace(trace);
    QCOMPARE(model.rowCount(), int(PipelineModel::RowCount));
    // At the input only the input is known; every stage after it is still to come.
    model.setCurrent({Stage::Input});
    QVERIFY(model.index(PipelineModel::InputRow, 1).data().toString().startsWith("3 polygons"));
    QCOMPARE(model.index(PipelineModel::CullRow, 1).data().toString(), QString("(still to come)"));
    model.setCurrent({Stage::Cull});
    QCOMPARE(model.index(PipelineModel::CullRow, 1).data().toString(),
             QString("3 polygons: 1 culled, 0 degenerate, 0 clipped, 2 visible"));
    QCOMPARE(model.index(PipelineModel::ImageRow, 1).data().toString(), QString("(still to come)"));
    QCOMPARE(model.stepFor(PipelineModel::PolygonsRow), (Step{Stage::Shade, 0}));
    QCOMPARE(model.stepFor(PipelineModel::FitRow), Step{Stage::Fit});
    model.setCurrent({Stage::ZBuffer, 2, 1});
    QVERIFY(model.index(PipelineModel::PolygonsRow, 0).data(Qt::FontRole).value<QFont>().bold());
    QVERIFY(model.index(PipelineModel::PolygonsRow, 1)
                .data()
                .toString()
                .endsWith("now polygon 2, number 2 of them"));
    QVERIFY(!model.index(PipelineModel::FitRow, 0).data(Qt::FontRole).isValid());
}

void TestTableModels::drawOrder()
{
    DrawOrderModel model;
    QAbstractItemModelTester tester(&model, QAbstractItemModelTester::FailureReportingMode::QtTest);
    model.setTrace(smallTrace());
    // The steps as in polygonLedger: 3 Cull; p0: 4 Shade, 5 Edge list, 6-9 rows 0..3 with 0, 1,
    // 2 and 3 pixel centres; p2: 10, 11, 12-15; 16 Image. Before Cull nothing says which
    // polygons stage 4 will draw.
    for (int64_t step : {0, 1, 2}) {
        model.setStep(step, -1);
        QCOMPARE(model.rowCount(), 0);
    }
    model.setStep(3, -1);
    QCOMPARE(model.rowCount(), 2); // the visible p0 and p2
    QCOMPARE(model.polygonAt(1), 2);
    QCOMPARE(model.rowOf(2), 1);
    QCOMPARE(model.rowOf(1), -1); // culled: not drawn
    QCOMPARE(model.index(0).data().toString(), QString("polygon 0: still to come"));
    model.setStep(4, 0);
    QCOMPARE(model.index(0).data().toString(), QString("polygon 0: shaded, its edge list next"));
    QCOMPARE(model.index(1).data().toString(), QString("polygon 2: still to come"));
    model.setStep(8, 0); // after row 2: 0 + 1 + 2
    QCOMPARE(model.index(0).data().toString(),
             QString("polygon 0: rows 0-3, 3 pixels drawn so far"));
    model.setStep(12, 2); // p0 done, p2's row 0 holds no centre
    QCOMPARE(model.index(0).data().toString(),
             QString("polygon 0: rows 0-3, 6 pixels drawn so far"));
    QCOMPARE(model.index(1).data().toString(),
             QString("polygon 2: rows 0-3, 0 pixels drawn so far"));
    QVERIFY(model.index(1).data(Qt::FontRole).value<QFont>().bold());
    QVERIFY(!model.index(0).data(Qt::FontRole).isValid());
    // At the image what each keeps: p2, nearer, covers all six of p0's.
    model.setStep(16, -1);
    QCOMPARE(model.index(0).data().toString(),
             QString("polygon 0: rows 0-3, 6 pixels drawn, 0 kept"));
    QCOMPARE(model.index(1).data().toString(),
             QString("polygon 2: rows 0-3, 6 pixels drawn, 6 kept"));
    // Back before Cull, the list empties again.
    model.setStep(0, -1);
    QCOMPARE(model.rowCount(), 0);
}

QTEST_MAIN(TestTableModels)
#include "tst_tablemodels.moc"
