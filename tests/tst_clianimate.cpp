// SPDX-License-Identifier: MIT
// pipestep-cli animate end to end: the GIF decoded as any program plays it, against the stills
// render writes; its limits, its bad input and a disk that fills up.
#include "clitest.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QImage>
#include <QImageReader>
#include <QJsonArray>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

using namespace clitest;

namespace {
std::vector<QImage> framesOf(const QString& gif)
{
    QImageReader reader(gif, "gif");
    std::vector<QImage> frames;
    for (int k = 0; k < reader.imageCount(); ++k)
        frames.push_back(reader.read().convertToFormat(QImage::Format_RGB32));
    return frames;
}

QImage picture(const QImage& frame, QSize size)
{
    return frame.copy(QRect(QPoint(0, 0), size));
}

QImage png(const QString& path)
{
    return QImage(path).convertToFormat(QImage::Format_RGB32);
}
} // namespace

class TestCliAnimate : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    void theWholeRunPolygonByPolygon();
    void framesAsPngsReplaceTheEarlierOnes();
    void aTurntableFrameIsARenderAtItsAngle();
    void tooManyFramesAreRefused();
    void badOptionsAreRefused();
    void aFullDiskLeavesTheEarlierFile();
    void aLessonsAnimations();

private:
    QTemporaryDir m_dir;
    QString m_tetras;
    int m_visible = 0;
};

void TestCliAnimate::initTestCase()
{
    const QString problem = prepareCliTests(m_dir);
    QVERIFY2(problem.isEmpty(), qPrintable(problem));
    m_tetras = writeTetras(m_dir);
    // How many of the tetrahedra's faces are drawn, as render's polygons.csv says.
    const QString snapshot = m_dir.filePath("still");
    QCOMPARE(cli({"render", m_tetras, "--out", snapshot}).exitCode, 0);
    for (const QByteArray& row : lines(snapshot + "/polygons.csv"))
        m_visible += row.split(',').value(1) == "visible";
    QVERIFY(m_visible > 0 && m_visible < 4);
}

void TestCliAnimate::theWholeRunPolygonByPolygon()
{
    const QString snapshot = m_dir.filePath("still");
    const int visible = m_visible;
    const QString gif = m_dir.filePath("run.gif");
    const Result r = cli({"animate", m_tetras, "--out", gif});
    QCOMPARE(r.exitCode, 0);
    // Input, transform, fit, cull, each visible polygon drawn, the image.
    const int count = 4 + visible + 1;
    QVERIFY2(r.out.contains(QStringLiteral(": %1 frames of 600x").arg(count)), qPrintable(r.out));
    QVERIFY2(r.out.contains("every frame in its exact colours"), qPrintable(r.out));
    QVERIFY2(r.out.contains(QStringLiteral("(%1 bytes)").arg(QFileInfo(gif).size())),
             qPrintable(r.out));
    const std::vector<QImage> frames = framesOf(gif);
    QCOMPARE(static_cast<int>(frames.size()), count);
    // The input step: nothing drawn yet, the lecture's background grey (0.5 -> 128).
    const QImage first = picture(frames.front(), QSize(600, 600));
    for (int y = 0; y < 600; y += 5)
        for (int x = 0; x < 600; x += 5)
            QCOMPARE(first.pixel(x, y), qRgb(128, 128, 128));
    // The end: image.png, pixel for pixel, and the caption below it.
    QCOMPARE(picture(frames.back(), QSize(600, 600)), png(snapshot + "/image.png"));
    QVERIFY(frames.back().height() > 600);
}

