// SPDX-License-Identifier: MIT
// pipestep-cli given what it must refuse: bad and hostile files, bad usage, a trace too large, a
// folder or a disk that will not take the export. Exit 2 or 1, and nothing half written.
#include "clitest.h"

#include <QDir>
#include <QFile>
#include <QImage>
#include <QJsonArray>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

using namespace clitest;

class TestCliFailures : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    void badSceneWritesNothing_data();
    void badSceneWritesNothing();
    void hostileButReadableFiles();
    void specialFilesAreNotRead();
    void aTraceTooLargeIsRefusedUpFront();
    void badUsageWritesNothing_data();
    void badUsageWritesNothing();
    void outputFolderCannotBeMade();
    void failingExportLeavesNoHalfFile();
    void aFailedExportKeepsTheEarlierSnapshot();
    void theFirstErrorOfAHugeFileIsSaidAtOnce();
    void aRunLargerThanTheAddressSpaceIsRefused();
    void checkAndRenderAgreeOnATinyTriangle();
    void anImageThatDrawsNothingAssumesNothing();
    void slipsGetTheirOwnMessages();

private:
    QString scene(const QString& name, const QByteArray& bytes)
    {
        return writeFile(m_dir, name, bytes);
    }
    QTemporaryDir m_dir;
    QString m_tetras;
};

void TestCliFailures::initTestCase()
{
    const QString problem = prepareCliTests(m_dir);
    QVERIFY2(problem.isEmpty(), qPrintable(problem));
    m_tetras = writeTetras(m_dir);
}

void TestCliFailures::badSceneWritesNothing_data()
{
    QTest::addColumn<QString>("name");
    QTest::addColumn<QByteArray>("bytes");
    QTest::addColumn<QString>("message");
    QTest::newRow("a word") << "word.txt" << QByteArray("0 0 -1\n0 0 0 0 x 0 10 10 0 1 1 1\n")
                            << ":2: error: 'x' is not a number";
    QTest::newRow("wrong field count") << "count.txt" << QByteArray("0 0 -1\n0 0 0 0 1 0 5\n")
                                       << ":2: error: expected 3 numbers for each vertex";
    QTest::newRow("NaN") << "nan.txt" << QByteArray("0 0 -1\n0 0 0 0 nan 0 10 10 0 1 1 1\n")
                         << ":2: error: 'nan' is not a finite number";
    QTest::newRow("reflectance 256")
        << "r.txt" << QByteArray("0 0 -1\n0 0 0 0 1 0 10 10 0 1 256 1\n")
        << ":2: error: reflectance '256' is outside 0-255";
    QTest::newRow("two vertices") << "two.txt" << QByteArray("0 0 -1\n0 0 0 0 1 0 1 1 1\n")
                                  << ":2: error: a polygon needs at least 3 vertices";
    QTest::newRow("empty") << "empty.txt" << QByteArray() << ":1: error: the file is empty";
    QTest::newRow("light only") << "light.txt" << QByteArray("0 0 -1\n")
                                << ":2: error: the file has a light but no polygons";
    QTest::newRow("zero light") << "zero.txt" << QByteArray("0 0 0\n0 0 0 0 1 0 1 1 0 1 1 1\n")
                                << ":1: error: the light direction (0, 0, 0) has no length";
    QTest::newRow("count mismatch") << "b.txt" << QByteArray("2\n1,1,1,0,0,0,0,1,0,1,1,0\n0,0,-1")
                                    << ":1: error: the count line says 2 polygons, the file has 1";
    QTest::newRow("binary") << "bin.txt"
                            << QByteArray("\x7f"
                                          "ELF\x02\x01\x01\0\0\0",
                                          10)
                            << ":1: error: binary data";
    QTest::newRow("50 MB line") << "long.txt" << QByteArray("0 0 -1\n") + QByteArray(50 << 20, '1')
                                << ":2: error: the line is 52428800 characters long";
    QTest::newRow("missing") << "" << QByteArray()
                             << ":0: error: cannot open the file: No such file or directory";
    // What hostile files did before: a line end one reader saw and another did not, indices
    // past what was loaded, numbers past what the arithmetic holds.
    const QByteArray loneCr("v 0 0 0 0\rf 1 2 100000000\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    QTest::newRow("OBJ with a lone CR")
        << "cr.obj" << loneCr
        << ":2: error: vertex '2' does not exist: 1 vertices come before this face";
    QTest::newRow("the same as .txt")
        << "cr.txt" << loneCr
        << ":2: error: vertex '2' does not exist: 1 vertices come before this face";
    QTest::newRow("OBJ index 1e30")
        << "e30.obj" << QByteArray("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 1e30\n")
        << ":4: error: '1e30' is not a vertex index";
    QTest::newRow("OBJ index 0") << "zero.obj" << QByteArray("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n")
                                 << ":4: error: vertex index 0 in '0': OBJ counts from 1";
    QTest::newRow("OBJ vertex 1e300")
        << "far.obj" << QByteArray("v 1e300 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")
        << ":1: error: '1e300' is too large (at most 1e15)";
    QTest::newRow("two signs") << "signs.txt" << QByteArray("0 0 -1\n+-5 0 0 0 1 0 1 1 0 1 1 1\n")
                               << ":2: error: '+-5' is not a number";
    QTest::newRow("a count past 64 bits")
        << "huge.txt" << QByteArray("99999999999999999999999\n1,1,1,0,0,0,0,1,0,1,1,0\n0,0,-1\n")
        << ":1: error: the count line says '99999999999999999999999' polygons: too many for any "
           "scene (at most 10000000)";
}

void TestCliFailures::badSceneWritesNothing()
{
    QFETCH(QString, name);
    QFETCH(QByteArray, bytes);
    QFETCH(QString, message);
    const QString path = name.isEmpty() ? m_dir.filePath("no-such-scene.txt") : scene(name, bytes);
    const QString out = m_dir.filePath("bad-" + QString::number(qHash(message)));
    const Result r = cli({"render", path, "--out", out});
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.startsWith(path + message), qPrintable(r.err));
    QVERIFY(!QFileInfo::exists(out));
    QCOMPARE(cli({"check", path}).exitCode, 2);
}

