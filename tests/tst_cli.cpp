// SPDX-License-Identifier: MIT
// pipestep-cli end to end, run as a script would run it: on a machine with no display. Render,
// check, explain and bench; help; the same bytes in any locale.
#include "clitest.h"

#include <QDir>
#include <QFile>
#include <QImage>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>

using namespace clitest;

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
    void aMistakeOnPurposeIsNamedInTheSnapshot();
    void theComp261ConventionWritesItsEdgeLists();
    void checkPrintsCountsAndWarnings();
    void checkFailsOnABadFile();
    void explainPrintsTheWorking();
    void bench();
    void helpAndVersion();
    void anyLocaleWritesTheSameBytes();

private:
    QString scene(const QString& name, const QByteArray& bytes)
    {
        return writeFile(m_dir, name, bytes);
    }
    QTemporaryDir m_dir;
    QString m_tetras;
};

void TestCli::initTestCase()
{
    const QString problem = prepareCliTests(m_dir);
    QVERIFY2(problem.isEmpty(), qPrintable(problem));
    m_tetras = writeTetras(m_dir);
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
    // Levels as the course's sliders give them, N/255: the manifest has N / 255 itself.
    const QString sliders = m_dir.filePath("sliders");
    QCOMPARE(cli({"render", m_tetras, "--out", sliders, "--ambient", "128/255,64/255,0.25",
                  "--light", "0,0,-1:100/255, 255/255,1"})
                 .exitCode,
             0);
    const QJsonObject read = json(sliders + "/manifest.json")["settings"].toObject();
    QCOMPARE(read["ambient"].toArray(), (QJsonArray{128.0 / 255.0, 64.0 / 255.0, 0.25}));
    QCOMPARE(read["lights"].toArray()[0].toObject()["intensity"].toArray(),
             (QJsonArray{100.0 / 255.0, 1.0, 1.0}));
    // --convention comp261 brings the course GUI's ambient, 128/255, unless --ambient is given.
    const QString course = m_dir.filePath("course-ambient");
    QCOMPARE(cli({"render", m_tetras, "--out", course, "--convention", "comp261"}).exitCode, 0);
    QCOMPARE(json(course + "/manifest.json")["settings"].toObject()["ambient"].toArray(),
             (QJsonArray{128.0 / 255.0, 128.0 / 255.0, 128.0 / 255.0}));
    const QString given = m_dir.filePath("given-ambient");
    QCOMPARE(cli({"render", m_tetras, "--out", given, "--convention", "comp261", "--ambient",
                  "0.5,0.5,0.5"})
                 .exitCode,
             0);
    QCOMPARE(json(given + "/manifest.json")["settings"].toObject()["ambient"].toArray(),
             (QJsonArray{0.5, 0.5, 0.5}));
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
    // Each refused with the line of the field that is wrong.
    const struct {
        const char* bytes;
        const char* message;
    } files[] = {
        {R"({"size": [0, 5]})", "1: size: a window is 1 to 16384 pixels a side"},
        {R"({"size": [10.5, 5]})", "1: size: size must be [width, height], whole numbers"},
        {R"({"operations": [{"operation": "translate", "x": 1, "y": 2, "z": 3},
                             {"operation": "shear", "degrees": 3}]})",
         "2: operations[2]: an operation must be translate, scale, rotate-x, rotate-y or "
         "rotate-z, not 'shear'"},
        {"{\n\"fit\": true,\n\"lights\": [{\"direction\": [0, 0, 0]}]}",
         "3: lights[1]: a light's direction (0, 0, 0) points nowhere"},
        {R"({"ambient": [2, 0, 0]})", "1: ambient: ambient light is 0 to 1 in each channel, not 2"},
        {R"({"view": {"rotate_z_degrees": 3}})", "1: view.rotate_z_degrees: the view has"},
        {"{\n\n\"colour\": \"red\"}", "3: colour: settings has no field 'colour'"},
        {R"({"mistakes": ["cull-sine"]})",
         "1: mistakes: 'cull-sine' is not a mistake PipeStep makes on purpose (it makes "
         "rounded-spans, truncated-spans, slide-nz, cull-sign, no-cull, light-not-rotated, "
         "light-translated, "
         "light-not-normalised, normal-not-normalised, clamp-before-reflectance, depth-reversed, "
         "depth-starts-at-zero, last-row-drawn, y-up, light-reversed, normal-reversed, "
         "channels-reversed, no-clamp, ambient-twice, flat-depth, last-column-drawn)"},
        {R"({"mistakes": "rounded-spans"})", "1: mistakes: mistakes must be a list of names"},
        {R"([1, 2])", "1: not a JSON object of settings"},
        {"{\"fit\": tru", "1: not valid JSON: not a JSON value"},
        {"{\"fit\": true,\n \"fit\": false}",
         "2: \"fit\" is given twice in one object, on lines 1 and 2: which is meant?"},
    };
    const QString out = m_dir.filePath("settings-bad");
    for (const auto& file : files) {
        const QString path = scene("bad-settings.json", file.bytes);
        const Result r = cli({"render", m_tetras, "--out", out, "--settings", path});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains(path + ":" + file.message), qPrintable(r.err));
        QVERIFY(!QFileInfo::exists(out));
    }
    const Result missing =
        cli({"render", m_tetras, "--out", out, "--settings", m_dir.filePath("none.json")});
    QCOMPARE(missing.exitCode, 2);
    QVERIFY2(missing.err.contains("none.json"), qPrintable(missing.err));
}

