// SPDX-License-Identifier: MIT
// pipestep-cli diff end to end: two runs compared pixel by pixel, polygon by polygon and
// matrix by matrix, each count checked against the snapshots' own files read here.
#include "clitest.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QImage>
#include <QJsonArray>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>

using namespace clitest;

class TestCliDiff : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    void aSnapshotWithItselfIsIdentical();
    void flatAgainstGouraudCountsTheColoursThatDiffer();
    void theOrderOfOperationsShowsInEveryPart();
    void eachKindOfPixelHasItsColour();
    void badInputIsRefused();
    void yourImageAgainstTheLectures();
    void yourNumbersStageByStage();

private:
    QString render(const QString& name, const QStringList& options)
    {
        const QString out = m_dir.filePath(name);
        const Result r = cli(QStringList{"render", m_tetras, "--out", out} + options);
        if (r.exitCode != 0)
            qWarning("%s", qPrintable(r.err));
        return out;
    }
    QTemporaryDir m_dir;
    QString m_tetras;
};

void TestCliDiff::initTestCase()
{
    const QString problem = prepareCliTests(m_dir);
    QVERIFY2(problem.isEmpty(), qPrintable(problem));
    m_tetras = writeTetras(m_dir);
}

void TestCliDiff::aSnapshotWithItselfIsIdentical()
{
    const QString a = render("same", {});
    const QString out = m_dir.filePath("same-diff");
    const Result r = cli({"diff", a, a, "--out", out});
    QCOMPARE(r.exitCode, 0);
    QCOMPARE(r.out, QString("pixels_differ=0 of 360000 polygons_differ=0 matrices_differ=no\n"));
    for (const char* name : {"diff.png", "diff.csv", "summary.json"})
        QVERIFY2(QFile::exists(QDir(out).filePath(name)), name);
    QCOMPARE(lines(QDir(out).filePath("diff.csv")), QList<QByteArray>{"polygon,field,a,b"});
    const QJsonObject summary = json(QDir(out).filePath("summary.json"));
    QVERIFY(summary["identical"].toBool());
    QCOMPARE(summary["pixels"].toObject()["differ"].toInt(), 0);
    // A scene run with no settings file is the same run as render's defaults.
    const Result scene = cli({"diff", a, m_tetras, "--out", m_dir.filePath("scene-diff")});
    QCOMPARE(scene.exitCode, 0);
}

void TestCliDiff::flatAgainstGouraudCountsTheColoursThatDiffer()
{
    const QDir scenes(PIPESTEP_COURSE_SCENES);
    if (!scenes.exists())
        QFAIL("the course scenes are missing from tests/data/scenes");
    const QString ball = scenes.filePath("comp261-a-ball.txt");
    const QString flat = m_dir.filePath("ball-flat"), gouraud = m_dir.filePath("ball-gouraud");
    QCOMPARE(cli({"render", ball, "--out", flat}).exitCode, 0);
    QCOMPARE(cli({"render", ball, "--out", gouraud, "--shading", "gouraud"}).exitCode, 0);
    // The same polygons cover the same pixels; only colours can differ. Counted here from the
    // two images themselves.
    const QImage a(QDir(flat).filePath("image.png")), b(QDir(gouraud).filePath("image.png"));
    QCOMPARE(a.size(), b.size());
    int differ = 0;
    for (int y = 0; y < a.height(); ++y)
        for (int x = 0; x < a.width(); ++x)
            differ += a.pixel(x, y) != b.pixel(x, y);
    QVERIFY(differ > 1000);
    const QString out = m_dir.filePath("ball-diff");
    const Result r = cli({"diff", flat, gouraud, "--out", out});
    QCOMPARE(r.exitCode, 3);
    QCOMPARE(
        r.out,
        QString("pixels_differ=%1 of 360000 polygons_differ=0 matrices_differ=no\n").arg(differ));
    const QJsonObject pixels = json(QDir(out).filePath("summary.json"))["pixels"].toObject();
    QCOMPARE(pixels["another_colour"].toInt(), differ);
    QCOMPARE(pixels["another_polygon"].toInt(), 0);
    QCOMPARE(pixels["drawn_in_a_only"].toInt(), 0);
    QCOMPARE(pixels["drawn_in_b_only"].toInt(), 0);
}