void TestCliFailures::hostileButReadableFiles()
{
    // A form feed or vertical tab is a blank to every reader, a byte order mark is no part of
    // the text, and a light of length 1e-30 still points somewhere.
    struct File {
        const char* name;
        QByteArray bytes;
        int vertices;
    };
    const File files[] = {
        {"ff.obj", "v 0 0 0\n\fv 0 1 0\n\vv 1 0 0\nf 1 2 3\n", 3},
        {"ff.txt", "v 0 0 0\n\fv 0 1 0\n\vv 1 0 0\nf 1 2 3\n", 3},
        {"bom.txt",
         "\xEF\xBB\xBF"
         "0 0 -1\n0 0 0 0 10 0 10 10 0 255 0 0\n",
         3},
        {"tiny-light.txt", "1e-30 0 0\n0 0 0 0 10 0 10 10 0 255 0 0\n", 3},
    };
    for (const File& file : files) {
        const QString path = scene(file.name, file.bytes);
        const QString out = m_dir.filePath(QString("readable-") + file.name);
        const Result r = cli({"render", path, "--out", out});
        QVERIFY2(r.exitCode == 0, qPrintable(file.name + (": " + r.err)));
        QCOMPARE(lines(out + "/vertices.csv").size(), file.vertices + 1);
    }
    QVERIFY(json(m_dir.filePath("readable-tiny-light.txt/manifest.json"))["lights_in_effect"]
                .toObject()["lights"]
                .toArray()[0]
                .toObject()["direction_view"]
                .toArray() == (QJsonArray{1, 0, 0}));
}