void TestCliAnimate::framesAsPngsReplaceTheEarlierOnes()
{
    const QString folder = m_dir.filePath("frames");
    const QString gif = m_dir.filePath("frames.gif");
    QCOMPARE(cli({"animate", m_tetras, "--out", gif, "--frames", folder, "--by", "stage"}).exitCode,
             0);
    const std::vector<QImage> frames = framesOf(gif);
    const QStringList written = QDir(folder).entryList({"frame-*.png"}, QDir::Files, QDir::Name);
    QCOMPARE(written.size(), static_cast<qsizetype>(frames.size()));
    QCOMPARE(written.first(), QString("frame-0001.png"));
    // The same frames as the GIF's, a flat run's being exact.
    QCOMPARE(png(folder + "/frame-0001.png"), frames.front());
    QCOMPARE(png(folder + "/" + written.last()), frames.back());
    const QJsonObject manifest = json(folder + "/frames.json");
    QCOMPARE(manifest["frames"].toArray().size(), static_cast<qsizetype>(frames.size()));
    QCOMPARE(manifest["centiseconds"].toArray().size(), static_cast<qsizetype>(frames.size()));
    QCOMPARE(manifest["frames"].toArray().last().toString(), written.last());
    QCOMPARE(manifest["centiseconds"].toArray().first().toInt(), 10);      // 10 a second
    QCOMPARE(manifest["centiseconds"].toArray().last().toInt(), 10 + 200); // and 2 s held

    // A shorter animation there, of the heatmap: its frames and none of the earlier ones, a
    // file of the user's kept; its last frame's heatmap is zbuffer.png's at that step.
    QFile mine(folder + "/notes.txt");
    QVERIFY(mine.open(QIODevice::WriteOnly));
    mine.close();
    QCOMPARE(cli({"animate", m_tetras, "--frames", folder, "--to", "z-buffer:0", "--view", "depth"})
                 .exitCode,
             0);
    QCOMPARE(QDir(folder).entryList({"frame-*.png"}, QDir::Files, QDir::Name),
             (QStringList{"frame-0001.png", "frame-0002.png", "frame-0003.png", "frame-0004.png",
                          "frame-0005.png"}));
    QVERIFY(QFile::exists(folder + "/notes.txt"));

    // Frames into a snapshot's folder: the snapshot stays whole beside them, and frames
    // written there again replace only the frames.
    const QString snapshot = m_dir.filePath("snapshot-and-frames");
    QCOMPARE(cli({"render", m_tetras, "--out", snapshot}).exitCode, 0);
    const QMap<QString, QByteArray> before = filesUnder(snapshot);
    QCOMPARE(cli({"animate", m_tetras, "--frames", snapshot, "--to", "cull"}).exitCode, 0);
    QCOMPARE(cli({"animate", m_tetras, "--frames", snapshot, "--to", "fit"}).exitCode, 0);
    QMap<QString, QByteArray> after = filesUnder(snapshot);
    for (const QString& name : before.keys())
        QCOMPARE(after.take(name), before[name]);
    QCOMPARE(after.keys(),
             (QStringList{"frame-0001.png", "frame-0002.png", "frame-0003.png", "frames.json"}));

    const QString still = m_dir.filePath("first-drawn");
    QCOMPARE(cli({"render", m_tetras, "--out", still, "--until-polygon", "1"}).exitCode, 0);
    const QImage heatmap = png(folder + "/frame-0005.png");
    const QImage expected = png(still + "/zbuffer.png").copy(0, 0, 600, 600);
    // Polygon 0 is outlined at its step; away from it, every pixel is zbuffer.png's.
    int same = 0;
    for (int y = 0; y < 600; y += 3)
        for (int x = 0; x < 600; x += 3)
            same += heatmap.pixel(x, y) == expected.pixel(x, y);
    QVERIFY2(same > 200 * 200 * 95 / 100, qPrintable(QString::number(same)));
}

void TestCliAnimate::aTurntableFrameIsARenderAtItsAngle()
{
    const QString gif = m_dir.filePath("turn.gif");
    const Result r = cli({"animate", m_tetras, "--out", gif, "--turntable", "0:90:4"});
    QCOMPARE(r.exitCode, 0);
    const std::vector<QImage> frames = framesOf(gif);
    QCOMPARE(frames.size(), size_t(4));
    for (int k = 0; k < 4; ++k) {
        const QString still = m_dir.filePath(QStringLiteral("yaw%1").arg(30 * k));
        QCOMPARE(cli({"render", m_tetras, "--out", still, "--rotate-y", QString::number(30 * k)})
                     .exitCode,
                 0);
        QCOMPARE(picture(frames[k], QSize(600, 600)), png(still + "/image.png"));
    }
}

void TestCliAnimate::tooManyFramesAreRefused()
{
    const QString monkey = QStringLiteral(PIPESTEP_COURSE_SCENES) + "/comp261-a-monkey.txt";
    QVERIFY2(QFile::exists(monkey), qPrintable(monkey));
    const QString gif = m_dir.filePath("many.gif");
    const Result r = cli({"animate", monkey, "--out", gif, "--by", "scanline"});
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains("make more than 5000 frames") && r.err.contains("--by polygon"),
             qPrintable(r.err));
    QVERIFY(!QFile::exists(gif));
}