void TestCliDiff::theOrderOfOperationsShowsInEveryPart()
{
    // T(100, 0, 0) then S(0.5) against S(0.5) then T(100, 0, 0), unfitted. Worked by hand in
    // maths form: S T (x, y, z, 1) = (0.5 x + 50, ...), T S (x, y, z, 1) = (0.5 x + 100, ...):
    // M's first row ends in 50 against 100 and nothing else differs. The tetrahedra land 50
    // pixels apart, so their pixels differ.
    const QString st = m_dir.filePath("s-t.json"), ts = m_dir.filePath("t-s.json");
    writeFile(m_dir, "s-t.json",
              R"({"fit": false, "operations": [{"operation": "translate", "x": 100, "y": 0,
                  "z": 0}, {"operation": "scale", "x": 0.5, "y": 0.5, "z": 0.5}]})");
    writeFile(m_dir, "t-s.json",
              R"({"fit": false, "operations": [{"operation": "scale", "x": 0.5, "y": 0.5,
                  "z": 0.5}, {"operation": "translate", "x": 100, "y": 0, "z": 0}]})");
    const QString out = m_dir.filePath("order-diff");
    const Result r =
        cli({"diff", m_tetras, m_tetras, "--a-settings", st, "--b-settings", ts, "--out", out});
    QCOMPARE(r.exitCode, 3);
    QVERIFY2(r.out.endsWith("matrices_differ=yes\n"), qPrintable(r.out));
    const QJsonObject summary = json(QDir(out).filePath("summary.json"));
    const QJsonArray entries = summary["combined_entries"].toArray();
    QCOMPARE(entries.size(), 1);
    QCOMPARE(entries[0].toObject()["row"].toInt(), 1);
    QCOMPARE(entries[0].toObject()["column"].toInt(), 4);
    QCOMPARE(entries[0].toObject()["a"].toDouble(), 50.0);
    QCOMPARE(entries[0].toObject()["b"].toDouble(), 100.0);
    // Halving and moving by whole pixels are exact in binary: every polygon keeps its unit
    // normal, cosine, colour and pixel counts to the last bit, so no polygon differs, and
    // diff.csv has its header alone; the pixels they cover are elsewhere.
    QVERIFY2(r.out.contains(" polygons_differ=0 "), qPrintable(r.out));
    QCOMPARE(lines(QDir(out).filePath("diff.csv")).size(), 1);
    QVERIFY(summary["pixels"].toObject()["differ"].toInt() > 0);
    QVERIFY(summary["pixels"].toObject()["drawn_in_a_only"].toInt() > 0);
}

void TestCliDiff::eachKindOfPixelHasItsColour()
{
    // All four polygons against the first two drawn: where A has a polygon and B nothing the
    // pixel is orange in diff.png, where B's polygon 1 was later covered in A it is purple.
    const QString all = render("all", {}), two = render("two", {"--until-polygon", "2"});
    const QString out = m_dir.filePath("kinds-diff");
    const Result r = cli({"diff", all, two, "--out", out});
    QCOMPARE(r.exitCode, 3);
    QByteArray ownersAll, ownersTwo;
    npyHeader(QDir(all).filePath("owner.npy"), &ownersAll);
    npyHeader(QDir(two).filePath("owner.npy"), &ownersTwo);
    const auto* a = reinterpret_cast<const int32_t*>(ownersAll.constData());
    const auto* b = reinterpret_cast<const int32_t*>(ownersTwo.constData());
    const QImage diff(QDir(out).filePath("diff.png"));
    QCOMPARE(diff.width(), 600);
    QVERIFY(diff.height() > 600); // the legend below
    int onlyInA = 0, other = 0;
    for (int i = 0; i < 600 * 600; ++i) {
        const QRgb shown = diff.pixel(i % 600, i / 600);
        if (a[i] >= 0 && b[i] < 0) {
            ++onlyInA;
            QCOMPARE(shown, qRgb(230, 159, 0));
        } else if (a[i] >= 0 && b[i] >= 0 && a[i] != b[i]) {
            ++other;
            QCOMPARE(shown, qRgb(204, 121, 167));
        }
    }
    QVERIFY(onlyInA > 0);
    const QJsonObject pixels = json(QDir(out).filePath("summary.json"))["pixels"].toObject();
    QCOMPARE(pixels["drawn_in_a_only"].toInt(), onlyInA);
    QCOMPARE(pixels["another_polygon"].toInt(), other);
    QCOMPARE(pixels["drawn_in_b_only"].toInt(), 0);

    // Each row of diff.csv is a cell of A's polygons.csv against the same cell of B's, and
    // every cell that differs has its row: polygons 2 and 3 are not drawn yet in B.
    const QList<QByteArray> tableA = lines(QDir(all).filePath("polygons.csv"));
    const QList<QByteArray> tableB = lines(QDir(two).filePath("polygons.csv"));
    QCOMPARE(tableA[0], tableB[0]);
    const QList<QByteArray> header = tableA[0].split(',');
    QList<QByteArray> expected{"polygon,field,a,b"};
    for (int p = 1; p < tableA.size(); ++p) {
        const QList<QByteArray> ca = tableA[p].split(','), cb = tableB[p].split(',');
        for (int c = 1; c < header.size(); ++c)
            if (ca[c] != cb[c])
                expected << ca[0] + ',' + header[c] + ',' + ca[c] + ',' + cb[c];
    }
    QVERIFY(expected.size() > 2);
    QCOMPARE(lines(QDir(out).filePath("diff.csv")), expected);
}