void TestCliFailures::specialFilesAreNotRead()
{
    // A device never ends and a pipe may never open: neither is read, at once.
    const QString fifo = m_dir.filePath("pipe.txt");
    QCOMPARE(QProcess::execute("mkfifo", {fifo}), 0);
    for (const QString& path :
         {QStringLiteral("/dev/zero"), QStringLiteral("/dev/urandom"), fifo}) {
        const Result r = cli({"render", path, "--out", m_dir.filePath("special")});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.startsWith(path + ":0: error: is not a regular file"), qPrintable(r.err));
        QCOMPARE(cli({"check", path}).exitCode, 2);
    }
    QVERIFY(!QFileInfo::exists(m_dir.filePath("special")));
    // An OBJ's material file that is a device: not read, the faces grey.
    const QString obj =
        scene("mtl-zero.obj", "mtllib /dev/zero\nv 0 0 0\nv 0 1 0\nv 1 0 0\nf 1 2 3\n");
    QCOMPARE(cli({"render", obj, "--out", m_dir.filePath("mtl-zero")}).exitCode, 0);
    // A lesson whose lesson.json is a link to /dev/zero, or whose scene is a pipe.
    const QString linked = m_dir.filePath("linked-lesson");
    QDir().mkpath(linked);
    QVERIFY(QFile::link("/dev/zero", linked + "/lesson.json"));
    Result r = cli({"check", linked});
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains("lesson.json:0: error: is not a regular file"), qPrintable(r.err));
    const QString piped = m_dir.filePath("piped-lesson");
    QDir().mkpath(piped);
    QCOMPARE(QProcess::execute("mkfifo", {piped + "/scene.txt"}), 0);
    QFile json(piped + "/lesson.json");
    QVERIFY(json.open(QIODevice::WriteOnly));
    json.write(
        R"({"title": "t", "scene": "scene.txt", "steps": [{"at": {"stage": "input"}, "text": "a"}]})");
    json.close();
    r = cli({"check", piped});
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains("scene.txt:0: error: is not a regular file"), qPrintable(r.err));
}

void TestCliFailures::aTraceTooLargeIsRefusedUpFront()
{
    // Copies of one triangle 2,000,000 wide, each covering the whole unfitted 600x600 window:
    // 100 of them make 100 x 600 x 600 = 36,000,000 writes. Each keeps its 600 rows whole, 40
    // bytes a row and at most 10 words of pass bits, 600 x (40 + 80) = 72,000 bytes, 7.2 MB in
    // all; the final buffers and 16 checkpoints (one each 4 windows' writes, at most 16) of
    // 360,000 pixels at 8 bytes take 17 x 2.88 MB = 48.96 MB, the polygons and vertices a few
    // kB: up to 56 MB.
    const QByteArray triangle = "-1000000 -1000000 5 0 1000000 5 1000000 -1000000 5 200 200 200\n";
    const QString few = scene("cover-few.txt", "0 0 -1\n" + triangle.repeated(100));
    const QString many = scene("cover-many.txt", "0 0 -1\n" + triangle.repeated(100000));
    Result r =
        cli({"render", few, "--out", m_dir.filePath("cover"), "--no-fit", "--trace-limit", "20"});
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains("the trace of this run would take up to 56 MB (36000000 z-buffer "
                            "writes), more than the 20 MB allowed: try a smaller window"),
             qPrintable(r.err));
    // 100,000 of them, 36,000,000,000 writes and up to 7.2 GB, are refused before any is made.
    r = cli(
        {"render", many, "--out", m_dir.filePath("cover"), "--no-fit", "--trace-limit", "1000"});
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains("36000000000 z-buffer writes"), qPrintable(r.err));
    QVERIFY(!QFileInfo::exists(m_dir.filePath("cover")));
    // Within the limit the same run is made.
    QCOMPARE(
        cli({"render", few, "--out", m_dir.filePath("cover"), "--no-fit", "--trace-limit", "60"})
            .exitCode,
        0);
}