void TestCli::aMistakeOnPurposeIsNamedInTheSnapshot()
{
    // --mistake turns one on; the manifest names it, and reading the manifest back as settings
    // gives the same run. A name it does not know is refused with the list.
    const QString out = m_dir.filePath("mistaken");
    const Result r = cli(
        {"render", m_tetras, "--out", out, "--mistake", "rounded-spans", "--mistake", "slide-nz"});
    QCOMPARE(r.exitCode, 0);
    QFile manifest(out + "/manifest.json");
    QVERIFY(manifest.open(QIODevice::ReadOnly));
    const QJsonObject settings = QJsonDocument::fromJson(manifest.readAll())["settings"].toObject();
    QCOMPARE(settings["mistakes"].toArray(), (QJsonArray{"rounded-spans", "slide-nz"}));
    const QString again = m_dir.filePath("mistaken-again");
    QCOMPARE(
        cli({"render", m_tetras, "--out", again, "--settings", out + "/manifest.json"}).exitCode,
        0);
    QFile image(out + "/image.png"), imageAgain(again + "/image.png");
    QVERIFY(image.open(QIODevice::ReadOnly) && imageAgain.open(QIODevice::ReadOnly));
    QCOMPARE(image.readAll(), imageAgain.readAll());
    const Result bad = cli({"render", m_tetras, "--out", m_dir.filePath("x"), "--mistake", "oops"});
    QCOMPARE(bad.exitCode, 2);
    QVERIFY2(bad.err.contains("--mistake oops: not a mistake PipeStep makes on purpose (it makes "
                              "rounded-spans, truncated-spans, slide-nz, cull-sign, no-cull, "
                              "light-not-rotated, light-translated"),
             qPrintable(bad.err));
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

void TestCli::theComp261ConventionWritesItsEdgeLists()
{
    // The course's nice triangle (0, 0) (0, 10) (10, 0): its right edge is x = 10 - y.
    const QString scene = writeFile(m_dir, "nice.txt", "0 0 -1\n0 0 0 0 10 0 10 0 0 200 100 50\n");
    const QString comp261 = m_dir.filePath("comp261");
    QCOMPARE(cli({"render", scene, "--out", comp261, "--no-fit", "--size", "20x20", "--convention",
                  "comp261"})
                 .exitCode,
             0);
    // Sampled at whole y: rows 0 to 10, row 5 from 0 to 5, row 10 the vertex alone.
    const QList<QByteArray> rows = lines(comp261 + "/edges.csv");
    QCOMPARE(rows.size(), 12);
    QCOMPARE(rows[0], QByteArray("polygon,y,xL,zL,xR,zR"));
    QCOMPARE(rows[1], QByteArray("0,0,0,0,10,0"));
    QCOMPARE(rows[6], QByteArray("0,5,0,0,5,0"));
    QCOMPARE(rows[11], QByteArray("0,10,0,0,0,0"));
    QCOMPARE(json(comp261 + "/manifest.json")["settings"].toObject()["convention"].toString(),
             QString("comp261"));
    // At pixel centres: rows 0 to 9, row 5 at y = 5.5, from 0 to 4.5.
    const QString centres = m_dir.filePath("centres");
    QCOMPARE(cli({"render", scene, "--out", centres, "--no-fit", "--size", "20x20"}).exitCode, 0);
    const QList<QByteArray> centreRows = lines(centres + "/edges.csv");
    QCOMPARE(centreRows.size(), 11);
    QCOMPARE(centreRows[6], QByteArray("0,5,0,0,4.5,0"));
    QVERIFY(!json(centres + "/manifest.json")["settings"].toObject().contains("convention"));
    // Before the polygon is drawn there are no rows yet.
    const QString early = m_dir.filePath("early");
    QCOMPARE(cli({"render", scene, "--out", early, "--no-fit", "--size", "20x20", "--until-polygon",
                  "0"})
                 .exitCode,
             0);
    QCOMPARE(lines(early + "/edges.csv").size(), 1);
    const Result bad = cli({"render", scene, "--out", m_dir.filePath("x"), "--convention", "gpu"});
    QCOMPARE(bad.exitCode, 2);
    QVERIFY(bad.err.contains("--convention must be pixel-centres or comp261, got 'gpu'"));
}

QTEST_APPLESS_MAIN(TestCli)
#include "tst_cli.moc"
