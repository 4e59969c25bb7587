// pipestep-cli end to end, run as a script would run it: on a machine with no display.
#include "expectedlocale.h"

#include <QDir>
#include <QDirIterator>
#include <QFile>
#include <QImage>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>

namespace {

struct Result {
    int exitCode = -1;
    QString out, err;
};

Result cli(const QStringList& arguments, const QString& workingDirectory = {},
           const QString& locale = {})
{
    QProcess process;
    process.setWorkingDirectory(workingDirectory);
    QProcessEnvironment environment = QProcessEnvironment::systemEnvironment();
    for (const char* name : {"DISPLAY", "WAYLAND_DISPLAY", "QT_QPA_PLATFORM"})
        environment.remove(name);
    if (!locale.isEmpty())
        environment.insert("LC_ALL", locale);
    process.setProcessEnvironment(environment);
    process.start(PIPESTEP_CLI, arguments);
    process.waitForFinished(120000);
    return {process.exitStatus() == QProcess::NormalExit ? process.exitCode() : -1,
            QString::fromUtf8(process.readAllStandardOutput()),
            QString::fromUtf8(process.readAllStandardError())};
}

QJsonObject json(const QString& path)
{
    QFile file(path);
    file.open(QIODevice::ReadOnly);
    return QJsonDocument::fromJson(file.readAll()).object();
}

QList<QByteArray> lines(const QString& path)
{
    QFile file(path);
    file.open(QIODevice::ReadOnly);
    QList<QByteArray> all = file.readAll().split('\n');
    if (!all.isEmpty() && all.last().isEmpty())
        all.removeLast();
    return all;
}

// The shape and values of a .npy file written by the CLI.
QByteArray npyHeader(const QString& path, QByteArray* data = nullptr)
{
    QFile file(path);
    file.open(QIODevice::ReadOnly);
    const QByteArray bytes = file.readAll();
    const int length =
        static_cast<unsigned char>(bytes[8]) | (static_cast<unsigned char>(bytes[9]) << 8);
    if (data)
        *data = bytes.mid(10 + length);
    return bytes.mid(10, length);
}

// Every file under a folder, by its path inside it, with its bytes.
QMap<QString, QByteArray> filesUnder(const QString& folder)
{
    QMap<QString, QByteArray> files;
    QDirIterator it(folder, QDir::Files, QDirIterator::Subdirectories);
    while (it.hasNext()) {
        const QString path = it.next();
        QFile file(path);
        file.open(QIODevice::ReadOnly);
        files.insert(QDir(folder).relativeFilePath(path), file.readAll());
    }
    return files;
}

const QStringList snapshotNames = {"manifest.json", "matrix.json", "vertices.csv", "polygons.csv",
                                   "depth.npy",     "owner.npy",   "image.png",    "zbuffer.png"};

} // namespace

class TestCli : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    void renderWritesEveryFile();
    void renderOptionsAreEchoed();
    void untilPolygonStopsPartWay();
    void twoLightsGiveTwoCosines();
    void smoothShading();
    void aManifestMakesItsSnapshotAgain();
    void aSettingsFileIsCheckedLikeALesson();
    void checkPrintsCountsAndWarnings();
    void checkFailsOnABadFile();
    void bench();
    void explainPrintsTheWorking();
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
    void helpAndVersion();
    void lessonHandout();
    void aWorksheetDrawsCountedPolygonsAlike();
    void noWorksheetPrintsAnAnswer();
    void checkTheLessons();
    void lessonSceneErrorIsNamedLikeTheLesson();
    void aShorterHandoutLeavesNothingOfTheLongerOne();
    void badLessonWritesNothing();
    void aHandoutFollowsNoLinkOutOfItsFolder();
    void hostileLessons();
    void anyLocaleWritesTheSameBytes();

private:
    QString scene(const QString& name, const QByteArray& bytes);
    QTemporaryDir m_dir;
    QString m_tetras;
};

void TestCli::initTestCase()
{
    const QString locale = expectedLocaleProblem();
    QVERIFY2(locale.isEmpty(), qPrintable(locale));
    QVERIFY(m_dir.isValid());
    // The course's tetrahedra, written out here so the test does not need ../shared.
    m_tetras =
        scene("tetras.txt", "0.7 -0.5 -0.509905\r\n"
                            "300.0 20.0 100.0 370.0 200.0 150.0 390.0 110.0 10.0 200 0 0\r\n"
                            "370.0 200.0 150.0 450.0 40.0 50.0 390.0 110.0 10.0 0 200 0\r\n"
                            "450.0 40.0 50.0 300.0 20.0 100.0 390.0 110.0 10.0 0 0 200\r\n"
                            "300.0 20.0 100.0 450.0 40.0 50.0 370.0 200.0 150.0 200 200 0\r\n");
}

QString TestCli::scene(const QString& name, const QByteArray& bytes)
{
    const QString path = m_dir.filePath(name);
    QFile file(path);
    file.open(QIODevice::WriteOnly | QIODevice::Truncate);
    file.write(bytes);
    return path;
}

