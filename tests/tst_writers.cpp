// The export formats, byte for byte where a reader depends on it.
#include "colourimage.h"
#include "cursor.h"
#include "depthheatmap.h"
#include "exportjson.h"
#include "exporttables.h"
#include "labellayout.h"
#include "npy.h"
#include "pipeline.h"

#include <QFontMetricsF>
#include <QGuiApplication>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QPainter>
#include <QTest>

#include <cstring>
#include <limits>

using namespace pipestep;

namespace {
// p0 visible, p1 faces away, p2 has no area; two lights.
std::shared_ptr<const Trace> threePolygons()
{
    auto scene = std::make_shared<Scene>();
    scene->addPolygon({{0, 0, 1}, {0, 4, 1}, {4, 4, 1}}, {255, 128, 0});
    scene->addPolygon({{0, 0, 1}, {4, 4, 1}, {0, 4, 1}}, {255, 0, 0});
    scene->addPolygon({{0, 0, 1}, {1, 1, 1}, {2, 2, 1}}, {255, 0, 0});
    Settings settings;
    settings.width = settings.height = 6;
    settings.fit = false;
    settings.ambient = glm::dvec3(0);
    settings.lights = std::vector<Light>{{{0, 0, -1}, {1, 1, 1}}, {{0, 0, 1}, {1, 1, 1}}};
    return run(scene, settings);
}
} // namespace

class TestWriters : public QObject {
    Q_OBJECT
private slots:
    void npyHeaderIsWhatNumpyReads();
    void npyOfInts();
    void polygonsCsvLeavesOutWhatDoesNotApply();
    void verticesTable();
    void matrixJsonRowsAreMathsForm();
    void colourImageRoundsToBytes();
    void heatmapColoursAndLegend();
    void emptyHeatmap();
    void labelsStayInSightAndApart();
    void smallImagesEnlargeInWholePixels();
};

void TestWriters::npyHeaderIsWhatNumpyReads()
{
    const float values[] = {1.0f, 2.5f, -3.0f, 0.0f, std::numeric_limits<float>::infinity(), 6.0f};
    const QByteArray npy = npyFloat32(values, 2, 3);
    QVERIFY(npy.startsWith(QByteArray("\x93NUMPY\x01\x00", 8)));
    const int headerLength =
        static_cast<unsigned char>(npy[8]) | (static_cast<unsigned char>(npy[9]) << 8);
    QCOMPARE((10 + headerLength) % 64, 0); // the data starts on a 64-byte boundary
    const QByteArray header = npy.mid(10, headerLength);
    QVERIFY(header.startsWith("{'descr': '<f4', 'fortran_order': False, 'shape': (2, 3), }"));
    QVERIFY(header.endsWith('\n'));
    QCOMPARE(npy.size(), 10 + headerLength + 24);
    float back[6];
    std::memcpy(back, npy.constData() + 10 + headerLength, sizeof back);
    QCOMPARE(back[1], 2.5f);
    QVERIFY(std::isinf(back[4]));
}

void TestWriters::npyOfInts()
{
    const int32_t values[] = {-1, 7};
    const QByteArray npy = npyInt32(values, 1, 2);
    QVERIFY(npy.contains("'descr': '<i4'"));
    QVERIFY(npy.contains("'shape': (1, 2)"));
    QVERIFY(npy.endsWith(QByteArray("\xff\xff\xff\xff\x07\x00\x00\x00", 8)));
}

