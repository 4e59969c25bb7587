// SPDX-License-Identifier: MIT
// pipestep-cli lesson and check LESSON: handouts, worksheets, the lessons checked, hostile
// lessons refused.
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

#include <glm/vec3.hpp>

#include <cmath>

using namespace clitest;

class TestCliLesson : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    void lessonHandout();
    void aWorksheetDrawsCountedPolygonsAlike();
    void aComparingStepShowsRunAOnPaper();
    void noWorksheetPrintsAnAnswer();
    void aWorksheetCarriesTheDataItsQuestionsNeed();
    void checkTheLessons();
    void lessonSceneErrorIsNamedLikeTheLesson();
    void aShorterHandoutLeavesNothingOfTheLongerOne();
    void hostileLessons();
    void aHandoutFollowsNoLinkOutOfItsFolder();
    void badLessonWritesNothing();
    void aLessonMadeWithAMistake();

private:
    QString scene(const QString& name, const QByteArray& bytes)
    {
        return writeFile(m_dir, name, bytes);
    }
    QTemporaryDir m_dir;
    QString m_tetras;
};

void TestCliLesson::initTestCase()
{
    const QString problem = prepareCliTests(m_dir);
    QVERIFY2(problem.isEmpty(), qPrintable(problem));
    m_tetras = writeTetras(m_dir);
}

void TestCliLesson::lessonHandout()
{
    const QString out = m_dir.filePath("handout");
    const Result r = cli({"lesson", PIPESTEP_SOURCE_DIR "/lessons/07-edge-lists", "--out", out});
    QCOMPARE(r.exitCode, 0);
    QVERIFY2(r.out.contains("handout.html, handout.pdf, and 8 step folders"), qPrintable(r.out));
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
    QVERIFY(text.contains("How many pixels will polygon 1 cover on row 4?"));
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
    // Each picture is made at twice the size it is shown: 192 to the inch on paper. The
    // 12 x 10 window's is enlarged in whole pixels, 400 / 12 = 33 times, with its pixels
    // numbered in a margin; the picture and the heatmap the same height, side by side.
    static const QRegularExpression pair(
        R"(<img src='data:image/png;base64,([^']*)' width='(\d+)' height='(\d+)'>)"
        R"(&nbsp;&nbsp;&nbsp;<img src='[^']*' width='\d+' height='(\d+)'>)");
    const QRegularExpressionMatch sideBySide = pair.match(text);
    QVERIFY(sideBySide.hasMatch());
    QCOMPARE(sideBySide.captured(3), sideBySide.captured(4));
    const QImage picture =
        QImage::fromData(QByteArray::fromBase64(sideBySide.captured(1).toLatin1()));
    QCOMPARE(sideBySide.captured(2).toInt(), picture.width() / 2);
    QCOMPARE(sideBySide.captured(3).toInt(), picture.height() / 2);
    QVERIFY(picture.width() > 12 * 33 && picture.width() < 12 * 33 + 80);
    QVERIFY(picture.height() > 10 * 33 && picture.height() < 10 * 33 + 60);

    // A worksheet: the questions without the answers.
    const QString sheet = m_dir.filePath("worksheet");
    QCOMPARE(cli({"lesson", PIPESTEP_SOURCE_DIR "/lessons/07-edge-lists", "--out", sheet,
                  "--no-answers", "--no-pdf"})
                 .exitCode,
             0);
    QFile worksheet(sheet + "/handout.html");
    QVERIFY(worksheet.open(QIODevice::ReadOnly));
    const QString questions = QString::fromUtf8(worksheet.readAll());
    QVERIFY(questions.contains("How many pixels will polygon 1 cover on row 4?"));
    QVERIFY(!questions.contains(">Answers</h2>"));
    QVERIFY(!questions.contains("<b>Answer: "));
}