void TestCli::renderWritesEveryFile()
{
    const QString out = m_dir.filePath("plain");
    const Result r = cli({"render", m_tetras, "--out", out});
    QCOMPARE(r.exitCode, 0);
    QVERIFY2(r.err.isEmpty(), qPrintable(r.err));
    QVERIFY(r.out.contains(QDir(out).absolutePath()));
    for (const QString& name : snapshotNames)
        QVERIFY2(QFile::exists(QDir(out).filePath(name)), qPrintable(name));

    const QJsonObject manifest = json(out + "/manifest.json");
    QCOMPARE(manifest["files"].toArray().size(), snapshotNames.size());
    const QJsonObject counts = manifest["counts"].toObject();
    QCOMPARE(counts["polygons"].toInt(), 4);
    QCOMPARE(counts["visible"].toInt() + counts["culled"].toInt() + counts["degenerate"].toInt() +
                 counts["clipped"].toInt(),
             4);
    const QJsonObject settings = manifest["settings"].toObject();
    QCOMPARE(settings["size"].toArray(), (QJsonArray{600, 600}));
    QCOMPARE(settings["fit"].toBool(), true);
    QCOMPARE(settings["shading"].toString(), QStringLiteral("flat"));
    QCOMPARE(settings["ambient"].toArray(), (QJsonArray{0.5, 0.5, 0.5}));
    QVERIFY(!settings.contains("lights")); // the scene's own
    const QJsonObject inEffect = manifest["lights_in_effect"].toObject();
    QCOMPARE(inEffect["from"].toString(), QStringLiteral("scene"));
    const QJsonObject light = inEffect["lights"].toArray()[0].toObject();
    QCOMPARE(light["direction"].toArray(), (QJsonArray{0.7, -0.5, -0.509905}));
    QCOMPARE(manifest["step"].toObject()["stage"].toString(), QStringLiteral("image"));

    const auto polygons = lines(out + "/polygons.csv");
    QCOMPARE(polygons[0],
             QByteArray("polygon,status,nx,ny,nz,cos,r,g,b,pixels_drawn,pixels_final"));
    QCOMPARE(polygons.size(), 5);
    QCOMPARE(lines(out + "/vertices.csv").size(), 1 + 12);

    QByteArray depth, owner;
    QVERIFY(npyHeader(out + "/depth.npy", &depth)
                .contains("'descr': '<f4', 'fortran_order': "
                          "False, 'shape': (600, 600)"));
    QVERIFY(npyHeader(out + "/owner.npy", &owner).contains("'<i4'"));
    QCOMPARE(depth.size(), 600 * 600 * 4);
    const auto* owners = reinterpret_cast<const int32_t*>(owner.constData());
    int drawn = 0;
    for (int i = 0; i < 600 * 600; ++i) {
        QVERIFY(owners[i] >= -1 && owners[i] < 4);
        drawn += owners[i] >= 0;
    }
    QVERIFY(drawn > 10000);

    const QImage image(out + "/image.png");
    QCOMPARE(image.size(), QSize(600, 600));
    const QImage zbuffer(out + "/zbuffer.png");
    QVERIFY(zbuffer.width() > 600 && zbuffer.height() == 600);
}

void TestCli::renderOptionsAreEchoed()
{
    // translate (1,2,3) then rotate-x 90: combined = Rx(90) * T = rows (1,0,0,1), (0,0,-1,-3),
    // (0,1,0,2), (0,0,0,1), with no fit.
    const QString out = m_dir.filePath("options");
    const Result r =
        cli({"render", m_tetras, "--out", out, "--size", "320x240", "--op", "translate:1,2,3",
             "--op", "rotate-x:90", "--no-fit", "--rotate-y", "0", "--ambient", "0.1,0.2,0.3"});
    QCOMPARE(r.exitCode, 0);
    const QJsonObject matrix = json(out + "/matrix.json");
    const QJsonArray combined = matrix["combined"].toArray();
    auto row = [&](int i) {
        QJsonArray rounded;
        for (const auto v : combined[i].toArray())
            rounded.append(std::round(v.toDouble() * 1e6) / 1e6 + 0.0);
        return rounded;
    };
    QCOMPARE(row(0), (QJsonArray{1, 0, 0, 1}));
    QCOMPARE(row(1), (QJsonArray{0, 0, -1, -3}));
    QCOMPARE(row(2), (QJsonArray{0, 1, 0, 2}));
    QCOMPARE(matrix["operations"].toArray().size(), 2);
    QCOMPARE(matrix["fit"].toObject()["enabled"].toBool(), false);
    const QJsonObject settings = json(out + "/manifest.json")["settings"].toObject();
    QCOMPARE(settings["size"].toArray(), (QJsonArray{320, 240}));
    QCOMPARE(settings["operations"].toArray()[1].toObject()["degrees"].toDouble(), 90.0);
    QCOMPARE(settings["ambient"].toArray(), (QJsonArray{0.1, 0.2, 0.3}));
    QCOMPARE(QImage(out + "/image.png").size(), QSize(320, 240));
}

void TestCli::untilPolygonStopsPartWay()
{
    const QString out = m_dir.filePath("until");
    QCOMPARE(cli({"render", m_tetras, "--out", out, "--until-polygon", "2"}).exitCode, 0);
    QByteArray owner;
    npyHeader(out + "/owner.npy", &owner);
    const auto* owners = reinterpret_cast<const int32_t*>(owner.constData());
    for (int i = 0; i < 600 * 600; ++i)
        QVERIFY(owners[i] < 2);
    const QJsonObject step = json(out + "/manifest.json")["step"].toObject();
    QCOMPARE(step["until_polygon"].toInt(), 2);
    // Polygons 2 and 3 are not shaded nor drawn yet: their status and normal are known (the
    // Cull step is behind), their cosine and colour not.
    const QList<QByteArray> rows = lines(out + "/polygons.csv");
    for (const QByteArray& line : rows.mid(3)) {
        const QList<QByteArray> cells = line.split(',');
        QVERIFY2(!cells[1].isEmpty() && !cells[4].isEmpty(), line.constData());
        for (int c = 5; c <= 8; ++c) // cos, r, g, b
            QVERIFY2(cells[c].isEmpty(), line.constData());
        QVERIFY2(line.endsWith(",0,0"), line.constData());
    }
    const QList<QByteArray> first = rows[1].split(',');
    if (first[1] == "visible")
        QVERIFY(!first[5].isEmpty() && !first[6].isEmpty()); // polygon 0 is shaded
}

