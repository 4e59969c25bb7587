// SPDX-License-Identifier: MIT
// The export formats, byte for byte where a reader depends on it.
#include "colourimage.h"
#include "cursor.h"
#include "depthheatmap.h"
#include "exportjson.h"
#include "exporttables.h"
#include "folderupdate.h"
#include "labellayout.h"
#include "npy.h"
#include "pipeline.h"
#include "printedpixels.h"
#include "wireframe.h"

#include <QDir>
#include <QFontMetricsF>
#include <QGuiApplication>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QPainter>
#include <QTemporaryDir>
#include <QTest>

#include <csignal>
#include <cstring>
#include <limits>
#include <random>
#include <sys/resource.h>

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
    void aLargeTableGoesOutInPieces();
    void aTableTheDiskCutsShortLeavesNothing();
    void matrixJsonRowsAreMathsForm();
    void colourImageRoundsToBytes();
    void heatmapColoursAndLegend();
    void emptyHeatmap();
    void labelsStayInSightAndApart();
    void manyLabelsNeverOverlap();
    void aLabelTooWideIsKeptWhole();
    void culledOutlinesStandApart();
    void aCountedStatusIsDrawnAlike();
    void aPrintedLegendLiesUnderTheDrawing();
    void aShadedPolygonIsFilledUnlessItsColourIsAsked();
    void channelsReversedWritesBlueGreenRed();
    void emptyPixelsAreCheckeredWhenEnlarged();
    void smallImagesEnlargeInWholePixels();
    void printedPixelsAreNumberedSquares();
};