void TestCliDiff::badInputIsRefused()
{
    const QString a = render("bad-a", {}), small = render("bad-small", {"--size", "300x300"});
    const QString out = m_dir.filePath("bad-diff");
    Result r = cli({"diff", a, small, "--out", out});
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains("A is 600 x 600 pixels and B 300 x 300"), qPrintable(r.err));
    QVERIFY(!QFile::exists(out)); // nothing written
    r = cli({"diff", a, m_dir.filePath("nowhere"), "--out", out});
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains("nowhere (B): no such snapshot folder or scene file"),
             qPrintable(r.err));
    QDir(m_dir.path()).mkdir("empty");
    r = cli({"diff", m_dir.filePath("empty"), a, "--out", out});
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains("owner.npy") && r.err.contains("render wrote"), qPrintable(r.err));
    r = cli({"diff", a, a, "--a-settings", m_dir.filePath("x.json"), "--out", out});
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains("--a-settings goes with a scene"), qPrintable(r.err));
    r = cli({"diff", a, "--out", out});
    QCOMPARE(r.exitCode, 2);

    // Hostile snapshots: a truncated owner.npy, a row of polygons.csv short of a cell, a
    // matrix.json without its matrix. Each refused, named, nothing written.
    auto broken = [&](const QString& name, const QString& file, auto spoil) {
        const QString folder = render(name, {});
        QFile f(QDir(folder).filePath(file));
        QVERIFY(f.open(QIODevice::ReadOnly));
        QByteArray bytes = f.readAll();
        f.close();
        spoil(bytes);
        QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
        f.write(bytes);
        f.close();
        const Result bad = cli({"diff", a, folder, "--out", out});
        QCOMPARE(bad.exitCode, 2);
        QVERIFY2(bad.err.contains(file), qPrintable(bad.err));
        QVERIFY(!QFile::exists(out));
    };
    broken("short-npy", "owner.npy", [](QByteArray& b) { b.chop(4); });
    broken("short-csv", "polygons.csv", [](QByteArray& b) {
        const qsizetype secondLine = b.indexOf('\n') + 1; // the header stays whole
        b.remove(b.indexOf(',', secondLine), 1);          // the first row a cell short
    });
    broken("no-matrix", "matrix.json", [](QByteArray& b) { b = "{}"; });
}