void TestCli::twoLightsGiveTwoCosines()
{
    const QString out = m_dir.filePath("lights");
    QCOMPARE(cli({"render", m_tetras, "--out", out, "--light", "0,0,-1:1,0,0", "--light", "1,0,0"})
                 .exitCode,
             0);
    QVERIFY(lines(out + "/polygons.csv")[0].startsWith("polygon,status,nx,ny,nz,cos,cos2,r,g,b"));
    const QJsonObject manifest = json(out + "/manifest.json");
    QCOMPARE(manifest["lights_in_effect"].toObject()["from"].toString(),
             QStringLiteral("settings"));
    const QJsonObject settings = manifest["settings"].toObject();
    QCOMPARE(settings["lights"].toArray()[0].toObject()["direction"].toArray(),
             (QJsonArray{0, 0, -1}));
    QCOMPARE(settings["lights"].toArray()[0].toObject()["intensity"].toArray(),
             (QJsonArray{1, 0, 0}));
}

void TestCli::smoothShading()
{
    for (const char* mode : {"gouraud", "phong"}) {
        const QString out = m_dir.filePath(mode);
        QCOMPARE(cli({"render", m_tetras, "--out", out, "--shading", mode}).exitCode, 0);
        QCOMPARE(json(out + "/manifest.json")["settings"].toObject()["shading"].toString(),
                 QString(mode));
    }
}

void TestCli::aManifestMakesItsSnapshotAgain()
{
    // Every kind of setting away from its default, and a step part way.
    const QString first = m_dir.filePath("settings-first");
    QCOMPARE(cli({"render",
                  m_tetras,
                  "--out",
                  first,
                  "--size",
                  "320x240",
                  "--op",
                  "translate:1,2,3",
                  "--op",
                  "rotate-y:30",
                  "--op",
                  "scale:1.5,1.5,1.5",
                  "--rotate-x",
                  "12.5",
                  "--rotate-y",
                  "-7",
                  "--light",
                  "0,0,-1:1,0.5,0",
                  "--light",
                  "1,-1,-1",
                  "--ambient",
                  "0.1,0.2,0.3",
                  "--shading",
                  "gouraud",
                  "--until-polygon",
                  "3"})
                 .exitCode,
             0);
    const QString again = m_dir.filePath("settings-again");
    const Result r = cli({"render", m_tetras, "--out", again, "--settings",
                          first + "/manifest.json", "--until-polygon", "3"});
    QVERIFY2(r.exitCode == 0, qPrintable(r.err));
    const QMap<QString, QByteArray> before = filesUnder(first), after = filesUnder(again);
    QCOMPARE(after.keys(), before.keys());
    for (const QString& name : before.keys())
        QVERIFY2(after[name] == before[name], qPrintable(name + " differs"));

    // An option given with the file changes only what it names.
    const QString larger = m_dir.filePath("settings-larger");
    QCOMPARE(cli({"render", m_tetras, "--out", larger, "--settings", first + "/manifest.json",
                  "--size", "100x80"})
                 .exitCode,
             0);
    QJsonObject expected = json(first + "/manifest.json")["settings"].toObject();
    expected["size"] = QJsonArray{100, 80};
    QCOMPARE(json(larger + "/manifest.json")["settings"].toObject(), expected);
    QCOMPARE(QImage(larger + "/image.png").size(), QSize(100, 80));

    // A settings object as a lesson writes it: what it leaves out stays at the defaults.
    const QString own = scene("own-settings.json", R"({"fit": false, "shading": "phong"})");
    const QString fromObject = m_dir.filePath("settings-object");
    QCOMPARE(cli({"render", m_tetras, "--out", fromObject, "--settings", own}).exitCode, 0);
    const QJsonObject read = json(fromObject + "/manifest.json")["settings"].toObject();
    QCOMPARE(read["fit"].toBool(true), false);
    QCOMPARE(read["shading"].toString(), QStringLiteral("phong"));
    QCOMPARE(read["size"].toArray(), (QJsonArray{600, 600}));
    QCOMPARE(read["ambient"].toArray(), (QJsonArray{0.5, 0.5, 0.5}));
}

void TestCli::aSettingsFileIsCheckedLikeALesson()
{
    const struct {
        const char* bytes;
        const char* message;
    } files[] = {
        {R"({"size": [0, 5]})", "size: a window is 1 to 16384 pixels a side"},
        {R"({"size": [10.5, 5]})", "size: size must be [width, height], whole numbers"},
        {R"({"operations": [{"operation": "translate", "x": 1, "y": 2, "z": 3},
                             {"operation": "shear", "degrees": 3}]})",
         "operations[2]: an operation must be translate, scale, rotate-x, rotate-y or rotate-z, "
         "not 'shear'"},
        {R"({"lights": [{"direction": [0, 0, 0]}]})", "lights[1]: a light's direction (0, 0, 0) "
                                                      "points nowhere"},
        {R"({"ambient": [2, 0, 0]})", "ambient: ambient light is 0 to 1 in each channel, not 2"},
        {R"({"view": {"rotate_z_degrees": 3}})", "view.rotate_z_degrees: the view has"},
        {R"({"colour": "red"})", "colour: settings has no field 'colour'"},
        {R"([1, 2])", "not a JSON object"},
        {"{\"fit\": tru", "not a JSON object"},
    };
    const QString out = m_dir.filePath("settings-bad");
    for (const auto& file : files) {
        const QString path = scene("bad-settings.json", file.bytes);
        const Result r = cli({"render", m_tetras, "--out", out, "--settings", path});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains(path + ": " + file.message), qPrintable(r.err));
        QVERIFY(!QFileInfo::exists(out));
    }
    const Result missing =
        cli({"render", m_tetras, "--out", out, "--settings", m_dir.filePath("none.json")});
    QCOMPARE(missing.exitCode, 2);
    QVERIFY2(missing.err.contains("none.json"), qPrintable(missing.err));
}