void TestCliAnimate::badOptionsAreRefused()
{
    const QString gif = m_dir.filePath("bad.gif");
    const QList<QPair<QStringList, QString>> cases = {
        {{"--by", "row"}, "--by must be stage, polygon or scanline, not 'row'"},
        {{"--view", "wire"}, "--view must be image, depth, scene or all"},
        {{"--fps", "0"}, "frame rate must be 1 to 50"},
        {{"--fps", "ten"}, "--fps is a whole number"},
        {{"--hold-last", "-1"}, "held 0 to 60 seconds"},
        {{"--from", "shade:9"}, "--from: 'shade:9': the scene has polygons 0 to 3"},
        {{"--to", "z-buffer"}, "--to: 'z-buffer': the z-buffer stage is per polygon"},
        {{"--from", "image", "--to", "cull"}, "it must go forwards"},
        {{"--turntable", "0:360"}, "--turntable is FROM:TO:FRAMES"},
        {{"--turntable", "0:360:0"}, "a turntable has 1 to 5000 frames"},
        {{"--turntable", "0:90:4", "--by", "stage"}, "--turntable shows each angle's finished"},
        {{"--out", m_dir.filePath("slide.png")}, "the animation is a GIF, FILE.gif"},
        {{"--size", "3000x3000", "--view", "all"},
         "a frame of the 3000 x 3000 window three times over is more than a slide shows"},
    };
    for (const auto& [options, message] : cases) {
        const Result r = cli(QStringList{"animate", m_tetras, "--out", gif} + options);
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains(message), qPrintable(options.join(' ') + ": " + r.err));
    }
    QVERIFY(!QFile::exists(gif));
    QCOMPARE(cli({"animate", m_tetras}).exitCode, 2);
    const Result help = cli({"animate", "--help"});
    QCOMPARE(help.exitCode, 0);
    QVERIFY2(help.out.startsWith("Usage: pipestep-cli animate [options] SCENE\n"),
             qPrintable(help.out.left(80)));
    const Result folder = cli({"animate", m_tetras, "--out", m_dir.path()});
    QCOMPARE(folder.exitCode, 2);
    QVERIFY(folder.err.contains("is a folder"));
}

void TestCliAnimate::aFullDiskLeavesTheEarlierFile()
{
    const QString folder = m_dir.filePath("full");
    const QString gif = folder + "/slide.gif";
    QCOMPARE(cli({"animate", m_tetras, "--out", gif, "--to", "cull"}).exitCode, 0);
    QFile earlier(gif);
    QVERIFY(earlier.open(QIODevice::ReadOnly));
    const QByteArray before = earlier.readAll();
    earlier.close();
    // The whole run's GIF does not fit in 8 blocks of 512 bytes: the system's reason, as a
    // full disk gives it, and the earlier file as it was, with nothing beside it.
    QProcess process;
    process.start("sh", {"-c", "trap '' XFSZ; ulimit -f 8; exec \"$0\" \"$@\"", PIPESTEP_CLI,
                         "animate", m_tetras, "--out", gif, "--view", "all"});
    QVERIFY(process.waitForFinished(60000));
    QCOMPARE(process.exitCode(), 1);
    const QString err = QString::fromUtf8(process.readAllStandardError());
    QVERIFY2(err.contains("slide.gif: cannot write: File too large"), qPrintable(err));
    QCOMPARE(filesUnder(folder).keys(), QStringList{"slide.gif"});
    QCOMPARE(filesUnder(folder)["slide.gif"], before);
    QCOMPARE(QDir(folder).entryList(QDir::Hidden | QDir::AllEntries | QDir::NoDotAndDotDot),
             QStringList{"slide.gif"});
}