void TestCliLesson::aComparingStepShowsRunAOnPaper()
{
    // Lesson 2's last step compares T Rx (B) with Rx T (A). Worked by hand (as in the window's
    // test): 14 rows of 200 pixels are drawn in A only, 14 in B only, and the step says so, with
    // A's picture and the difference beside B's. (Its step 4 compares the slide's rotation
    // matrix with Rx too.)
    const QString out = m_dir.filePath("compared");
    const Result r =
        cli({"lesson", PIPESTEP_SOURCE_DIR "/lessons/02-combining-transformations", "--out", out});
    QCOMPARE(r.exitCode, 0);
    QFile html(out + "/handout.html");
    QVERIFY(html.open(QIODevice::ReadOnly));
    const QString text = QString::fromUtf8(html.readAll());
    QCOMPARE(text.count("Compared with run A</b>"), 2);
    QVERIFY(text.contains("Compared with run A</b>, which has the operations translate 50, "
                          "100, 0, then rotate-x 30; B, this step's run, has the operations "
                          "rotate-x 30, then translate 50, 100, 0."));
    QVERIFY(text.contains("2800 drawn in A only"));
    QVERIFY(text.contains("2800 drawn in B only"));
    const qsizetype compared = text.lastIndexOf("Compared with run A</b>");
    QVERIFY(!text.mid(compared).contains("another colour")); // one colour for the square
    // A, B and the difference, in a row.
    QCOMPARE(text.mid(compared).count("<img src='data:image/png;base64,"), 3);
    // The PDF holds them as well: every picture of the HTML.
    QFile pdf(out + "/handout.pdf");
    QVERIFY(pdf.open(QIODevice::ReadOnly));
    QCOMPARE(pdf.readAll().count("/Subtype /Image"), text.count("<img src="));
    // The step's folder holds run A's snapshot too, and diff finds in it what the page says.
    QVERIFY(QFile::exists(out + "/step-08/run-a/manifest.json"));
    const Result diff = cli({"diff", out + "/step-08/run-a", out + "/step-08", "--out",
                             m_dir.filePath("compared-diff")});
    QCOMPARE(diff.exitCode, 3);
    QFile summary(m_dir.filePath("compared-diff/summary.json"));
    QVERIFY(summary.open(QIODevice::ReadOnly));
    const QJsonObject pixels = QJsonDocument::fromJson(summary.readAll())["pixels"].toObject();
    QCOMPARE(pixels["drawn_in_a_only"].toInt(), 2800);
    QCOMPARE(pixels["drawn_in_b_only"].toInt(), 2800);
    // What lesson check says of it.
    const Result check =
        cli({"check", PIPESTEP_SOURCE_DIR "/lessons/02-combining-transformations"});
    QVERIFY2(check.out.contains("8 steps, 6 prompts, 2 comparisons, scene square.txt"),
             qPrintable(check.out));
}