void TestCli::checkPrintsCountsAndWarnings()
{
    const QString car = scene("car.txt", "-1 1 1 \n0 0 0 0 10 0 10 10 0 65 8 0 \n0 0 0 1 1 1 2 2 2 "
                                         "65 8 0 \n");
    const Result r = cli({"check", m_tetras, car});
    QCOMPARE(r.exitCode, 0);
    QVERIFY2(r.out.contains(m_tetras + ": comp261-a, 4 polygons, 1 light, x 300 to 450, y 20 to "
                                       "200, z 10 to 150"),
             qPrintable(r.out));
    QVERIFY(r.out.contains(car + ":1: warning: the light direction has length 1.732"));
    QVERIFY(r.out.contains(car + ":3: warning: polygon 1 has no area"));
}

void TestCli::checkFailsOnABadFile()
{
    const QString bad = scene("bad.txt", "0 0 -1\n0 0 0 0 10 0 10 10 0 255 0\n");
    const Result r = cli({"check", m_tetras, bad});
    QCOMPARE(r.exitCode, 2);
    QVERIFY(r.out.contains(m_tetras)); // the good file is still reported
    QVERIFY2(r.err.contains(bad + ":2: error: expected 3 numbers for each vertex"),
             qPrintable(r.err));
}

void TestCli::explainPrintsTheWorking()
{
    // One triangle (0,0,0), (0,10,0), (10,10,0), colour (200, 100, 50), light (0,0,-1), fit
    // off. n = (0,10,0) x (10,0,0) = (0, 0, -100): visible. n^ . d^ = 1, so light = 0.5 + 1 =
    // 1.5 per channel; 1.5 x 200/255 = 1.1765 clamps to 1, 1.5 x 100/255 = 0.5882,
    // 1.5 x 50/255 = 0.2941. Scanline 4's centre 4.5 crosses the left edge at x = 0 and the
    // right one (v3 - v1) at x = 4.5: centres 0.5 ... 3.5, pixels 0 to 3.
    const QString one = scene("explain.txt", "0 0 -1\n0 0 0 0 10 0 10 10 0 200 100 50\n");
    const Result r = cli({"explain", one, "--no-fit", "--size", "12x12", "--polygon", "0", "--row",
                          "4", "--pixel", "2,5"});
    QCOMPARE(r.exitCode, 0);
    for (const char* line :
         {"Fit is off: F is the identity",
          "y' = 0.0000 \u00d7 0.0000 + 1.0000 \u00d7 10.0000 + 0.0000 \u00d7 0.0000 + 0.0000 = "
          "10.0000\n",
          "n = a \u00d7 b = (a_y b_z - a_z b_y, a_z b_x - a_x b_z, a_x b_y - a_y b_x) = (0.0000, "
          "0.0000, -100.0000)\n",
          "visible: n.z = -100 <= 0\n", "= light: 1.5000, 1.5000, 1.5000\n",
          "O = min(1, \u00b7): 1.0000 (clamped), 0.5882, 0.2941\n",
          "xL = 0.0000, xR = 4.5000: the centres with xL <= x + 0.5 < xR are x = 0 to 3, 4 "
          "pixels\n",
          "1: polygon = 0, z at the centre = 0, z-buffer held = +inf, depth test = written, and "
          "shown\n"})
        QVERIFY2(r.out.contains(QString::fromUtf8(line)), qPrintable(r.out));
    // The pixel before the polygon was drawn: nothing yet.
    const Result before = cli(
        {"explain", one, "--no-fit", "--size", "12x12", "--pixel", "2,5", "--until-polygon", "0"});
    QVERIFY2(before.out.contains("No polygon has covered it up to this step"),
             qPrintable(before.out));
    // A polygon the scene does not have is refused, naming the range.
    const Result bad = cli({"explain", one, "--polygon", "1"});
    QCOMPARE(bad.exitCode, 2);
    QVERIFY2(bad.err.contains("--polygon must be 0 to 0 (the scene has 1 polygons), got '1'"),
             qPrintable(bad.err));
}

void TestCli::bench()
{
    const Result r = cli({"bench", m_tetras, "--frames", "3", "--size", "200x100"});
    QCOMPARE(r.exitCode, 0);
    static const QRegularExpression line(
        R"(^polygons=4 size=200x100 frames=3 median_ms=[0-9.]+ traced_median_ms=[0-9.]+ )"
        R"(mtri_s=[0-9.]+ mpix_s=[0-9.]+ seek_max_ms=[0-9.]+ writes=[0-9]+ trace_mb=[0-9.]+\n$)");
    QVERIFY2(line.match(r.out).hasMatch(), qPrintable(r.out));
    // One triangle over the whole unfitted 60x60 window: a write for each of its 3600 pixels.
    const QString cover = scene("cover-one.txt", "0 0 -1\n-1000000 -1000000 5 0 1000000 5 "
                                                 "1000000 -1000000 5 200 200 200\n");
    const Result one = cli({"bench", cover, "--frames", "1", "--size", "60x60", "--no-fit"});
    QCOMPARE(one.exitCode, 0);
    QVERIFY2(one.out.contains(" writes=3600 "), qPrintable(one.out));
}