void TestWriters::polygonsCsvLeavesOutWhatDoesNotApply()
{
    // p0: unit normal (0,0,-1), cos1 = 1, cos2 = -1; colour (1 + 0) * (255, 128, 0)/255, the
    // green 128/255 = 0.5019607843137255 whole. Steps: 0-3 Input to Cull, 4 p0's Shade, 5 its
    // edge list, 6-9 its rows, 10 Image.
    const auto trace = threePolygons();
    QCOMPARE(trace->stepCount, int64_t(11));
    Cursor cursor(trace);
    auto csvAt = [&](int64_t step) {
        cursor.seek(step);
        std::vector<uint32_t> drawn;
        for (int p = 0; p < 3; ++p)
            drawn.push_back(cursor.pixelsDrawnSoFar(p));
        return polygonsCsv(*trace, step, drawn, cursor.pixelsOwned()).split('\n');
    };
    QList<QByteArray> lines = csvAt(10);
    QCOMPARE(lines[0],
             QByteArray("polygon,status,nx,ny,nz,cos,cos2,r,g,b,pixels_drawn,pixels_final"));
    // Rows 0..3 of the triangle hold 0, 1, 2, 3 pixels: 6 drawn and kept.
    QCOMPARE(lines[1], QByteArray("0,visible,0,0,-1,1,-1,1,0.5019607843137255,0,6,6"));
    QCOMPARE(lines[2], QByteArray("1,culled,0,0,1,,,,,,0,0"));
    QCOMPARE(lines[3], QByteArray("2,degenerate,,,,,,,,,0,0"));
    // Only what the step knows: before Cull no status nor normal, before p0's Shade step no
    // cosine nor colour, its pixels as its rows are drawn.
    lines = csvAt(2);
    QCOMPARE(lines[1], QByteArray("0,,,,,,,,,,0,0"));
    QCOMPARE(lines[3], QByteArray("2,,,,,,,,,,0,0"));
    lines = csvAt(3);
    QCOMPARE(lines[1], QByteArray("0,visible,0,0,-1,,,,,,0,0"));
    lines = csvAt(8); // rows 0, 1 and 2: 0 + 1 + 2 pixels
    QCOMPARE(lines[1], QByteArray("0,visible,0,0,-1,1,-1,1,0.5019607843137255,0,3,3"));
}

void TestWriters::verticesTable()
{
    const auto trace = threePolygons();
    const QList<QByteArray> lines = verticesCsv(*trace, 2).split('\n');
    QCOMPARE(lines[0], QByteArray("polygon,vertex,x,y,z"));
    QCOMPARE(lines[1], QByteArray("0,1,0,0,1")); // v1 of polygon 0
    QCOMPARE(lines[2], QByteArray("0,2,0,4,1"));
    QCOMPARE(lines[9], QByteArray("2,3,2,2,1"));
    QCOMPARE(lines.size(), 11); // header, 9 vertices, and the empty string after the last \n
    // Before the Fit step there are no screen vertices yet.
    QCOMPARE(verticesCsv(*trace, 1).split('\n')[1], QByteArray("0,1,,,"));
}

void TestWriters::matrixJsonRowsAreMathsForm()
{
    auto scene = std::make_shared<Scene>();
    scene->addPolygon({{0, 0, 0}, {0, 1, 0}, {1, 1, 0}}, {1, 1, 1});
    Settings settings;
    settings.fit = false;
    settings.operations = {Operation::translate({4, 5, 6})};
    const auto trace = run(scene, settings);
    const QJsonObject root = QJsonDocument::fromJson(matrixJson(*trace, 2)).object();
    const QJsonArray combined = root["combined"].toArray();
    QCOMPARE(combined.size(), 4);
    QCOMPARE(combined[0].toArray(), (QJsonArray{1, 0, 0, 4}));
    QCOMPARE(combined[2].toArray(), (QJsonArray{0, 0, 1, 6}));
    QCOMPARE(root["operations"].toArray()[0].toObject()["text"].toString(),
             QStringLiteral("translate 4, 5, 6"));
    QCOMPARE(jsonNumber(0.1f), 0.1); // the float's shortest decimal, not 0.10000000149
    // At the Input step no matrix is made yet; at Transform the operations' and V, not F nor M.
    const QJsonObject input = QJsonDocument::fromJson(matrixJson(*trace, 0)).object();
    QVERIFY(input["combined"].isNull());
    QVERIFY(input["operations"].toArray()[0].toObject()["matrix"].isNull());
    const QJsonObject transformed = QJsonDocument::fromJson(matrixJson(*trace, 1)).object();
    QCOMPARE(transformed["operations"].toArray()[0].toObject()["matrix"].toArray()[0].toArray(),
             (QJsonArray{1, 0, 0, 4}));
    QVERIFY(transformed["fit"].toObject()["matrix"].isNull());
}

void TestWriters::colourImageRoundsToBytes()
{
    const auto trace = threePolygons();
    const QImage image = colourImage(*trace, trace->finalBuffers);
    QCOMPARE(image.size(), QSize(6, 6));
    QCOMPARE(image.pixel(0, 3), qRgb(255, 128, 0));   // 0.50196 * 255 = 128
    QCOMPARE(image.pixel(5, 5), qRgb(128, 128, 128)); // the background grey 0.5 rounds up
    QCOMPARE(toByte(0.5f / 255), 1);
    QCOMPARE(toByte(0.49f / 255), 0);
}