void TestCliFailures::badUsageWritesNothing_data()
{
    QTest::addColumn<QStringList>("arguments");
    QTest::addColumn<QString>("message");
    QTest::newRow("no --out") << QStringList{} << "--out DIR is required";
    QTest::newRow("size 0x0") << QStringList{"--size", "0x0"}
                              << "--size 0x0: a window is 1 to 16384 pixels a side";
    QTest::newRow("size in words") << QStringList{"--size", "big"} << "--size must be WxH";
    QTest::newRow("size too large")
        << QStringList{"--size", "100000x10"} << "--size 100000x10: a window is 1 to 16384";
    QTest::newRow("unknown operation")
        << QStringList{"--op", "shear:1"} << "the operation must be translate:X,Y,Z";
    QTest::newRow("operation without numbers")
        << QStringList{"--op", "translate:1,2"} << "needs three numbers X,Y,Z";
    QTest::newRow("angle not a number")
        << QStringList{"--rotate-x", "ninety"} << "--rotate-x: 'ninety' is not a number";
    QTest::newRow("zero light") << QStringList{"--light", "0,0,0"} << "points nowhere";
    QTest::newRow("ambient above 1")
        << QStringList{"--ambient", "2,0,0"}
        << "--ambient 2,0,0: ambient light is 0 to 1 in each channel, not 2";
    QTest::newRow("a level of another scale")
        << QStringList{"--ambient", "128/256,0,0"}
        << "--ambient 128/256,0,0: a level as a fraction is N/255, as the course's sliders give "
           "it (128/255), got '128/256'";
    QTest::newRow("a fraction of too much light")
        << QStringList{"--ambient", "300/255,0,0"} << "ambient light is 0 to 1 in each channel";
    QTest::newRow("unknown shading")
        << QStringList{"--shading", "toon"} << "--shading must be flat, gouraud or phong";
    QTest::newRow("until-polygon too far")
        << QStringList{"--until-polygon", "99"} << "--until-polygon must be 0 to 4";
    QTest::newRow("unknown option") << QStringList{"--frobnicate"} << "Unknown option 'frobnicate'";
    QTest::newRow("unknown colormap")
        << QStringList{"--colormap", "jet"} << "--colormap must be viridis, cividis or grey";
    // Numbers past what the arithmetic holds.
    QTest::newRow("scale 1e300") << QStringList{"--op", "scale:1e300,1,1"}
                                 << "--op scale:1e300,1,1: a scale factor is at most 1e+06 "
                                    "either way, not 1e+300";
    QTest::newRow("rotate 1e300") << QStringList{"--rotate-x", "1e300"}
                                  << "--rotate-x: an angle is at most 1e+06 degrees";
    QTest::newRow("light 1e300") << QStringList{"--light", "1e300,0,0"}
                                 << "a light's direction is at most 1e+15 either way";
    QTest::newRow("intensity 1e300") << QStringList{"--light", "0,0,-1:1e300,0,0"}
                                     << "a light's intensity is 0 to 100 in each channel";
    QTest::newRow("scales that multiply past 1e21")
        << QStringList{"--no-fit",      "--op", "scale:1e6,1,1", "--op", "scale:1e6,1,1", "--op",
                       "scale:1e6,1,1", "--op", "scale:1e6,1,1"}
        << "the transforms take a vertex to 4.5e+26, beyond the 1e+21 the pipeline's arithmetic "
           "holds";
    QTest::newRow("a trace limit in words")
        << QStringList{"--trace-limit", "lots"} << "--trace-limit must be a whole number of MB";
}

void TestCliFailures::badUsageWritesNothing()
{
    QFETCH(QStringList, arguments);
    QFETCH(QString, message);
    const QString out = m_dir.filePath("usage");
    QStringList all{"render", m_tetras};
    if (!arguments.isEmpty() || message != "--out DIR is required")
        all << "--out" << out;
    const Result r = cli(all + arguments);
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.startsWith("pipestep-cli render: error: ") && r.err.contains(message),
             qPrintable(r.err));
    QVERIFY(!QFileInfo::exists(out));
}

void TestCliFailures::outputFolderCannotBeMade()
{
    // --out below a regular file cannot be created: an I/O failure, exit 1.
    const QString file = scene("a-file", "not a folder");
    const Result r = cli({"render", m_tetras, "--out", file + "/snapshot"});
    QCOMPARE(r.exitCode, 1);
    QVERIFY2(r.err.contains("cannot create the folder"), qPrintable(r.err));
}

void TestCliFailures::failingExportLeavesNoHalfFile()
{
    // image.png cannot be written where a folder of that name stands: the export stops with
    // exit 1 and writes nothing at all, not even a temporary file.
    const QString out = m_dir.filePath("blocked");
    QDir().mkpath(out + "/image.png");
    const Result r = cli({"render", m_tetras, "--out", out});
    QCOMPARE(r.exitCode, 1);
    QVERIFY2(r.err.contains("image.png: cannot write: a folder of that name is in the way"),
             qPrintable(r.err));
    QCOMPARE(QDir(out).entryList(QDir::AllEntries | QDir::Hidden | QDir::NoDotAndDotDot),
             QStringList{"image.png"});
}