void TestCli::badSceneWritesNothing_data()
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

void TestCli::badSceneWritesNothing()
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

void TestCli::badUsageWritesNothing_data()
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

void TestCli::hostileButReadableFiles()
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

void TestCli::specialFilesAreNotRead()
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

void TestCli::aTraceTooLargeIsRefusedUpFront()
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

void TestCli::badUsageWritesNothing()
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

void TestCli::outputFolderCannotBeMade()
{
    // --out below a regular file cannot be created: an I/O failure, exit 1.
    const QString file = scene("a-file", "not a folder");
    const Result r = cli({"render", m_tetras, "--out", file + "/snapshot"});
    QCOMPARE(r.exitCode, 1);
    QVERIFY2(r.err.contains("cannot create the folder"), qPrintable(r.err));
}

void TestCli::failingExportLeavesNoHalfFile()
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

void TestCli::aFailedExportKeepsTheEarlierSnapshot()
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

void TestCli::helpAndVersion()
{
    const Result help = cli({"render", "--help"});
    QCOMPARE(help.exitCode, 0);
    QVERIFY(help.out.contains("--until-polygon"));
    QVERIFY(help.out.contains("rotate-x:DEG"));
    QCOMPARE(cli({}).exitCode, 2);
    QCOMPARE(cli({"paint"}).exitCode, 2);
    QVERIFY(cli({"--version"}).out.startsWith("pipestep-cli "));
}

void TestCli::lessonHandout()
{
    const QString out = m_dir.filePath("handout");
    const Result r = cli({"lesson", PIPESTEP_SOURCE_DIR "/lessons/07-edge-lists", "--out", out});
    QCOMPARE(r.exitCode, 0);
    QVERIFY2(r.out.contains("handout.html, handout.pdf, and 5 step folders"), qPrintable(r.out));
    for (int i = 1; i <= 5; ++i)
        for (const char* name : {"manifest.json", "image.png", "polygons.csv"})
            QVERIFY(QFile::exists(
                QStringLiteral("%1/step-%2/%3").arg(out).arg(i, 2, 10, QChar('0')).arg(name)));
    QFile html(out + "/handout.html");
    QVERIFY(html.open(QIODevice::ReadOnly));
    const QString text = QString::fromUtf8(html.readAll());
    // One file: every image is inside it.
    static const QRegularExpression source(R"(src='([^']*)')");
    int images = 0;
    for (auto it = source.globalMatch(text); it.hasNext(); ++images)
        QVERIFY(it.next().captured(1).startsWith("data:image/png;base64,"));
    QVERIFY(images >= 5);
    QVERIFY(text.contains(">Answers</h2>")); // on a page of its own
    QVERIFY(text.contains("How many pixels does polygon 1 cover on row 4?"));
    QVERIFY(text.contains("<b>Answer: 6</b>"));
    QVERIFY(text.contains("Which pixels a polygon affects"));
    // The PDF: the lesson's title, every picture the HTML has, and pages that add up.
    QFile pdf(out + "/handout.pdf");
    QVERIFY(pdf.open(QIODevice::ReadOnly));
    const QByteArray document = pdf.readAll();
    QVERIFY(document.startsWith("%PDF-"));
    const QString title =
        QStringLiteral("Which pixels a polygon affects: edge lists, half-open spans");
    QByteArray utf16("\xfe\xff");
    for (const QChar c : title)
        utf16 += QByteArray(1, static_cast<char>(c.unicode() >> 8)) +
                 QByteArray(1, static_cast<char>(c.unicode() & 0xff));
    QVERIFY(document.contains("/Title (" + utf16 + ")"));
    QCOMPARE(document.count("/Subtype /Image"), images);
    static const QRegularExpression page(R"(/Type\s*/Page\b)"), count(R"(/Count (\d+))");
    const auto pages = page.globalMatch(QString::fromLatin1(document));
    int pageObjects = 0;
    for (auto it = pages; it.hasNext(); it.next())
        ++pageObjects;
    QVERIFY(pageObjects >= 2); // the answers start a page of their own
    QCOMPARE(count.match(QString::fromLatin1(document)).captured(1).toInt(), pageObjects);
    // The 12 x 10 window's picture is enlarged in whole pixels (20 times: 240 x 200) and shown
    // 240 high, in proportion; the picture and the heatmap the same height, side by side.
    QVERIFY(text.contains("width='288' height='240'>"));
    static const QRegularExpression pair(
        R"(<img src='[^']*' width='\d+' height='(\d+)'>&nbsp;&nbsp;&nbsp;<img src='[^']*' )"
        R"(width='\d+' height='(\d+)'>)");
    const QRegularExpressionMatch sideBySide = pair.match(text);
    QVERIFY(sideBySide.hasMatch());
    QCOMPARE(sideBySide.captured(1), sideBySide.captured(2));

    // A worksheet: the questions without the answers.
    const QString sheet = m_dir.filePath("worksheet");
    QCOMPARE(cli({"lesson", PIPESTEP_SOURCE_DIR "/lessons/07-edge-lists", "--out", sheet,
                  "--no-answers", "--no-pdf"})
                 .exitCode,
             0);
    QFile worksheet(sheet + "/handout.html");
    QVERIFY(worksheet.open(QIODevice::ReadOnly));
    const QString questions = QString::fromUtf8(worksheet.readAll());
    QVERIFY(questions.contains("How many pixels does polygon 1 cover on row 4?"));
    QVERIFY(!questions.contains(">Answers</h2>"));
    QVERIFY(!questions.contains("<b>Answer: "));
}