void TestWriters::heatmapColoursAndLegend()
{
    FrameBuffer buffers;
    buffers.reset(3, 1, false);
    buffers.depth = {10.0f, 20.0f, std::numeric_limits<float>::infinity()};
    const DepthRange range = depthRange(buffers);
    QCOMPARE(range.nearZ, 10.0f);
    QCOMPARE(range.farZ, 20.0f);
    const QImage heatmap = depthHeatmap(buffers, range, Colormap::Viridis);
    QCOMPARE(heatmap.pixel(0, 0), qRgb(68, 1, 84));    // viridis at 0
    QCOMPARE(heatmap.pixel(1, 0), qRgb(253, 231, 37)); // viridis at 1
    QCOMPARE(heatmap.pixel(2, 0), emptyDepthColour(2, 0));
    QCOMPARE(depthHeatmap(buffers, range, Colormap::Grey).pixel(1, 0), qRgb(255, 255, 255));
    const QImage legend = depthHeatmapWithLegend(buffers, range, Colormap::Cividis);
    QVERIFY(legend.width() >= 3 + 100); // the legend beside the heatmap
    QCOMPARE(legend.pixel(0, 0), depthHeatmap(buffers, range, Colormap::Cividis).pixel(0, 0));
}

void TestWriters::emptyHeatmap()
{
    FrameBuffer buffers;
    buffers.reset(4, 4, false);
    const DepthRange range = depthRange(buffers);
    QVERIFY(range.empty);
    const QImage image = depthHeatmapWithLegend(buffers, range, Colormap::Viridis);
    QCOMPARE(image.pixel(1, 1), emptyDepthColour(1, 1));
}

void TestWriters::labelsStayInSightAndApart()
{
    QImage image(200, 100, QImage::Format_RGB32);
    image.fill(Qt::white);
    QPainter painter(&image);
    const QRectF bounds(0, 0, 200, 100);
    LabelLayout labels(bounds, QColor(0, 0, 0, 170));
    const QString text = "light 1 (0.50, -0.60, -0.62)";
    const double wide = QFontMetricsF(painter.font()).horizontalAdvance(text);
    QVERIFY(wide < 190); // so that it can fit

    // Anchored near the right edge, it is moved in rather than cut off.
    const QRectF first = labels.draw(painter, QPointF(190, 50), text);
    QVERIFY(bounds.contains(first));
    QVERIFY(first.width() >= wide);
    // A second at the same point takes another place than the first.
    const QRectF second = labels.draw(painter, QPointF(190, 50), text);
    QVERIFY(bounds.contains(second));
    QVERIFY(!second.intersects(first));
    // In the free middle, a label is where it was asked for: below right of its anchor.
    const QRectF third = labels.draw(painter, QPointF(10, 2), "v1");
    QCOMPARE(third.topLeft(), QPointF(16, 8));
    // Centred on its anchor when asked, if that place is free.
    const QRectF fourth = labels.draw(painter, QPointF(60, 90), "v2", true);
    QCOMPARE(fourth.center().x(), 60.0);
    QVERIFY(bounds.contains(fourth));
}

void TestWriters::smallImagesEnlargeInWholePixels()
{
    QImage small(12, 10, QImage::Format_RGB32);
    small.fill(Qt::white);
    small.setPixel(11, 0, qRgb(255, 0, 0));
    // 220 / 12 rounded up: 19 times, each pixel a 19 x 19 square.
    const QImage big = sharpEnlarged(small, 220);
    QCOMPARE(big.size(), QSize(228, 190));
    QCOMPARE(big.pixel(11 * 19, 0), qRgb(255, 0, 0));
    QCOMPARE(big.pixel(227, 18), qRgb(255, 0, 0));
    QCOMPARE(big.pixel(11 * 19 - 1, 0), qRgb(255, 255, 255)); // no blur across the edge
    QCOMPARE(big.pixel(227, 19), qRgb(255, 255, 255));
    QCOMPARE(sharpEnlarged(QImage(600, 400, QImage::Format_RGB32), 220).size(), QSize(600, 400));

    // The heatmap of a small window is written at that size, its legend beside it.
    FrameBuffer buffers;
    buffers.reset(12, 10, false);
    const QImage heatmap = depthHeatmapWithLegend(buffers, DepthRange{}, Colormap::Viridis);
    QCOMPARE(heatmap.height(), 220); // the legend's height; the map 190 of it
    QVERIFY(heatmap.width() > 228);
}

QTEST_MAIN(TestWriters)
#include "tst_writers.moc"