void TestCliAnimate::aLessonsAnimations()
{
    const QString folder = m_dir.filePath("lesson");
    QDir().mkpath(folder);
    QFile::copy(m_tetras, folder + "/tetras.txt");
    auto writeLesson = [&](const QByteArray& to) {
        QFile json(folder + "/lesson.json");
        json.open(QIODevice::WriteOnly | QIODevice::Truncate);
        json.write("{\n  \"title\": \"Moving\",\n  \"scene\": \"tetras.txt\",\n  \"steps\": [\n"
                   "    {\"at\": {\"stage\": \"cull\"}, \"text\": \"Nothing moves.\"},\n"
                   "    {\"at\": {\"stage\": \"cull\"}, \"view\": \"depth\",\n"
                   "     \"text\": \"Watch it fill.\",\n"
                   "     \"animate\": {\"to\": " +
                   to + ", \"by\": \"polygon\"}}\n  ]\n}\n");
    };
    writeLesson("{\"stage\": \"image\"}");
    const QString out = m_dir.filePath("lesson-animations");
    const Result r = cli({"animate", folder, "--out", out});
    QCOMPARE(r.exitCode, 0);
    QVERIFY2(r.out.contains("step-02.gif"), qPrintable(r.out));
    QCOMPARE(QDir(out).entryList(QDir::Files), QStringList{"step-02.gif"});
    const std::vector<QImage> frames = framesOf(out + "/step-02.gif");
    // From the cull step to the image, by polygon: cull, each visible polygon, the image.
    QCOMPARE(static_cast<int>(frames.size()), 1 + m_visible + 1);
    // The depth view the step shows: the heatmap beside its legend, wider than the window.
    QVERIFY(frames.front().width() > 600);

    // The handout carries it, and the worksheet too.
    const QString handout = m_dir.filePath("lesson-handout");
    QCOMPARE(cli({"lesson", folder, "--out", handout, "--no-pdf"}).exitCode, 0);
    QVERIFY(QFile::exists(handout + "/step-02/animation.gif"));
    QVERIFY(!QFile::exists(handout + "/step-01/animation.gif"));
    QFile html(handout + "/handout.html");
    QVERIFY(html.open(QIODevice::ReadOnly));
    QVERIFY(html.readAll().contains("data:image/gif;base64,"));

    // What shapes a scene's animation is the lesson's own for a lesson: refused, not ignored.
    const Result shaped = cli({"animate", folder, "--out", out, "--from", "cull"});
    QCOMPARE(shaped.exitCode, 2);
    QVERIFY2(shaped.err.contains("--from is for a scene's animation"), qPrintable(shaped.err));
    QCOMPARE(cli({"animate", folder, "--out", out + "/x.gif"}).exitCode, 2);
    // A lesson that names none: said so, and no folder made.
    const QString none = m_dir.filePath("no-animations");
    const Result nothing =
        cli({"animate", PIPESTEP_SOURCE_DIR "/lessons/05-hidden-polygons", "--out", none});
    QCOMPARE(nothing.exitCode, 0);
    QVERIFY2(nothing.out.contains("names no animation"), qPrintable(nothing.out));
    QVERIFY(!QFileInfo::exists(none));

    // One that would run backwards is refused with its line.
    writeLesson("{\"stage\": \"fit\"}");
    const Result bad = cli({"check", folder});
    QCOMPARE(bad.exitCode, 2);
    QVERIFY2(bad.err.contains("lesson.json:8: error: step 2: its animation ends at fit") &&
                 bad.err.contains("before the step itself"),
             qPrintable(bad.err));

    // And one that would play past a question's step, showing its answer before it is given.
    {
        QFile json(folder + "/lesson.json");
        QVERIFY(json.open(QIODevice::WriteOnly | QIODevice::Truncate));
        json.write("{\"title\": \"Asked\", \"scene\": \"tetras.txt\", \"steps\": [\n"
                   "  {\"at\": {\"stage\": \"cull\"}, \"text\": \"How many?\",\n"
                   "   \"prompt\": {\"question\": \"Culled?\", \"quantity\": {\"name\": "
                   "\"count\", \"status\": \"culled\"}, \"answer\": 1},\n"
                   "   \"animate\": {\"to\": {\"stage\": \"image\"}}}]}\n");
    }
    const Result asked = cli({"check", folder});
    QCOMPARE(asked.exitCode, 2);
    QVERIFY2(asked.err.contains("lesson.json:4: error: step 1: it asks a question and names an "
                                "animation"),
             qPrintable(asked.err));
}

QTEST_MAIN(TestCliAnimate)
#include "tst_clianimate.moc"