void TestCli::aWorksheetDrawsCountedPolygonsAlike()
{
    // Lesson 5 asks how many of the cube's triangles are culled. The handout's first picture
    // (the Cull step's wireframe) marks the culled ones blue and dashed; the worksheet's, with
    // the question still to answer, draws every outline alike.
    auto firstPicture = [&](const QString& folder, bool answers) {
        QStringList args = {"lesson", PIPESTEP_SOURCE_DIR "/lessons/05-hidden-polygons", "--out",
                            m_dir.filePath(folder), "--no-pdf"};
        if (!answers)
            args << "--no-answers";
        if (cli(args).exitCode != 0)
            return QImage();
        QFile html(m_dir.filePath(folder) + "/handout.html");
        html.open(QIODevice::ReadOnly);
        static const QRegularExpression source(R"(src='data:image/png;base64,([^']*)')");
        const QRegularExpressionMatch first = source.match(QString::fromUtf8(html.readAll()));
        return QImage::fromData(QByteArray::fromBase64(first.captured(1).toLatin1()), "PNG");
    };
    auto bluePixels = [](const QImage& image) {
        int blue = 0;
        for (int y = 0; y < image.height(); ++y)
            for (int x = 0; x < image.width(); ++x) {
                const QRgb c = image.pixel(x, y);
                blue += qBlue(c) - qRed(c) > 100;
            }
        return blue;
    };
    const QImage handout = firstPicture("cube-handout", true);
    const QImage worksheet = firstPicture("cube-worksheet", false);
    QVERIFY(!handout.isNull() && !worksheet.isNull());
    QVERIFY(bluePixels(handout) > 100);
    QCOMPARE(bluePixels(worksheet), 0);
}

void TestCli::noWorksheetPrintsAnAnswer()
{
    // A worksheet has every step on paper at once: no answer of three significant digits or
    // more (a round 6 or 1 is everywhere) may be printed anywhere in it, in a table, a
    // heading or the narration of another step.
    const QDir folder(PIPESTEP_SOURCE_DIR "/lessons");
    QStringList leaks;
    int answers = 0;
    for (const QString& name : folder.entryList(QDir::Dirs | QDir::NoDotAndDotDot)) {
        const QString out = m_dir.filePath("sheet-" + name);
        QCOMPARE(cli({"lesson", folder.filePath(name), "--out", out, "--no-answers", "--no-pdf"})
                     .exitCode,
                 0);
        QFile html(out + "/handout.html");
        QVERIFY(html.open(QIODevice::ReadOnly));
        QString text = QString::fromUtf8(html.readAll());
        text.remove(QRegularExpression("src='data:[^']*'")).remove(QRegularExpression("<[^>]*>"));
        QList<double> printed;
        static const QRegularExpression number(R"((?<![\w.])-?\d+(?:\.\d+)?)");
        for (auto it = number.globalMatch(text); it.hasNext();)
            printed << it.next().captured(0).toDouble();
        QFile json(folder.filePath(name) + "/lesson.json");
        QVERIFY(json.open(QIODevice::ReadOnly));
        const QJsonArray steps = QJsonDocument::fromJson(json.readAll())["steps"].toArray();
        for (int i = 0; i < steps.size(); ++i) {
            const QJsonValue answer = steps[i]["prompt"]["answer"];
            const QJsonArray values =
                answer.isArray() ? answer.toArray() : QJsonArray{answer.toDouble()};
            for (const QJsonValue& value : values) {
                const double v = value.toDouble();
                // Three significant digits or more: 4.9375, 0.809, 285; not 6, 0.5 or 150.
                QString digits = QString::number(std::abs(v), 'g', 6).remove('.');
                while (digits.startsWith('0'))
                    digits.remove(0, 1);
                while (digits.endsWith('0'))
                    digits.chop(1);
                if (answer.isUndefined() || digits.size() < 3)
                    continue;
                ++answers;
                for (double p : printed)
                    if (std::abs(p - v) <= std::max(5e-4, std::abs(v) * 1e-4))
                        leaks << QString("%1 step %2: %3 printed as %4")
                                     .arg(name)
                                     .arg(i + 1)
                                     .arg(v)
                                     .arg(p);
            }
        }
    }
    QVERIFY(answers > 20);
    leaks.removeDuplicates();
    QVERIFY2(leaks.isEmpty(), qPrintable(leaks.join("\n")));
}

void TestCli::checkTheLessons()
{
    QStringList lessons;
    const QDir folder(PIPESTEP_SOURCE_DIR "/lessons");
    for (const QString& name : folder.entryList(QDir::Dirs | QDir::NoDotAndDotDot))
        lessons << folder.filePath(name);
    const Result r = cli(QStringList{"check"} + lessons);
    QCOMPARE(r.exitCode, 0);
    QCOMPARE(r.out.count(": lesson \""), 9);
}

void TestCli::lessonSceneErrorIsNamedLikeTheLesson()
{
    const QString folder = m_dir.filePath("badscene");
    QDir().mkpath(folder);
    QFile scene(folder + "/scene.txt");
    scene.open(QIODevice::WriteOnly);
    scene.write("0 0 -1\n0 0 0 1 0 0 0 1 0 255 0\n");
    scene.close();
    QFile json(folder + "/lesson.json");
    json.open(QIODevice::WriteOnly);
    json.write("{\"title\": \"t\", \"scene\": \"scene.txt\", \"steps\": [{\"at\": "
               "{\"stage\": \"input\"}, \"text\": \"a\"}]}");
    json.close();
    // Checked from its folder, the lesson is lesson.json and its scene scene.txt.
    const Result here = cli({"check", "lesson.json"}, folder);
    QCOMPARE(here.exitCode, 2);
    QVERIFY2(here.err.startsWith("scene.txt:2: error: "), qPrintable(here.err));
    const Result above = cli({"check", "badscene"}, m_dir.path());
    QVERIFY2(above.err.startsWith("badscene/scene.txt:2: error: "), qPrintable(above.err));
}