void TestCliDiff::yourImageAgainstTheLectures()
{
    // A render's own image.png: nothing differs.
    const QString a = render("lecture", {});
    const QString own = QDir(a).filePath("image.png");
    const Result same = cli({"diff", a, own, "--out", m_dir.filePath("own")});
    QCOMPARE(same.exitCode, 0);
    QCOMPARE(same.out, QString("pixels_differ=0 of 360000 holes=0 extra=0 wrong_colour=0 "
                               "other_polygon=0 rounding=0 ties=0\n"));
    for (const char* name : {"diff.png", "diff.csv", "summary.json"})
        QVERIFY2(QFile::exists(m_dir.filePath(QStringLiteral("own/") + name)), name);

    // The image of a renderer that culls the wrong way round: diagnosed as that, with advice.
    const QString wrong = render("cull-sign", {"--mistake", "cull-sign"});
    const QString out = m_dir.filePath("diagnosed");
    const Result r =
        cli({"diff", a, QDir(wrong).filePath("image.png"), "--out", out, "--diagnose"});
    QCOMPARE(r.exitCode, 3);
    QVERIFY2(r.out.contains("\nbest=cull-sign explains=100.0%\n"), qPrintable(r.out));
    QVERIFY2(r.out.contains("check the sign of n.z in your cull test"), qPrintable(r.out));
    const QJsonObject summary = json(QDir(out).filePath("summary.json"));
    QVERIFY(!summary["identical"].toBool());
    const QJsonArray diagnosis = summary["diagnosis"].toArray();
    QVERIFY(!diagnosis.isEmpty() && diagnosis.size() <= 5);
    QCOMPARE(diagnosis[0].toObject()["mistakes"].toArray(), QJsonArray{"cull-sign"});
    QCOMPARE(diagnosis[0].toObject()["explains"].toDouble(), 1.0);
    QCOMPARE(summary["best"].toArray(), QJsonArray{"cull-sign"});
    // The pixels that differ are those of the two images that differ, counted here.
    const QImage lecture(own), theirs(QDir(wrong).filePath("image.png"));
    int differ = 0;
    for (int y = 0; y < 600; ++y)
        for (int x = 0; x < 600; ++x)
            differ += lecture.pixel(x, y) != theirs.pixel(x, y);
    const QJsonObject pixels = summary["pixels"].toObject();
    QCOMPARE(pixels["differ"].toInt() + pixels["rounding"].toInt(), differ);
    QVERIFY(QImage(QDir(out).filePath("diff.png")).width() > 1200);

    // A renderer of the course's own convention (whole-number samples, truncated colours) is
    // told apart from a mistaken one: its image is compared under that convention, and the
    // mistake it makes as well is still found whole.
    const QString course = render("comp261", {"--convention", "comp261"});
    const Result same261 =
        cli({"diff", a, QDir(course).filePath("image.png"), "--out", m_dir.filePath("c261")});
    QCOMPARE(same261.exitCode, 0);
    QVERIFY2(same261.out.startsWith("convention: Your image follows the comp261 convention"),
             qPrintable(same261.out));
    QCOMPARE(json(m_dir.filePath("c261/summary.json"))["convention_assumed"].toString(),
             QString("comp261"));
    const QString both =
        render("comp261-cull-sign", {"--convention", "comp261", "--mistake", "cull-sign"});
    const Result mistaken = cli({"diff", a, QDir(both).filePath("image.png"), "--out",
                                 m_dir.filePath("c261-cs"), "--diagnose"});
    QCOMPARE(mistaken.exitCode, 3);
    QVERIFY2(mistaken.out.contains("convention: Your image follows the comp261 convention") &&
                 mistaken.out.contains("\nbest=cull-sign explains=100.0%\n"),
             qPrintable(mistaken.out));
    // The lecture's own image is not taken for the other convention.
    QVERIFY(!same.out.contains("convention:"));
    QVERIFY(json(m_dir.filePath("own/summary.json"))["convention_assumed"].isNull());

    // Another size is refused, and nothing written.
    const QImage small = lecture.scaled(300, 300);
    const QString smallPath = m_dir.filePath("small.png");
    QVERIFY(small.save(smallPath));
    const Result refused = cli({"diff", a, smallPath, "--out", m_dir.filePath("refused")});
    QCOMPARE(refused.exitCode, 2);
    QVERIFY2(refused.err.contains("small.png is 300 x 300 pixels, the lecture's window 600 x 600"),
             qPrintable(refused.err));
    QVERIFY(!QFileInfo::exists(m_dir.filePath("refused")));
    // --diagnose with two runs is refused.
    QCOMPARE(cli({"diff", a, a, "--out", m_dir.filePath("x"), "--diagnose"}).exitCode, 2);
}