void TestCliLesson::aWorksheetDrawsCountedPolygonsAlike()
{
    // Lesson 9 asks how many of the torus's triangles are culled, at its step 4. The handout's
    // fourth picture (that Cull step's wireframe) marks the culled ones blue and dashed; the
    // worksheet's, with the question still to answer, draws every outline alike.
    auto cullPicture = [&](const QString& folder, bool answers) {
        QStringList args = {"lesson", PIPESTEP_SOURCE_DIR "/lessons/09-whole-pipeline", "--out",
                            m_dir.filePath(folder), "--no-pdf"};
        if (!answers)
            args << "--no-answers";
        if (cli(args).exitCode != 0)
            return QImage();
        QFile html(m_dir.filePath(folder) + "/handout.html");
        html.open(QIODevice::ReadOnly);
        static const QRegularExpression source(R"(src='data:image/png;base64,([^']*)')");
        auto it = source.globalMatch(QString::fromUtf8(html.readAll()));
        for (int k = 0; k < 3 && it.hasNext(); ++k)
            it.next();
        return it.hasNext() ? QImage::fromData(
                                  QByteArray::fromBase64(it.next().captured(1).toLatin1()), "PNG")
                            : QImage();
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
    const QImage handout = cullPicture("torus-handout", true);
    const QImage worksheet = cullPicture("torus-worksheet", false);
    QVERIFY(!handout.isNull() && !worksheet.isNull());
    QVERIFY(bluePixels(handout) > 100);
    QCOMPARE(bluePixels(worksheet), 0);
}

void TestCliLesson::aWorksheetCarriesTheDataItsQuestionsNeed()
{
    // Lesson 5 asks for polygon 2's n and polygon 0's n.z: on paper, with no Matrix panel,
    // the worksheet prints their vertices on the screen. Worked from the printed numbers here,
    // n = (v2 - v1) x (v3 - v2) is the lesson's answer; and no step tells to use a panel.
    const QString out = m_dir.filePath("sheet-given");
    QCOMPARE(cli({"lesson", PIPESTEP_SOURCE_DIR "/lessons/05-hidden-polygons", "--out", out,
                  "--no-answers", "--no-pdf"})
                 .exitCode,
             0);
    QFile html(out + "/handout.html");
    QVERIFY(html.open(QIODevice::ReadOnly));
    const QString text = QString::fromUtf8(html.readAll());
    auto vertex = [&](int polygon, int k) {
        const QRegularExpression given(
            QStringLiteral(R"(v%1 of polygon %2 on the screen \(M v\) = \(([-\d.]+), ([-\d.]+), )"
                           R"(([-\d.]+)\))")
                .arg(k)
                .arg(polygon));
        const QRegularExpressionMatch m = given.match(text);
        return m.hasMatch() ? glm::dvec3(m.captured(1).toDouble(), m.captured(2).toDouble(),
                                         m.captured(3).toDouble())
                            : glm::dvec3(std::nan(""));
    };
    auto normal = [&](int polygon) {
        const glm::dvec3 a = vertex(polygon, 2) - vertex(polygon, 1);
        const glm::dvec3 b = vertex(polygon, 3) - vertex(polygon, 2);
        return glm::dvec3(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x);
    };
    // The lesson's answers (the lesson oracle works them out on its own), to the printed
    // vertices' four decimals.
    const glm::dvec3 n2 = normal(2);
    QVERIFY2(std::abs(n2.x - 49883.0571) < 1 && std::abs(n2.y - 12171.408) < 1 &&
                 std::abs(n2.z - -26101.668) < 1,
             qPrintable(QStringLiteral("%1 %2 %3").arg(n2.x).arg(n2.y).arg(n2.z)));
    QVERIFY(std::abs(normal(0).z - 26101.668) < 1);
    for (const char* window : {"Matrix panel", "vertices.csv", "Once you have answered"})
        QVERIFY2(!text.contains(window), window);
}

void TestCliLesson::noWorksheetPrintsAnAnswer()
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

void TestCliLesson::checkTheLessons()
{
    QStringList lessons;
    const QDir folder(PIPESTEP_SOURCE_DIR "/lessons");
    for (const QString& name : folder.entryList(QDir::Dirs | QDir::NoDotAndDotDot))
        lessons << folder.filePath(name);
    const Result r = cli(QStringList{"check"} + lessons);
    QCOMPARE(r.exitCode, 0);
    QCOMPARE(r.out.count(": lesson \""), lessons.size());
    QVERIFY(lessons.size() >= 13);
}

void TestCliLesson::lessonSceneErrorIsNamedLikeTheLesson()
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

void TestCliLesson::aShorterHandoutLeavesNothingOfTheLongerOne()
{
    const QString out = m_dir.filePath("handout-twice");
    QCOMPARE(
        cli({"lesson", PIPESTEP_SOURCE_DIR "/lessons/09-whole-pipeline", "--out", out}).exitCode,
        0);
    QVERIFY(QFileInfo::exists(out + "/step-10/manifest.json"));
    QVERIFY(QFileInfo::exists(out + "/handout.pdf"));
    QFile mine(out + "/step-09/notes.txt"); // something of the user's own
    QVERIFY(mine.open(QIODevice::WriteOnly));
    mine.close();

    // Lesson 7 has 8 steps: steps 9 and 10 of lesson 9 go, and its PDF, --no-pdf asked.
    const Result r =
        cli({"lesson", PIPESTEP_SOURCE_DIR "/lessons/07-edge-lists", "--out", out, "--no-pdf"});
    QCOMPARE(r.exitCode, 0);
    QVERIFY2(r.out.contains("removed handout.pdf, step-10 of an earlier run; kept "
                            "step-09, which holds other files"),
             qPrintable(r.out));
    QStringList expected = {"handout.html", "step-01", "step-02", "step-03", "step-04",
                            "step-05",      "step-06", "step-07", "step-08", "step-09"};
    QCOMPARE(QDir(out).entryList(QDir::AllEntries | QDir::NoDotAndDotDot, QDir::Name), expected);
    QCOMPARE(QDir(out + "/step-09").entryList(QDir::Files), QStringList{"notes.txt"});
    QVERIFY(json(out + "/step-05/manifest.json")["scene"].toObject()["path"].toString().endsWith(
        "pair.txt")); // lesson 7's, not lesson 9's
}

void TestCliLesson::hostileLessons()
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
    // A thousand steps, the most a lesson takes, are checked in linear time (it took minutes
    // when each field's line was counted from the top); fifty thousand are refused, by line.
    QByteArray steps;
    for (int i = 0; i < 1000; ++i)
        steps += QByteArray(i ? ",\n" : "") + R"({"at": {"stage": "cull"}, "text": "a"})";
    Result r = cli({"check", lesson("many-steps", R"({"title": "t", "scene": "tetras.txt",
"steps": [)" + steps + "]}")});
    QCOMPARE(r.exitCode, 0);
    QVERIFY2(r.out.contains("1000 steps"), qPrintable(r.out));
    for (int i = 1000; i < 50000; ++i)
        steps += QByteArray(",\n") + R"({"at": {"stage": "cull"}, "text": "a"})";
    r = cli({"check", lesson("too-many-steps", R"({"title": "t", "scene": "tetras.txt",
"steps": [)" + steps + "]}")});
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains("lesson.json:2: error: the lesson has 50000 steps, more than a "
                            "lesson takes (at most 1000)"),
             qPrintable(r.err));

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

void TestCliLesson::aHandoutFollowsNoLinkOutOfItsFolder()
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

void TestCliLesson::badLessonWritesNothing()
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

void TestCliLesson::aLessonMadeWithAMistake()
{
    // Lesson 7 as a renderer that rounds its spans would run it: every step's run is made
    // with the mistake, the title says so, and the answers are that run's.
    const QString out = m_dir.filePath("mistaken");
    const Result r = cli({"lesson", PIPESTEP_SOURCE_DIR "/lessons/07-edge-lists", "--out", out,
                          "--no-pdf", "--mistake", "rounded-spans"});
    QCOMPARE(r.exitCode, 0);
    QVERIFY2(r.out.contains("(made with the mistake on purpose rounded-spans)"), qPrintable(r.out));
    const QJsonObject manifest = json(out + "/step-01/manifest.json");
    QCOMPARE(manifest["settings"].toObject()["mistakes"].toArray(), QJsonArray{"rounded-spans"});
    QFile html(out + "/handout.html");
    QVERIFY(html.open(QIODevice::ReadOnly));
    QVERIFY(html.readAll().contains("made with the mistake on purpose rounded-spans"));
    const Result bad = cli({"lesson", PIPESTEP_SOURCE_DIR "/lessons/07-edge-lists", "--out",
                            m_dir.filePath("x"), "--mistake", "rounded"});
    QCOMPARE(bad.exitCode, 2);
    QVERIFY(bad.err.contains("--mistake rounded: not a mistake PipeStep makes on purpose"));
}

QTEST_APPLESS_MAIN(TestCliLesson)
#include "tst_clilesson.moc"