void TestCli::aShorterHandoutLeavesNothingOfTheLongerOne()
{
    const QString out = m_dir.filePath("handout-twice");
    QCOMPARE(
        cli({"lesson", PIPESTEP_SOURCE_DIR "/lessons/09-whole-pipeline", "--out", out}).exitCode,
        0);
    QVERIFY(QFileInfo::exists(out + "/step-10/manifest.json"));
    QVERIFY(QFileInfo::exists(out + "/handout.pdf"));
    QFile mine(out + "/step-08/notes.txt"); // something of the user's own
    QVERIFY(mine.open(QIODevice::WriteOnly));
    mine.close();

    // Lesson 7 has 5 steps: steps 6 to 10 of lesson 9 go, and its PDF, --no-pdf asked.
    const Result r =
        cli({"lesson", PIPESTEP_SOURCE_DIR "/lessons/07-edge-lists", "--out", out, "--no-pdf"});
    QCOMPARE(r.exitCode, 0);
    QVERIFY2(r.out.contains("removed handout.pdf, step-06, step-07, step-09, step-10 of an "
                            "earlier run; kept step-08, which holds other files"),
             qPrintable(r.out));
    QStringList expected = {"handout.html", "step-01", "step-02", "step-03",
                            "step-04",      "step-05", "step-08"};
    QCOMPARE(QDir(out).entryList(QDir::AllEntries | QDir::NoDotAndDotDot, QDir::Name), expected);
    QCOMPARE(QDir(out + "/step-08").entryList(QDir::Files), QStringList{"notes.txt"});
    QVERIFY(json(out + "/step-05/manifest.json")["scene"].toObject()["path"].toString().endsWith(
        "pair.txt")); // lesson 7's, not lesson 9's
}