void TestCliFailures::aFailedExportKeepsTheEarlierSnapshot()
{
    // An earlier snapshot, then one that fails part way: the folder holds the earlier one,
    // byte for byte, whichever file failed; an export that works replaces it whole.
    const QString out = m_dir.filePath("earlier");
    QCOMPARE(cli({"render", m_tetras, "--out", out, "--until-polygon", "1"}).exitCode, 0);
    QFile mine(out + "/notes.txt");
    QVERIFY(mine.open(QIODevice::WriteOnly));
    mine.write("my own");
    mine.close();
    QFile::setPermissions(out + "/polygons.csv", QFileDevice::ReadOwner); // read-only is fine
    const QMap<QString, QByteArray> before = filesUnder(out);
    for (const QString& inTheWay : QStringList{"depth.npy", "zbuffer.png"}) {
        QVERIFY(QFile::remove(out + "/" + inTheWay));
        QDir().mkpath(out + "/" + inTheWay);
        const Result r = cli({"render", m_tetras, "--out", out});
        QCOMPARE(r.exitCode, 1);
        QDir(out).rmdir(inTheWay);
        QFile file(out + "/" + inTheWay);
        QVERIFY(file.open(QIODevice::WriteOnly));
        file.write(before[inTheWay]);
        file.close();
        QCOMPARE(filesUnder(out), before);
        QCOMPARE(QDir(out).entryList(QDir::Hidden | QDir::AllEntries | QDir::NoDotAndDotDot).size(),
                 before.size());
    }
    // A file that cannot be made whole: the system's reason (here a file size limit; a full
    // disk says "No space left on device" the same way).
    const Result limited = [&] {
        QProcess process;
        process.start("sh", {"-c", "trap '' XFSZ; ulimit -f 8; exec \"$0\" \"$@\"", PIPESTEP_CLI,
                             "render", m_tetras, "--out", out, "--size", "400x300"});
        process.waitForFinished(60000);
        return Result{process.exitCode(), QString::fromUtf8(process.readAllStandardOutput()),
                      QString::fromUtf8(process.readAllStandardError())};
    }();
    QCOMPARE(limited.exitCode, 1);
    QVERIFY2(limited.err.contains(": cannot write: File too large"), qPrintable(limited.err));
    QCOMPARE(filesUnder(out), before);

    const Result r = cli({"render", m_tetras, "--out", out});
    QCOMPARE(r.exitCode, 0);
    const QMap<QString, QByteArray> after = filesUnder(out);
    QCOMPARE(after.keys(), before.keys()); // the same names, notes.txt kept
    QCOMPARE(after["notes.txt"], QByteArray("my own"));
    QVERIFY(after["polygons.csv"] != before["polygons.csv"]); // all four polygons now
    QCOMPARE(json(out + "/manifest.json")["step"].toObject()["until_polygon"], QJsonValue());
}

void TestCliFailures::theFirstErrorOfAHugeFileIsSaidAtOnce()
{
    // Fifty million lines "1" (100 MB): format B, the count 1 and then a polygon of one
    // number, refused at line 2 as it is read, in the memory of the file and a little more (all
    // its lines were kept first: 2.9 GB and 22 s).
    const QString path = m_dir.filePath("fifty-million.txt");
    QFile file(path);
    QVERIFY(file.open(QIODevice::WriteOnly));
    const QByteArray block = QByteArray("1\n").repeated(1 << 20);
    for (int i = 0; i < 48; ++i)
        QCOMPARE(file.write(block), block.size());
    file.close();
    QProcess process;
    const bool limited = !qEnvironmentVariableIsSet("ASAN_OPTIONS"); // it reserves the space
    process.start("sh",
                  {"-c", QString(limited ? "ulimit -v 900000; " : "") + "exec \"$0\" check \"$1\"",
                   PIPESTEP_CLI, path});
    QVERIFY(process.waitForFinished(60000));
    QCOMPARE(process.exitCode(), 2);
    const QString err = QString::fromUtf8(process.readAllStandardError());
    QVERIFY2(err.contains("fifty-million.txt:2: error: expected 3 numbers for each vertex"),
             qPrintable(err));
    QFile::remove(path);
}