void TestWriters::npyHeaderIsWhatNumpyReads()
{
    const float values[] = {1.0f, 2.5f, -3.0f, 0.0f, std::numeric_limits<float>::infinity(), 6.0f};
    const QByteArray npy = collectPieces(npyFloat32(values, 2, 3));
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
    const QByteArray npy = collectPieces(npyInt32(values, 1, 2));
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

    // The ledger's rows, in its order, with what a lesson still asks kept back.
    cursor.seek(10);
    const std::vector<uint32_t> drawn = {cursor.pixelsDrawnSoFar(0), 0, 0};
    PolygonsCsvRows rows;
    rows.polygons = {2, 0};
    rows.withheld = {{0, CsvCosine | CsvKept}, {2, CsvColour}};
    lines = polygonsCsv(*trace, 10, drawn, cursor.pixelsOwned(), rows).split('\n');
    QCOMPARE(lines.size(), 4); // the header, two rows and the end of the last line
    QCOMPARE(lines[1], QByteArray("2,degenerate,,,,,,,,,0,0")); // no colour to keep back
    QCOMPARE(lines[2], QByteArray("0,visible,0,0,-1,?,?,1,0.5019607843137255,0,6,?"));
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

namespace {
// 60,000 triangles, unfitted, polygon p at x = p: each row of vertices.csv is about 20 bytes,
// so the table (3 MB) takes more than one piece.
std::shared_ptr<const Trace> manyTriangles()
{
    auto scene = std::make_shared<Scene>();
    for (int p = 0; p < 60000; ++p)
        scene->addPolygon({{double(p), 0, 1}, {double(p), 4, 1}, {p + 4.0, 4, 1}}, {9, 9, 9});
    Settings settings;
    settings.fit = false;
    settings.width = 64;
    settings.height = 64;
    return run(scene, settings);
}
} // namespace

void TestWriters::aLargeTableGoesOutInPieces()
{
    const auto trace = manyTriangles();
    const int64_t last = trace->stepCount - 1;
    QByteArray pieces;
    int count = 0;
    QVERIFY(writeVerticesCsv(*trace, last, [&](const char* data, size_t size) {
        pieces.append(data, qsizetype(size));
        ++count;
        return true;
    }));
    QVERIFY2(count >= 2, qPrintable(QString::number(count)));
    QCOMPARE(pieces, verticesCsv(*trace, last));
    const QList<QByteArray> lines = pieces.split('\n');
    QCOMPARE(lines.size(), 3 * 60000 + 2); // the header, every vertex, "" after the last \n
    QCOMPARE(lines[3 * 12345 + 3], QByteArray("12345,3,12349,4,1")); // v3 of polygon 12345
    // A sink that says no stops the table.
    int offered = 0;
    QVERIFY(!writeVerticesCsv(*trace, last,
                              [&](const char*, size_t) { return ++offered > 1 ? false : true; }));
    QCOMPARE(offered, 2);
}

void TestWriters::aTableTheDiskCutsShortLeavesNothing()
{
    // Files of at most 512 KB for this process: the table's second piece fails (EFBIG), the
    // write says so, and the folder keeps only what it had.
    QTemporaryDir dir;
    QFile old(dir.filePath("old.txt"));
    QVERIFY(old.open(QIODevice::WriteOnly) && old.write("kept") == 4);
    old.close();
    const auto trace = manyTriangles();
    rlimit before{};
    QVERIFY(::getrlimit(RLIMIT_FSIZE, &before) == 0);
    rlimit small = before;
    small.rlim_cur = 512 * 1024;
    const auto signal = std::signal(SIGXFSZ, SIG_IGN);
    QVERIFY(::setrlimit(RLIMIT_FSIZE, &small) == 0);
    QString error;
    bool written = false;
    {
        FolderUpdate update(dir.path(), OutputSet::Snapshot);
        written = update.write(
            "vertices.csv",
            [&](const WriteSink& sink) {
                return writeVerticesCsv(*trace, trace->stepCount - 1, sink);
            },
            error);
    }
    ::setrlimit(RLIMIT_FSIZE, &before);
    std::signal(SIGXFSZ, signal);
    QVERIFY(!written);
    QVERIFY2(error.contains("vertices.csv: cannot write: File too large"), qPrintable(error));
    QCOMPARE(QDir(dir.path()).entryList(QDir::AllEntries | QDir::NoDotAndDotDot | QDir::Hidden),
             QStringList{"old.txt"});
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
    const QRectF first = labels.place(painter, QPointF(190, 50), text);
    QVERIFY(bounds.contains(first));
    QVERIFY(first.width() >= wide);
    // A second at the same point takes another place than the first.
    const QRectF second = labels.place(painter, QPointF(190, 50), text);
    QVERIFY(bounds.contains(second));
    QVERIFY(!second.intersects(first));
    // In the free middle, a label is where it was asked for: below right of its anchor.
    const QRectF third = labels.place(painter, QPointF(10, 2), "v1");
    QCOMPARE(third.topLeft(), QPointF(16, 8));
    // Centred on its anchor when asked, if that place is free.
    const QRectF fourth = labels.place(painter, QPointF(60, 90), "v2", true);
    QCOMPARE(fourth.center().x(), 60.0);
    QVERIFY(bounds.contains(fourth));
}

void TestWriters::manyLabelsNeverOverlap()
{
    // Thirty labels at random anchors, many crowded into one corner, as the lights, the
    // normal and v1..v3 are on a small triangle: each whole in sight, none over another, none
    // over the legend reserved first.
    QImage image(640, 400, QImage::Format_RGB32);
    QPainter painter(&image);
    const QRectF bounds(0, 0, 640, 400);
    LabelLayout labels(bounds, QColor(0, 0, 0, 170));
    const QRectF legend(4, 330, 180, 66);
    labels.reserve(legend);
    std::mt19937 random(7);
    std::uniform_real_distribution<double> x(0, 640), y(0, 400), corner(0, 60);
    const QStringList texts = {"v1",
                               "v2",
                               "v3",
                               "n^ (0.58, -0.58, -0.58)",
                               "light 1 (0.40, -0.50, -0.77)",
                               "the 600 x 600 window"};
    std::vector<QRectF> placed{legend};
    for (int i = 0; i < 30; ++i) {
        const QPointF anchor = i % 2 ? QPointF(x(random), y(random))
                                     : QPointF(20 + corner(random), 340 + corner(random));
        const QRectF box = labels.place(painter, anchor, texts[i % texts.size()], i % 3 == 0);
        QVERIFY2(bounds.contains(box), qPrintable(QString("label %1 leaves the view").arg(i)));
        for (size_t j = 0; j < placed.size(); ++j)
            QVERIFY2(!box.intersects(placed[j]),
                     qPrintable(QString("label %1 covers %2").arg(i).arg(int(j) - 1)));
        placed.push_back(box);
    }
    QCOMPARE(labels.texts().size(), 30);
}

void TestWriters::aLabelTooWideIsKeptWhole()
{
    // A view narrower than the light's label: broken before its bracket, never cut.
    QImage image(120, 200, QImage::Format_RGB32);
    QPainter painter(&image);
    const QString text = "light 1 (0.40, -0.50, -0.77)";
    QVERIFY(QFontMetricsF(painter.font()).horizontalAdvance(text) > 120);
    const QRectF bounds(0, 0, 120, 200);
    LabelLayout labels(bounds, QColor(0, 0, 0, 170));
    const QRectF box = labels.place(painter, QPointF(60, 100), text);
    QVERIFY(bounds.contains(box));
    const QFontMetricsF metrics(painter.font());
    QVERIFY(box.height() >= 2 * metrics.height()); // on two lines
    QVERIFY(box.width() >= metrics.horizontalAdvance("(0.40, -0.50, -0.77)"));
    QCOMPARE(labels.texts(), QStringList{text});
    // Narrower still, the font gets smaller rather than the words cut.
    QImage narrow(60, 200, QImage::Format_RGB32);
    QPainter small(&narrow);
    LabelLayout tight(QRectF(0, 0, 60, 200), QColor(0, 0, 0, 170));
    const QRectF shrunk = tight.place(small, QPointF(30, 100), text);
    QVERIFY(QRectF(0, 0, 60, 200).contains(shrunk));
    QVERIFY(shrunk.width() <= 60);
}

namespace {
// One triangle facing the viewer on the left, one facing away on the right; the window is
// 40 x 20 and drawn eight times enlarged.
std::shared_ptr<const Trace> facingAndAway(bool withDegenerate)
{
    auto scene = std::make_shared<Scene>();
    // v1 (2, 2), v2 (2, 18), v3 (18, 18): (v2 - v1) x (v3 - v2) = (0, 16, 0) x (16, 0, 0),
    // whose z is 0 * 0 - 16 * 16 = -256 <= 0: visible.
    scene->addPolygon({{2, 2, 5}, {2, 18, 5}, {18, 18, 5}}, {200, 200, 200});
    // The same winding mirrored: n.z = +256 > 0, culled.
    scene->addPolygon({{22, 2, 5}, {38, 18, 5}, {22, 18, 5}}, {200, 200, 200});
    if (withDegenerate)
        scene->addPolygon({{25, 5, 5}, {30, 5, 5}, {35, 5, 5}}, {200, 200, 200});
    Settings settings;
    settings.width = 40;
    settings.height = 20;
    settings.fit = false;
    return run(scene, settings);
}

struct Drawn {
    QImage image;
    QStringList texts;
};

Drawn drawnWireframe(const Trace& trace, bool statuses)
{
    Drawn drawn{QImage(320, 160, QImage::Format_RGB32), {}};
    drawn.image.fill(QColor(64, 64, 64));
    QPainter painter(&drawn.image);
    WireframeStyle style;
    style.statuses = statuses;
    style.normals = false;
    style.lineWidth = 2;
    style.seen = QRectF(0, 0, 40, 20);
    LabelLayout labels(QRectF(0, 0, 320, 160), labelBacking(style));
    drawWireframe(painter, trace, {8.0, QPointF(0, 0)}, style, 20000, &labels);
    drawn.texts = labels.texts();
    return drawn;
}

// The colours along the vertical edge x = 8 * x0, rows 8 * 6 .. 8 * 14: clear of the corners
// and of the legend, which goes to the corner with fewest polygon corners (top right here).
std::vector<QRgb> edgeColumn(const QImage& image, int x0)
{
    std::vector<QRgb> colours;
    for (int y = 48; y < 112; ++y)
        colours.push_back(image.pixel(8 * x0, y));
    return colours;
}

int distance(QRgb a, QRgb b)
{
    return std::abs(qRed(a) - qRed(b)) + std::abs(qGreen(a) - qGreen(b)) +
           std::abs(qBlue(a) - qBlue(b));
}
} // namespace

void TestWriters::culledOutlinesStandApart()
{
    const auto trace = facingAndAway(false);
    QCOMPARE(trace->polygons[0].status, PolygonStatus::Visible);
    QCOMPARE(trace->polygons[1].status, PolygonStatus::Culled);
    const QRgb background = qRgb(64, 64, 64);
    const Drawn drawn = drawnWireframe(*trace, true);
    // The visible polygon's left edge (x = 2) is one unbroken line; the culled one's (x = 22)
    // is dashed: it has gaps of background between its dashes.
    const std::vector<QRgb> visible = edgeColumn(drawn.image, 2);
    const std::vector<QRgb> culled = edgeColumn(drawn.image, 22);
    for (QRgb c : visible)
        QVERIFY(distance(c, background) > 150);
    int gaps = 0;
    QRgb dash = 0;
    for (QRgb c : culled) {
        if (distance(c, background) < 30)
            ++gaps;
        else
            dash = c;
    }
    QVERIFY2(gaps >= 4, "the culled outline is not dashed");
    QVERIFY(dash != 0);
    // And of another colour: not a shade of the visible grey but a clear hue.
    QVERIFY(distance(dash, visible[10]) > 150);
    QVERIFY(qBlue(dash) - qRed(dash) > 100);
    // The legend says which is which, in the lecture's terms.
    QVERIFY(drawn.texts.contains("visible (n.z <= 0)"));
    QVERIFY(drawn.texts.contains("culled (n.z > 0)"));
    QVERIFY(!drawn.texts.contains("degenerate (no normal)"));
    QVERIFY(drawnWireframe(*facingAndAway(true), true).texts.contains("degenerate (no normal)"));
    // Before the Cull step nothing is known of the statuses: one pen, no legend.
    const Drawn before = drawnWireframe(*trace, false);
    QVERIFY(before.texts.isEmpty());
    QVERIFY(distance(edgeColumn(before.image, 22)[10], visible[10]) < 30);
}

void TestWriters::aCountedStatusIsDrawnAlike()
{
    // A worksheet asking how many polygons are culled draws them all with one pen.
    const auto trace = facingAndAway(false);
    auto hasBlue = [](const QImage& image) {
        for (int y = 0; y < image.height(); ++y)
            for (int x = 0; x < image.width(); ++x) {
                const QRgb c = image.pixel(x, y);
                if (qBlue(c) - qRed(c) > 100)
                    return true;
            }
        return false;
    };
    QVERIFY(hasBlue(wireframeImage(*trace, {Stage::Cull}, -1)));
    WireframeHidden hidden;
    hidden.statuses = true;
    QVERIFY(!hasBlue(wireframeImage(*trace, {Stage::Cull}, -1, hidden)));
}

void TestWriters::aPrintedLegendLiesUnderTheDrawing()
{
    // Two triangles that fill a 40 x 20 window: (0,0) (0,20) (40,20) facing the viewer,
    // a x b = (0, 20, 0) x (40, 0, 0) with z = -800 <= 0; (0,0) (40,0) (40,20) away, z = 40 * 20
    // = 800 > 0. Their edges run along every side of the window, where a legend in a corner
    // was crossed; the first is highlighted. On paper (400 pixels across, scale 10) the legend
    // is in a strip under the drawing, the light's direction in it: in the strip nothing but
    // the legend's grey words and the samples at its left, no line of a polygon.
    auto scene = std::make_shared<Scene>();
    scene->addPolygon({{0, 0, 5}, {0, 20, 5}, {40, 20, 5}}, {200, 200, 200});
    scene->addPolygon({{0, 0, 5}, {40, 0, 5}, {40, 20, 5}}, {200, 200, 200});
    scene->lights.push_back(Light{}); // towards the viewer: its arrow a point mid-window
    Settings settings;
    settings.width = 40;
    settings.height = 20;
    settings.fit = false;
    const auto trace = run(scene, settings);
    QCOMPARE(trace->polygons[1].status, PolygonStatus::Culled);
    const QImage image = wireframeImage(*trace, {Stage::Cull}, 0, {}, {400, 2.0, 24});
    const int drawing = 20 * 10 + 1;
    // Four rows: visible, culled, unit normal, light 1, each a line of a 24-pixel font.
    QVERIFY2(image.height() >= drawing + 4 * 24, qPrintable(QString::number(image.height())));
    int ink = 0;
    for (int y = drawing + 4; y < image.height(); ++y)
        for (int x = 110; x < image.width(); ++x) {
            const QRgb c = image.pixel(x, y);
            const int spread =
                std::max({qRed(c), qGreen(c), qBlue(c)}) - std::min({qRed(c), qGreen(c), qBlue(c)});
            QVERIFY2(spread < 12, qPrintable(QString("a coloured line at (%1, %2)").arg(x).arg(y)));
            ink += qRed(c) < 128;
        }
    QVERIFY(ink > 200); // the words are there
}

void TestWriters::aShadedPolygonIsFilledUnlessItsColourIsAsked()
{
    // From polygon 0's Shade step on, a page fills it with its colour (the only visible one of
    // the two); before that, or with a question open on its colour or cosine, it is an outline.
    const auto trace = facingAndAway(false);
    const glm::dvec3 c = trace->polygons[0].colour;
    const QRgb colour = QColor::fromRgbF(c.r, c.g, c.b).rgb();
    auto filled = [&](const Step& step, const WireframeHidden& hidden) {
        const QImage image = wireframeImage(*trace, step, -1, hidden, {400, 2.0, 24});
        int n = 0;
        for (int y = 0; y < image.height(); ++y)
            for (int x = 0; x < image.width(); ++x)
                n += image.pixel(x, y) == colour;
        return n;
    };
    // A triangle of half a 16 x 16 square, at 400 / 41.76 pixels a unit (the polygons' 36 units
    // and 8% each side): about 128 * 9.6^2 = 11,700 pixels, less its outline.
    QVERIFY2(filled({Stage::Shade, 0}, {}) > 9000,
             qPrintable(QString::number(filled({Stage::Shade, 0}, {}))));
    QVERIFY(filled({Stage::Image}, {}) > 0);
    // (A grey polygon: a few pixels of the outlines' smoothing may have its grey.)
    QVERIFY(filled({Stage::Cull}, {}) < 100);
    WireframeHidden asked;
    asked.colours = {0};
    QVERIFY(filled({Stage::Shade, 0}, asked) < 100);
    WireframeHidden pixel;
    pixel.anyColour = true;
    QVERIFY(filled({Stage::Shade, 0}, pixel) < 100);
    // Only visible polygons are filled: where the culled are counted, none is.
    WireframeHidden counted;
    counted.statuses = true;
    QVERIFY(filled({Stage::Shade, 0}, counted) < 100);
}

void TestWriters::channelsReversedWritesBlueGreenRed()
{
    // A renderer that writes new Color(b, g, r): every pixel of its image is the lecture's with
    // red and blue swapped, the background grey (128, 128, 128) as it was; the polygon's own
    // colour in the Trace is the lecture's.
    auto scene = std::make_shared<Scene>();
    scene->addPolygon({{2, 2, 5}, {2, 18, 5}, {18, 18, 5}}, {200, 100, 50});
    Settings settings;
    settings.width = 20;
    settings.height = 20;
    settings.fit = false;
    const auto lecture = run(scene, settings);
    settings.mistakes = mistakeBit(Mistake::ChannelsReversed);
    const auto reversed = run(scene, settings);
    QVERIFY(lecture && reversed);
    QCOMPARE(reversed->polygons[0].colour, lecture->polygons[0].colour);
    const QImage a = colourImage(*lecture, lecture->finalBuffers);
    const QImage b = colourImage(*reversed, reversed->finalBuffers);
    int swapped = 0;
    for (int y = 0; y < 20; ++y)
        for (int x = 0; x < 20; ++x) {
            const QRgb p = a.pixel(x, y);
            QCOMPARE(b.pixel(x, y), qRgb(qBlue(p), qGreen(p), qRed(p)));
            swapped += qRed(p) != qBlue(p);
        }
    // The triangle's pixels: no light, so ambient alone, 0.5 x (200, 100, 50) = (100, 50, 25).
    QVERIFY(swapped > 100);
    QCOMPARE(a.pixel(10, 12), qRgb(100, 50, 25));
    QCOMPARE(b.pixel(10, 12), qRgb(25, 50, 100));
}

void TestWriters::emptyPixelsAreCheckeredWhenEnlarged()
{
    // zbuffer.png of a 12 x 12 window: each pixel a 19 x 19 square (220 / 12 rounded up);
    // an empty one shows both squares of the checkerboard, a drawn one a single colour.
    FrameBuffer buffers;
    buffers.reset(12, 12, false);
    buffers.depth[5 * 12 + 5] = 3.0f;
    buffers.depth[5 * 12 + 6] = 4.0f;
    const QImage heatmap = depthHeatmapWithLegend(buffers, depthRange(buffers), Colormap::Grey);
    const int k = 19;
    QVERIFY(heatmap.width() >= 12 * k);
    for (int py = 0; py < 12; ++py)
        for (int px = 0; px < 12; ++px) {
            QSet<QRgb> colours;
            for (int y = 0; y < k; ++y)
                for (int x = 0; x < k; ++x)
                    colours.insert(heatmap.pixel(px * k + x, py * k + y));
            const bool drawn = py == 5 && (px == 5 || px == 6);
            QVERIFY2(
                drawn ? colours.size() == 1 : colours.size() >= 2,
                qPrintable(
                    QString("pixel (%1, %2): %3 colours").arg(px).arg(py).arg(colours.size())));
        }
    // The grey colormap: near black, far white; neither is a checker colour.
    QCOMPARE(heatmap.pixel(5 * k + 9, 5 * k + 9), qRgb(0, 0, 0));
    QCOMPARE(heatmap.pixel(6 * k + 9, 5 * k + 9), qRgb(255, 255, 255));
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

void TestWriters::printedPixelsAreNumberedSquares()
{
    // 36 picture pixels on the longer side of a 3 x 2 window: 36 / 3 = 12 a pixel, the least
    // that has a grid and numbers.
    QImage small(3, 2, QImage::Format_RGB32);
    small.fill(Qt::white);
    small.setPixel(2, 1, qRgb(255, 0, 0));
    QCOMPARE(printedPixels(small.size(), 36).factor, 12);
    QVERIFY(printedPixels(small.size(), 36).grid);
    const QImage printed = printedWindowPicture(small, 36, 10);
    // The squares sit right and below the margins of the numbers, with one line beyond them.
    const int left = printed.width() - 36 - 1, top = printed.height() - 24 - 1;
    QVERIFY(left > 0 && top > 0);
    QCOMPARE(printed.pixel(left + 2 * 12 + 6, top + 12 + 6), qRgb(255, 0, 0));
    QCOMPARE(printed.pixel(left + 1 * 12 + 6, top + 12 + 6), qRgb(255, 255, 255));
    // A line between pixels 0 and 1 of row 0, darker than either.
    QVERIFY(qRed(printed.pixel(left + 12, top + 6)) < 255);
    // The x numbers above column 0 and 2: dark text in the top margin over each.
    auto inked = [&](QRect area) {
        for (int y = area.top(); y <= area.bottom(); ++y)
            for (int x = area.left(); x <= area.right(); ++x)
                if (qGray(printed.pixel(x, y)) < 128)
                    return true;
        return false;
    };
    QVERIFY(inked(QRect(left, 0, 12, top - 2)));
    QVERIFY(inked(QRect(left + 24, 0, 12, top - 2)));
    QVERIFY(inked(QRect(0, top + 12, left - 2, 12))); // y = 1 at the left

    // 11 picture pixels a pixel: squares without a grid; a window larger than the side: made
    // smaller, smoothly.
    QCOMPARE(printedPixels(QSize(4, 2), 44).factor, 11);
    QVERIFY(!printedPixels(QSize(4, 2), 44).grid);
    QCOMPARE(printedWindowPicture(QImage(4, 2, QImage::Format_RGB32), 44, 10).size(),
             QSize(44, 22));
    QCOMPARE(printedPixels(QSize(600, 400), 440).factor, 0);
    // Not twice as large in whole pixels: made the side's size all the same.
    QCOMPARE(printedPixels(QSize(200, 200), 360).factor, 0);
    QCOMPARE(printedWindowPicture(QImage(200, 200, QImage::Format_RGB32), 360, 10).size(),
             QSize(360, 360));
    QCOMPARE(printedWindowPicture(QImage(600, 400, QImage::Format_RGB32), 440, 10).size(),
             QSize(440, 293));

    // The image on paper: where nothing is drawn, the heatmap's empty checkerboard, never the
    // background's flat grey.
    Scene scene;
    scene.lights = {{glm::dvec3(0, 0, -1), glm::dvec3(1)}};
    FrameBuffer buffers;
    buffers.reset(3, 2, false);
    Trace trace;
    trace.scene = std::make_shared<Scene>(scene);
    const QImage image = printedColourImage(trace, buffers, 36, 10);
    const int l = image.width() - 37, t = image.height() - 25;
    QSet<QRgb> inPixel;
    for (int y = 0; y < 12; ++y)
        for (int x = 0; x < 12; ++x)
            inPixel.insert(image.pixel(l + 1 + x % 11, t + 1 + y % 11));
    QVERIFY(inPixel.contains(emptyDepthColour(0, 0)));
    QVERIFY(inPixel.contains(emptyDepthColour(8, 0)));
}

QTEST_MAIN(TestWriters)
#include "tst_writers.moc"