void TestCliDiff::yourNumbersStageByStage()
{
    // One triangle, unfitted in a 10 x 10 window: (1, 1) (1, 9) (9, 1) at z = 5, the light
    // towards the viewer. a = (0, 8, 0), b = (8, -8, 0): n = a x b = (0, 0, -64), n^ = (0, 0,
    // -1), visible, cos = 1. a = 0.5: O = min(1, 1.5 (200, 100, 50) / 255) = (255, 150, 75) /
    // 255. Row 1 (centre 1.5): from the edge x = 1 to the hypotenuse x + y = 10, x = 8.5.
    const QString scene = writeFile(m_dir, "one.txt", "0 0 -1\n1 1 5 1 9 5 9 1 5 200 100 50\n");
    const QString lecture = m_dir.filePath("one-lecture");
    QCOMPARE(cli({"render", scene, "--out", lecture, "--no-fit", "--size", "10x10"}).exitCode, 0);
    auto folder = [&](const QString& name, const QByteArray& polygons, const QByteArray& edges) {
        QDir(m_dir.path()).mkpath(name);
        if (!polygons.isEmpty())
            writeFile(m_dir, name + "/polygons.csv", polygons);
        if (!edges.isEmpty())
            writeFile(m_dir, name + "/edges.csv", edges);
        return m_dir.filePath(name);
    };
    const QByteArray header = "polygon,status,nx,ny,nz,cos,r,g,b\n";
    const QByteArray edgesHeader = "polygon,y,xL,zL,xR,zR\n";
    // Right: a normal not divided by its length is no difference; colours 0-1; rows 1 to 8
    // (centres 1.5 to 8.5 in [1, 9)), each from x = 1 to 10 - (y + 0.5).
    QByteArray rows = edgesHeader;
    for (int y = 1; y <= 8; ++y)
        rows += "0," + QByteArray::number(y) + ",1,5," + QByteArray::number(9.5 - y) + ",5\n";
    const QString right =
        folder("mine-right", header + "0,visible,0,0,-64,1,1,0.588235,0.294118\n", rows);
    Result r = cli({"diff", lecture, right, "--out", m_dir.filePath("d-right")});
    QCOMPARE(r.exitCode, 0);
    QVERIFY2(r.out.contains("stage normal: 1 polygons compared, all the lecture's"),
             qPrintable(r.out));
    QVERIFY2(r.out.contains("stage colour: 1 polygons compared, all the lecture's"),
             qPrintable(r.out));
    QVERIFY2(r.out.contains("first_stage=none"), qPrintable(r.out));
    // A colour wrong, in 0-255: the first stage that differs is the colour, on line 2.
    const QString colour = folder("mine-colour", header + "0,visible,0,0,-1,1,255,100,50\n", {});
    r = cli({"diff", lecture, colour, "--out", m_dir.filePath("d-colour")});
    QCOMPARE(r.exitCode, 3);
    QVERIFY2(r.out.contains("first_stage=colour polygon=0 value=r,g,b yours=(255,100,50) "
                            "lecture=(255,150,75)"),
             qPrintable(r.out));
    QVERIFY2(r.out.contains("first: polygons.csv:2: polygon 0's colour"), qPrintable(r.out));
    QVERIFY2(r.out.contains("O_c = min(1, (a_c + sum_k I_kc max(0, cos_k)) R_c)"),
             qPrintable(r.out));
    const QJsonObject summary = json(m_dir.filePath("d-colour/summary.json"));
    QCOMPARE(summary["first_stage"].toString(), QString("colour"));
    // Culled where the lecture's is visible: the cull, before the colour.
    const QString cull = folder("mine-cull", header + "0,culled,0,0,-1,,,,\n", {});
    r = cli({"diff", lecture, cull, "--out", m_dir.filePath("d-cull")});
    QVERIFY2(r.out.contains("first_stage=cull polygon=0 value=status yours=culled lecture=visible"),
             qPrintable(r.out));
    QVERIFY2(r.out.contains("n^.z = -1.0000 <= 0"), qPrintable(r.out));
    // Row 1's right end at 8, not 8.5.
    const QString edges = folder("mine-edges", {}, edgesHeader + "0,1,1,5,8,5\n");
    r = cli({"diff", lecture, edges, "--out", m_dir.filePath("d-edges")});
    QCOMPARE(r.exitCode, 3);
    QVERIFY2(r.out.contains("first_stage=edges polygon=0 value=xR yours=8.0000 lecture=8.5000"),
             qPrintable(r.out));
    QVERIFY2(r.out.contains("edges.csv:2"), qPrintable(r.out));
    // And the rows 2 to 8 it left out.
    QVERIFY2(r.out.contains("stage edges: 8 rows compared, 8 differ"), qPrintable(r.out));

    // Hostile folders: nothing of theirs, a depth.npy that is not one, a CSV without its
    // header. Each refused with the file, nothing written.
    const QString out = m_dir.filePath("d-bad");
    r = cli({"diff", lecture, folder("mine-empty", {}, {}), "--out", out});
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains("none of polygons.csv, edges.csv, depth.npy or image.png"),
             qPrintable(r.err));
    const QString npy = folder("mine-npy", {}, {});
    writeFile(m_dir, "mine-npy/depth.npy", "not a numpy file");
    r = cli({"diff", lecture, npy, "--out", out});
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains("depth.npy: not a NumPy .npy file"), qPrintable(r.err));
    r = cli({"diff", lecture, folder("mine-noheader", "0,visible,0,0,-1\n", {}), "--out", out});
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains("polygons.csv:1: no column 'polygon'"), qPrintable(r.err));
    QVERIFY(!QFile::exists(out));
}

QTEST_GUILESS_MAIN(TestCliDiff)
#include "tst_clidiff.moc"