void TestCliFailures::aRunLargerThanTheAddressSpaceIsRefused()
{
    // Under ulimit -v 1 GB an 8192 x 8192 window's run (a 547 MB trace, and its pictures) does
    // not fit: refused before it starts, exit 2, nothing written; under the sanitizers the
    // address space is theirs, and the limit is not tried.
    if (qEnvironmentVariableIsSet("ASAN_OPTIONS"))
        return;
    const QString out = m_dir.filePath("too-large-for-ulimit");
    QProcess process;
    process.start("sh", {"-c",
                         "ulimit -v 1000000; exec \"$0\" render \"$1\" --out \"$2\" "
                         "--size 8192x8192",
                         PIPESTEP_CLI, m_tetras, out});
    QVERIFY(process.waitForFinished(120000));
    QCOMPARE(process.exitStatus(), QProcess::NormalExit);
    QCOMPARE(process.exitCode(), 2);
    const QString err = QString::fromUtf8(process.readAllStandardError());
    QVERIFY2(err.contains("allowed (what ulimit -v leaves once the pictures are made)"),
             qPrintable(err));
    QVERIFY(!QFileInfo::exists(out));
}

void TestCliFailures::checkAndRenderAgreeOnATinyTriangle()
{
    // A triangle 1e-150 across has area as one of 1 does: check says nothing of it, render
    // (fitted) draws it. One 1e-300 across is too small for its normal: both refuse it.
    const QString small =
        scene("tiny-150.txt", "0 0 -1\n0 0 0 0 1e-150 0 1e-150 1e-150 0 255 0 0\n");
    Result r = cli({"check", small});
    QCOMPARE(r.exitCode, 0);
    QVERIFY2(!r.out.contains("no area"), qPrintable(r.out));
    const QString out = m_dir.filePath("tiny-150");
    QCOMPARE(cli({"render", small, "--out", out}).exitCode, 0);
    QVERIFY(lines(out + "/polygons.csv")[1].startsWith("0,visible,"));
    const QString tiny =
        scene("tiny-300.txt", "0 0 -1\n0 0 0 0 1e-300 0 1e-300 1e-300 0 255 0 0\n");
    QCOMPARE(cli({"check", tiny}).exitCode, 2);
    r = cli({"render", tiny, "--out", m_dir.filePath("tiny-300")});
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains(":2: error: the polygon is too small to compute with"),
             qPrintable(r.err));
}

void TestCliFailures::anImageThatDrawsNothingAssumesNothing()
{
    // A uniformly grey PNG against the lecture's run: nothing is drawn, so no convention and no
    // fit are taken from it (it was said to follow comp261, its grey matching that
    // convention's background).
    const QString out = m_dir.filePath("grey-reference");
    QCOMPARE(cli({"render", m_tetras, "--out", out}).exitCode, 0);
    QImage grey(600, 600, QImage::Format_RGB32);
    grey.fill(qRgb(128, 128, 128));
    const QString png = m_dir.filePath("grey.png");
    QVERIFY(grey.save(png));
    const Result r = cli({"diff", out, png, "--out", m_dir.filePath("grey-diff"), "--diagnose"});
    QCOMPARE(r.exitCode, 3);
    QVERIFY2(r.out.startsWith("Nothing is drawn: every pixel of your image is (128, 128, 128). "
                              "No convention, fit or mistake is assumed.\n"),
             qPrintable(r.out));
    QVERIFY2(!r.out.contains("convention:"), qPrintable(r.out));
    QVERIFY2(!r.out.contains("best="), qPrintable(r.out)); // nothing ranked
    const QJsonObject summary = json(m_dir.filePath("grey-diff/summary.json"));
    QVERIFY(summary.contains("convention_assumed"));
    QVERIFY(summary["convention_assumed"].isNull());
}

void TestCliFailures::slipsGetTheirOwnMessages()
{
    const QString out = m_dir.filePath("slips-reference");
    QCOMPARE(cli({"render", m_tetras, "--out", out}).exitCode, 0);
    // A GIF named .png: said to be a GIF, not taken for a scene.
    scene("gif-named.png", QByteArray("GIF89a\x58\x02\x58\x02\x00\x00\x00;", 14));
    Result r = cli({"diff", out, m_dir.filePath("gif-named.png"), "--out", m_dir.filePath("x")});
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains("gif-named.png: is not a PNG image but a GIF image: save your image as "
                            "PNG"),
             qPrintable(r.err));
    // An empty --out is a usage error, with no word from Qt.
    r = cli({"render", m_tetras, "--out", ""});
    QCOMPARE(r.exitCode, 2);
    QCOMPARE(r.err, QString("pipestep-cli render: error: --out was given an empty value (see "
                            "pipestep-cli render --help)\n"));
}

QTEST_APPLESS_MAIN(TestCliFailures)
#include "tst_clifailures.moc"