void TestCli::hostileLessons()
{
    auto lesson = [&](const QString& name, const QByteArray& json) {
        const QString folder = m_dir.filePath(name);
        QDir().mkpath(folder);
        QFile::copy(m_tetras, folder + "/tetras.txt");
        QFile file(folder + "/lesson.json");
        file.open(QIODevice::WriteOnly | QIODevice::Truncate);
        file.write(json);
        return folder;
    };
    // Fifty thousand steps are checked in linear time (it took minutes when each field's line
    // was counted from the top).
    QByteArray steps;
    for (int i = 0; i < 50000; ++i)
        steps += QByteArray(i ? ",\n" : "") + R"({"at": {"stage": "cull"}, "text": "a"})";
    Result r = cli({"check", lesson("many-steps", R"({"title": "t", "scene": "tetras.txt",
"steps": [)" + steps + "]}")});
    QCOMPARE(r.exitCode, 0);
    QVERIFY2(r.out.contains("50000 steps"), qPrintable(r.out));

    // Twenty steps, each with a large window of its own: one trace at a time, so the check
    // fits in far less memory than twenty would take (each about 100 MB).
    steps.clear();
    for (int i = 0; i < 20; ++i)
        steps += QByteArray(i ? ",\n" : "") + R"({"at": {"stage": "image"}, "text": "a",
"settings": {"size": [)" +
                 QByteArray::number(2048 - i) + ", 2048]}}";
    const QString large = lesson("large-steps", R"({"title": "t", "scene": "tetras.txt",
"steps": [)" + steps + "]}");
    if (qEnvironmentVariableIsSet("ASAN_OPTIONS")) {
        r = cli({"check", large}); // AddressSanitizer needs the address space a limit takes
    } else {
        QProcess process;
        process.start("sh",
                      {"-c", "ulimit -v 1200000; exec \"$0\" check \"$1\"", PIPESTEP_CLI, large});
        process.waitForFinished(120000);
        r = {process.exitCode(), QString::fromUtf8(process.readAllStandardOutput()),
             QString::fromUtf8(process.readAllStandardError())};
    }
    QVERIFY2(r.exitCode == 0, qPrintable(r.err));

    // An answer of a million numbers is refused in a sentence, not echoed.
    QByteArray numbers = "0";
    for (int i = 1; i < 1000000; ++i)
        numbers += ", 0";
    r = cli({"check", lesson("long-answer", R"({"title": "t", "scene": "tetras.txt", "steps": [
{"at": {"stage": "cull"}, "text": "a", "prompt": {"question": "q",
 "quantity": {"name": "count", "status": "culled"}, "answer": [)" +
                                                numbers + "]}}]}")});
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.size() < 300 && r.err.contains("a list of at most 16 numbers"),
             qPrintable(r.err));

    // Settings past what the arithmetic holds, at their line.
    r = cli({"check", lesson("far-settings", R"({"title": "t", "scene": "tetras.txt",
"settings": {"operations": [{"operation": "scale", "x": 1e300, "y": 1, "z": 1}]},
"steps": [{"at": {"stage": "cull"}, "text": "a"}]})")});
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains(
                 "lesson.json:2: error: operations[1]: a scale factor is at most 1e+06 either "
                 "way, not 1e+300"),
             qPrintable(r.err));
    r = cli({"check", lesson("far-light", R"({"title": "t", "scene": "tetras.txt",
"steps": [{"at": {"stage": "cull"}, "text": "a",
 "settings": {"lights": [{"direction": [0, 0, -1], "intensity": [1e300, 1, 1]}]}}]})")});
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains("lesson.json:3: error: lights[1]: a light's intensity is 0 to 100"),
             qPrintable(r.err));
}

void TestCli::aHandoutFollowsNoLinkOutOfItsFolder()
{
    // Two folders of someone's, each holding files with a snapshot's names, linked into the
    // handout's folder as step-02 and step-99: neither loses a file.
    const QString victim = m_dir.filePath("victim"), other = m_dir.filePath("victim-too");
    QCOMPARE(cli({"render", m_tetras, "--out", victim}).exitCode, 0);
    QCOMPARE(cli({"render", m_tetras, "--out", other}).exitCode, 0);
    const QMap<QString, QByteArray> victimFiles = filesUnder(victim),
                                    otherFiles = filesUnder(other);
    const QString out = m_dir.filePath("linked-handout");
    QDir().mkpath(out);
    QVERIFY(QFile::link(other, out + "/step-02"));
    QVERIFY(QFile::link(victim, out + "/step-99"));
    const QString lesson = PIPESTEP_SOURCE_DIR "/lessons/07-edge-lists";
    Result r = cli({"lesson", lesson, "--out", out, "--no-pdf"});
    QCOMPARE(r.exitCode, 1);
    QVERIFY2(r.err.contains("step-02: cannot write: it is a link"), qPrintable(r.err));
    QCOMPARE(QDir(out).entryList(QDir::AllEntries | QDir::Hidden | QDir::NoDotAndDotDot),
             (QStringList{"step-02", "step-99"})); // nothing written
    QVERIFY(QFile::remove(out + "/step-02"));
    r = cli({"lesson", lesson, "--out", out, "--no-pdf"});
    QCOMPARE(r.exitCode, 0);
    QVERIFY2(r.out.contains("kept step-99"), qPrintable(r.out));
    QVERIFY(QFileInfo(out + "/step-99").isSymLink());
    QCOMPARE(filesUnder(victim), victimFiles);
    QCOMPARE(filesUnder(other), otherFiles);
}

void TestCli::badLessonWritesNothing()
{
    const QString folder = m_dir.filePath("badlesson");
    QDir().mkpath(folder);
    QFile::copy(m_tetras, folder + "/tetras.txt");
    QFile json(folder + "/lesson.json");
    json.open(QIODevice::WriteOnly);
    json.write("{\"title\": \"t\", \"scene\": \"tetras.txt\", \"steps\": [\n"
               "{\"at\": {\"stage\": \"cull\"}, \"text\": \"a\", \"prompt\": {\"question\": "
               "\"q\", \"quantity\": {\"name\": \"count\", \"status\": \"culled\"}, "
               "\"answer\": 99}}]}");
    json.close();
    const QString out = m_dir.filePath("badlesson-out");
    const Result r = cli({"lesson", folder, "--out", out});
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.startsWith(folder + "/lesson.json:2: error: step 1: the prompt's answer 99 is "
                                       "not the run's"),
             qPrintable(r.err));
    QVERIFY(!QFileInfo::exists(out));
    QCOMPARE(cli({"check", folder}).exitCode, 2);
}

void TestCli::anyLocaleWritesTheSameBytes()
{
    // A student in Germany, France or Brazil has a comma for the decimal point; the files,
    // the messages and the handout are the lecture's, with '.', byte for byte.
    if (QProcess::execute("sh", {"-c", "locale -a | grep -qi '^de_DE.utf-\\?8$'"}) != 0)
        QFAIL("the de_DE.UTF-8 locale is not generated here: ./build.sh test generates it");
    const QStringList render = {"render",
                                m_tetras,
                                "--op",
                                "scale:1.5,0.25,1",
                                "--rotate-y",
                                "12.5",
                                "--light",
                                "0.3,-0.2,-1:0.6,0.7,0.8",
                                "--ambient",
                                "0.25,0.5,0.125",
                                "--until-polygon",
                                "3"};
    const QString lesson = QStringLiteral(PIPESTEP_SOURCE_DIR "/lessons/06-lambert-shading");
    QMap<QString, QByteArray> written[2];
    QString said[2];
    const QString locales[2] = {"C", "de_DE.UTF-8"};
    for (int i = 0; i < 2; ++i) {
        const QString out = m_dir.filePath("locale-" + locales[i]);
        const Result r = cli(render + QStringList{"--out", out + "/render"}, {}, locales[i]);
        QCOMPARE(r.exitCode, 0);
        const Result h =
            cli({"lesson", lesson, "--out", out + "/handout", "--no-pdf"}, {}, locales[i]);
        QCOMPARE(h.exitCode, 0);
        const Result c = cli({"check", m_tetras, lesson}, {}, locales[i]);
        const Result bad = cli({"render", m_tetras, "--out", out + "/bad", "--ambient", "0.5,2,0"},
                               {}, locales[i]);
        said[i] = c.out + c.err + bad.err;
        written[i] = filesUnder(out);
    }
    QVERIFY(written[0].size() > 20);
    QCOMPARE(written[1].keys(), written[0].keys());
    for (const QString& name : written[0].keys())
        QVERIFY2(written[1][name] == written[0][name], qPrintable(name + " differs"));
    QCOMPARE(said[1].replace("locale-de_DE.UTF-8", "locale-C"), said[0]);
    // And the numbers in them are whole: 1.5 is not cut to 1.
    QVERIFY(written[0]["render/matrix.json"].contains("[1.5, 0, 0, 0]"));
    QVERIFY(written[0]["render/manifest.json"].contains("[0.25, 0.5, 0.125]"));
}

QTEST_APPLESS_MAIN(TestCli)
#include "tst_cli.moc"
