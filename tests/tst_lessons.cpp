// SPDX-License-Identifier: MIT
// The lessons that ship, held to the runs they describe; and every way a lesson file can be
// wrong, each with its FILE:LINE message.
#include "expectedlocale.h"
#include "lessonreader.h"
#include "lessonrun.h"
#include "quantity.h"

#include <QDir>
#include <QFile>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>

using namespace pipestep;

namespace {
const QString lessonsDir = QStringLiteral(PIPESTEP_SOURCE_DIR "/lessons");

const QByteArray triangle = "0 0 -1\n0 0 0 0 10 0 10 10 0 255 0 0\n0 0 0 10 10 0 0 10 0 0 255 0\n";
} // namespace

class TestLessons : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    void everyLessonChecksAndRuns_data();
    void everyLessonChecksAndRuns();
    void answersAreTyped();
    void badLesson_data();
    void badLesson();
    void sceneThroughALinkOutsideTheFolder();
    void wrongAnswerIsCaught();
    void stepSettingsRunAgain();

private:
    QString lesson(const QString& name, const QByteArray& json);
    QTemporaryDir m_dir;
};

void TestLessons::initTestCase()
{
    const QString locale = expectedLocaleProblem();
    QVERIFY2(locale.isEmpty(), qPrintable(locale));
    QVERIFY(m_dir.isValid());
    QVERIFY(QDir(lessonsDir).exists());
}

QString TestLessons::lesson(const QString& name, const QByteArray& json)
{
    QDir(m_dir.path()).mkpath(name);
    const QString folder = m_dir.filePath(name);
    QFile scene(folder + "/scene.txt");
    scene.open(QIODevice::WriteOnly);
    scene.write(triangle);
    QFile file(folder + "/lesson.json");
    file.open(QIODevice::WriteOnly);
    file.write(json);
    return folder;
}

void TestLessons::everyLessonChecksAndRuns_data()
{
    QTest::addColumn<QString>("folder");
    const QStringList names =
        QDir(lessonsDir).entryList(QDir::Dirs | QDir::NoDotAndDotDot, QDir::Name);
    // The lecture from homogeneous coordinates to the whole pipeline, then shiny surfaces, the
    // pipeline slide, unit vectors, vertex normals, and the classic mistakes recognised.
    QCOMPARE(names.size(), 14);
    for (const QString& name : names)
        QTest::newRow(qPrintable(name)) << QDir(lessonsDir).filePath(name);
}

void TestLessons::everyLessonChecksAndRuns()
{
    QFETCH(QString, folder);
    LessonRun run;
    std::vector<LoadError> errors;
    const bool ok = loadLesson(folder, run, errors);
    for (const LoadError& e : errors)
        qWarning() << e.message();
    QVERIFY(ok);
    QVERIFY(run.lesson.steps.size() >= 4);
    QVERIFY(!run.lesson.title.empty());
    int prompts = 0;
    for (size_t i = 0; i < run.lesson.steps.size(); ++i) {
        const LessonStep& step = run.lesson.steps[i];
        QVERIFY(!step.text.empty());
        // On paper there is no window: its keys, panels and views are in the window's words
        // only, and a step that names them has words for paper.
        static const QRegularExpression window(
            QStringLiteral(R"(\bF\d+\b|Page (Up|Down)|\bCtrl\+|Shift\+|\bpanel\b|\bclick|)"
                           R"(once you have answered|\bhover|\bdrag\b|arrow keys|the scene view|)"
                           R"(\bviewport\b|toolbar|\.csv\b|\bexport\b|\bmenu\b|\bbutton)"),
            QRegularExpression::CaseInsensitiveOption);
        const std::string& paper = step.handout.empty() ? step.text : step.handout;
        const QRegularExpressionMatch told = window.match(QString::fromStdString(paper));
        QVERIFY2(!told.hasMatch(),
                 qPrintable(
                     QStringLiteral("step %1 on paper: \"%2\"").arg(i + 1).arg(told.captured(0))));
        Cursor cursor = run.cursorAt(i);
        QCOMPARE(cursor.step().stage, step.at.stage); // the step is where the file says
        if (step.at.polygon >= 0)
            QCOMPARE(cursor.step().polygon, step.at.polygon);
        cursor.buffers(); // every step runs
        if (!step.prompt)
            continue;
        ++prompts;
        // The author's answer is what the Trace holds where it is taken: the step the prompt
        // reveals, after the step itself, or the step.
        Cursor answer = run.answerCursorAt(i);
        if (step.prompt->reveal)
            QVERIFY(Cursor::indexOf(answer.trace(), *step.prompt->reveal) >
                    Cursor::indexOf(answer.trace(), cursor.step()));
        const QuantityValue value = evaluate(step.prompt->quantity, answer);
        QVERIFY2(value.ok(), value.error.c_str());
        QVERIFY2(answerMatches(step.prompt->answer, value.values, step.prompt->tolerance),
                 qPrintable(QString("step %1: %2 against %3")
                                .arg(i + 1)
                                .arg(QString::fromStdString(answerText(step.prompt->answer)),
                                     QString::fromStdString(answerText(value.values)))));
        // The working shown after the answer arrives at that answer: each of its numbers is
        // written in it, to the four decimals the working keeps at least.
        const QString worked = QString::fromStdString(value.worked);
        static const QRegularExpression number(QStringLiteral("-?\\d+(?:\\.\\d+)?(?:e[-+]?\\d+)?"));
        for (const double wanted : value.values) {
            bool written = false;
            for (auto it = number.globalMatch(worked); it.hasNext() && !written;)
                written = std::abs(it.next().captured(0).toDouble() - wanted) <=
                          5e-5 + 1e-4 * std::abs(wanted);
            QVERIFY2(written, qPrintable(QString("step %1: %2 is not in the working:\n%3")
                                             .arg(i + 1)
                                             .arg(wanted)
                                             .arg(worked)));
        }
    }
    QVERIFY(prompts >= 3);
}

void TestLessons::answersAreTyped()
{
    QCOMPARE(parseAnswer("0.96"), std::vector<double>({0.96}));
    QCOMPARE(parseAnswer("(1, -2.5, 3e1)"), std::vector<double>({1, -2.5, 30}));
    QCOMPARE(parseAnswer("1 2 3"), std::vector<double>({1, 2, 3}));
    QCOMPARE(parseAnswer("[+4;5]"), std::vector<double>({4, 5}));
    QVERIFY(parseAnswer("one").empty());
    QVERIFY(parseAnswer("1, x").empty());
    QVERIFY(parseAnswer("nan").empty());
    QVERIFY(answerMatches({1, 2}, {1.004, 1.996}, 0.005));
    QVERIFY(!answerMatches({1, 2}, {1.006, 2}, 0.005));
    QVERIFY(!answerMatches({1, 2}, {1}, 1));
    QCOMPARE(answerText({1, 2.5}), std::string("(1, 2.5)"));
    using Names = std::vector<std::string>;
    auto named = [](const char* name) {
        Quantity q;
        q.kind = quantityNamed(name)->kind;
        return q;
    };
    // The table is in the kinds' order, each name once.
    for (size_t k = 0; k < quantityTable().size(); ++k) {
        const QuantityInfo& info = quantityTable()[k];
        QCOMPARE(static_cast<size_t>(info.kind), k);
        QCOMPARE(quantityNamed(info.name), &info);
    }
    QCOMPARE(quantityNamed("cosines"), nullptr);
    QCOMPARE(fieldNames(quantityNamed("edge-row")->fields), (Names{"polygon", "scanline"}));
    QCOMPARE(partNames(named("screen-vertex"), 3), (Names{"x", "y", "z"}));
    QCOMPARE(partNames(named("colour"), 3), (Names{"r", "g", "b"}));
    QCOMPARE(partNames(named("edge-row"), 4), (Names{"xL", "zL", "xR", "zR"}));
    QCOMPARE(partNames(named("combined-entry"), 2), (Names{"part 1", "part 2"}));
}

void TestLessons::badLesson_data()
{
    QTest::addColumn<QByteArray>("json");
    QTest::addColumn<int>("line");
    QTest::addColumn<QString>("what");
    const QByteArray head = "{\n  \"title\": \"t\",\n  \"scene\": \"scene.txt\",\n  \"steps\": [\n";
    QTest::newRow("not JSON") << QByteArray("{\n  \"title\": \"t\",\n  \"scene\" \"x\"\n}") << 3
                              << "not valid JSON: a ':' is missing after a name";
    QTest::newRow("no title") << QByteArray("{\"scene\": \"scene.txt\", \"steps\": []}") << 1
                              << "a lesson needs a \"title\"";
    QTest::newRow("scene up and out")
        << QByteArray("{\"title\": \"t\",\n\"scene\": \"../scene.txt\", \"steps\": []}") << 2
        << "the scene '../scene.txt' is outside the lesson's folder; a lesson names only its own "
           "files";
    QTest::newRow("scene by absolute path")
        << QByteArray("{\"title\": \"t\", \"scene\": \"/etc/passwd\", \"steps\": []}") << 1
        << "the scene '/etc/passwd' is outside the lesson's folder; a lesson names only its own "
           "files";
    QTest::newRow("scene missing")
        << QByteArray("{\"title\": \"t\", \"scene\": \"gone.txt\", \"steps\": []}") << 1
        << "the scene 'gone.txt' is not in the lesson's folder";
    QTest::newRow("no steps") << QByteArray("{\"title\": \"t\", \"scene\": \"scene.txt\"}") << 1
                              << "a lesson needs \"steps\"";
    QTest::newRow("unknown stage")
        << head + "    {\"at\": {\"stage\": \"input\"}, \"text\": \"a\"},\n"
                  "    {\"at\": {\"stage\": \"raster\"}, \"text\": \"b\"}\n  ]\n}"
        << 6
        << "\"stage\" must be input, transform, fit, cull, shade, edge-list, z-buffer or image, "
           "not 'raster'";
    QTest::newRow("shade without a polygon")
        << head + "    {\"at\": {\"stage\": \"shade\"}, \"text\": \"a\"}\n  ]\n}" << 5
        << "the shade stage is per polygon: give \"polygon\"";
    QTest::newRow("no text") << head + "    {\"at\": {\"stage\": \"cull\"}}\n  ]\n}" << 5
                             << "a step's \"text\" must be text or a list of lines";
    QTest::newRow("unknown quantity")
        << head +
               "    {\"at\": {\"stage\": \"cull\"}, \"text\": \"a\", \"prompt\": "
               "{\"question\": \"q\", \"quantity\": {\"name\": \"area\"}, \"answer\": 1}}\n  ]\n}"
        << 5
        << "the quantity 'area' is not one of: model-vertex, screen-vertex, "
           "combined-entry, fit-scale, view-light, normal, normal-z, unit-normal, cosine, "
           "colour, count, edge-row, pixels-in-row, pixels-drawn, pixels-kept, depth, owner, "
           "reflection, pixel-colour, vertex-normal, mistake";
    QTest::newRow("quantity without its fields")
        << head + "    {\"at\": {\"stage\": \"cull\"}, \"text\": \"a\", \"prompt\": "
                  "{\"question\": \"q\", \"quantity\": {\"name\": \"cosine\", \"polygon\": 0}, "
                  "\"answer\": 1}}\n  ]\n}"
        << 5 << "the quantity 'cosine' needs polygon, light";
    QTest::newRow("prompt without an answer")
        << head + "    {\"at\": {\"stage\": \"cull\"}, \"text\": \"a\", \"prompt\": "
                  "{\"question\": \"q\", \"quantity\": {\"name\": \"fit-scale\"}}}\n  ]\n}"
        << 5 << "a prompt needs its \"answer\": a number or a list of at most 16 numbers";
    QTest::newRow("reveal not after the step")
        << head + "    {\"at\": {\"stage\": \"image\"}, \"text\": \"a\", \"prompt\": "
                  "{\"question\": \"q\", \"quantity\": {\"name\": \"fit-scale\"}, "
                  "\"answer\": 1, \"reveal\": {\"stage\": \"cull\"}}}\n  ]\n}"
        << 5
        << "step 1: its prompt reveals at cull, which is not after the step itself: a "
           "prediction is of what comes next";
    QTest::newRow("reveal at a polygon's step it has not")
        << head + "    {\"at\": {\"stage\": \"cull\"}, \"text\": \"a\", \"prompt\": "
                  "{\"question\": \"q\", \"quantity\": {\"name\": \"fit-scale\"}, "
                  "\"answer\": 1, \"reveal\": {\"stage\": \"shade\", \"polygon\": 1}}}\n  ]\n}"
        << 5 << "step 1: polygon 1 is culled in this run, so it has no shade step";
    QTest::newRow("given that is not a list")
        << head + "    {\"at\": {\"stage\": \"cull\"}, \"text\": \"a\", \"given\": 3}\n  ]\n}" << 5
        << "\"given\" is a list of quantities, [{\"name\": ...}, ...], at most 32";
    QTest::newRow("given that the run has not")
        << head + "    {\"at\": {\"stage\": \"cull\"}, \"text\": \"a\", \"given\": "
                  "[{\"name\": \"cosine\", \"polygon\": 1, \"light\": 1}]}\n  ]\n}"
        << 5
        << "step 1: it gives cosine, but polygon 1 is culled: only visible polygons reach stage 4";
    QTest::newRow("animation by a step that is no granularity")
        << head + "    {\"at\": {\"stage\": \"cull\"}, \"text\": \"a\", \"animate\": "
                  "{\"to\": {\"stage\": \"image\"}, \"by\": \"row\"}}\n  ]\n}"
        << 5 << "\"by\" must be stage, polygon or scanline";
    QTest::newRow("animation without its end")
        << head + "    {\"at\": {\"stage\": \"cull\"}, \"text\": \"a\", \"animate\": {}}\n  ]\n}"
        << 5 << "an animation needs \"to\", the step it ends at: {\"stage\": ...}";
    QTest::newRow("animation faster than a GIF plays")
        << head + "    {\"at\": {\"stage\": \"cull\"}, \"text\": \"a\", \"animate\": "
                  "{\"to\": {\"stage\": \"image\"}, \"fps\": 60}}\n  ]\n}"
        << 5 << "\"fps\" must be 1 to 50 frames a second";
    QTest::newRow("animation to a step the run has not")
        << head + "    {\"at\": {\"stage\": \"cull\"}, \"text\": \"a\", \"animate\": "
                  "{\"to\": {\"stage\": \"shade\", \"polygon\": 1}}}\n  ]\n}"
        << 5 << "step 1: polygon 1 is culled in this run, so it has no shade step";
    QTest::newRow("handout that is not text")
        << head + "    {\"at\": {\"stage\": \"cull\"}, \"text\": \"a\", \"handout\": 3}\n  ]\n}"
        << 5 << "a step's \"handout\" must be text or a list of lines";
    QTest::newRow("polygon that is culled")
        << head + "    {\"at\": {\"stage\": \"cull\"}, \"text\": \"a\"},\n"
                  "    {\"at\": {\"stage\": \"shade\", \"polygon\": 1}, \"text\": \"b\"}\n  ]\n}"
        << 6 << "step 2: polygon 1 is culled in this run, so it has no shade step";
    QTest::newRow("polygon that does not exist")
        << head +
               "    {\"at\": {\"stage\": \"edge-list\", \"polygon\": 7}, \"text\": \"a\"}\n  ]\n}"
        << 5 << "step 1: polygon 7 does not exist: the scene has 2";
    QTest::newRow("scanline outside the polygon")
        << head + "    {\"at\": {\"stage\": \"z-buffer\", \"polygon\": 0, \"scanline\": 900}, "
                  "\"text\": \"a\"}\n  ]\n}"
        << 5 << "step 1: scanline 900 is not one of polygon 0's rows (0 to 599)"; // 10 x 10 fitted
                                                                                  // to 600 x 600
    QTest::newRow("pixel outside the window")
        << head +
               "    {\"at\": {\"stage\": \"image\"}, \"pixel\": [600, 5], \"text\": \"a\"}\n  ]\n}"
        << 5 << "step 1: pixel (600, 5) is outside the 600 x 600 window";
    QTest::newRow("a quantity the run does not have")
        << head + "    {\"at\": {\"stage\": \"image\"}, \"text\": \"a\", \"prompt\": "
                  "{\"question\": \"q\", \"quantity\": {\"name\": \"cosine\", \"polygon\": 1, "
                  "\"light\": 1}, \"answer\": 1}}\n  ]\n}"
        << 5
        << "step 1: its prompt asks for cosine, but polygon 1 is culled: only visible "
           "polygons reach stage 4";
    QTest::newRow("compare not an object")
        << head + "    {\"at\": {\"stage\": \"image\"}, \"text\": \"a\",\n"
                  "     \"compare\": \"flat\"}\n  ]\n}"
        << 6 << "settings must be a JSON object";
    QTest::newRow("compare that changes nothing")
        << head + "    {\"at\": {\"stage\": \"image\"}, \"text\": \"a\",\n"
                  "     \"settings\": {\"shading\": \"gouraud\"},\n"
                  "     \"compare\": {\"shading\": \"gouraud\"}}\n  ]\n}"
        << 7
        << "\"compare\" changes nothing: give the settings in which run A differs from this "
           "step's";
    QTest::newRow("compare of another size")
        << head + "    {\"at\": {\"stage\": \"image\"}, \"text\": \"a\",\n"
                  "     \"compare\": {\"size\": [300, 300]}}\n  ]\n}"
        << 6 << "\"compare\" changes the window's size: pixels compare only in windows of one size";
    QTest::newRow("compare with a bad setting")
        << head + "    {\"at\": {\"stage\": \"image\"}, \"text\": \"a\",\n"
                  "     \"compare\": {\"shading\": \"toon\"}}\n  ]\n}"
        << 6 << "shading must be flat, gouraud or phong";
    // Laid out a field a line, as lessons are written: the message names the field's line.
    const QByteArray tall = head + "    {\n"
                                   "      \"polygon\": 0,\n"
                                   "      \"at\": {\n"
                                   "        \"stage\": \"STAGE\",\n"
                                   "        \"polygon\": POLYGON\n"
                                   "      },\n"
                                   "      \"view\": \"VIEW\",\n"
                                   "      \"pixel\": [PIXEL, 0],\n"
                                   "      \"text\": \"a\",\n"
                                   "      \"prompt\": {\n"
                                   "        \"question\": \"q\",\n"
                                   "        \"quantity\": {\"name\": \"fit-scale\"},\n"
                                   "        \"answer\": ANSWER\n"
                                   "      }\n"
                                   "    }\n  ]\n}";
    auto tallStep = [&](const char* stage, const char* polygon, const char* view, const char* pixel,
                        const char* answer) {
        return QByteArray(tall)
            .replace("STAGE", stage)
            .replace("POLYGON", polygon)
            .replace("VIEW", view)
            .replace("PIXEL", pixel)
            .replace("ANSWER", answer);
    };
    // 600 / 10 = 60: the triangle's box is 10 units wide and high.
    QTest::newRow("stage on its own line")
        << tallStep("raster", "0", "image", "0", "60") << 8
        << "\"stage\" must be input, transform, fit, cull, shade, edge-list, z-buffer or image, "
           "not 'raster'";
    QTest::newRow("the at polygon, not the selected one")
        << tallStep("shade", "\"one\"", "image", "0", "60") << 9 << "polygon must be a number";
    QTest::newRow("view on its own line") << tallStep("shade", "0", "pixels", "0", "60") << 11
                                          << "view must be image, depth, scene or all";
    QTest::newRow("pixel on its own line")
        << tallStep("shade", "0", "image", "600", "60") << 12
        << "step 1: pixel (600, 0) is outside the 600 x 600 window";
    QTest::newRow("answer on its own line")
        << tallStep("shade", "0", "image", "0", "59") << 17
        << "step 1: the prompt's answer 59 is not the run's 60 (tolerance 0.01)";
    QTest::newRow("a polygon the at stage does not have")
        << tallStep("shade", "1", "image", "0", "60") << 7
        << "step 1: polygon 1 is culled in this run, so it has no shade step";
    QTest::newRow("a step that is not an object")
        << head + "    {\"at\": {\"stage\": \"input\"}, \"text\": \"a\"},\n    7\n  ]\n}" << 6
        << "each step is a JSON object";
    QTest::newRow("a title that says steps")
        << QByteArray("{\n  \"title\": \"steps\",\n  \"scene\": \"scene.txt\",\n  \"steps\": [\n"
                      "    {\"at\": {\"stage\": \"input\"}, \"text\": \"a\"},\n"
                      "    {\"at\": {\"stage\": \"raster\"}, \"text\": \"b\"}\n  ]\n}")
        << 6
        << "\"stage\" must be input, transform, fit, cull, shade, edge-list, z-buffer or image, "
           "not 'raster'";
    QTest::newRow("a comma missing at the end of a line")
        << QByteArray("{\n  \"title\": \"t\"\n  \"scene\": \"scene.txt\"\n}") << 3
        << "not valid JSON: a ',' is missing between values (is a comma missing at the end of "
           "line 2?)";
    QTest::newRow("a comma missing in a line")
        << QByteArray("{\"title\": \"t\", \"steps\": [1 2]}") << 1
        << "not valid JSON: a ',' is missing between values (is a comma missing on this line?)";
    QTest::newRow("no closing brace")
        << QByteArray("{\n  \"title\": \"t\",\n  \"steps\": []\n") << 4
        << "not valid JSON: unterminated object (the file ends before every { and [ is closed)";
    QTest::newRow("bad settings")
        << QByteArray("{\"title\": \"t\", \"scene\": \"scene.txt\",\n"
                      "\"settings\": {\"size\": [0, 10]}, \"steps\": []}")
        << 2 << "size: a window is 1 to 16384 pixels a side and at most 8192x8192 pixels in all";
    // Refused with their lines: a key given twice (the last would win unseen), and words
    // longer than a page shows (a 15 MB title took the window minutes).
    QTest::newRow("a key given twice")
        << QByteArray("{\"title\": \"t\",\n\"scene\": \"scene.txt\",\n\"title\": \"u\", "
                      "\"steps\": []}")
        << 3 << "\"title\" is given twice in one object, on lines 1 and 3: which is meant?";
    QTest::newRow("a title of 15 MB")
        << "{\"scene\": \"scene.txt\",\n\"title\": \"" + QByteArray(15 << 20, 'x') +
               "\", \"steps\": []}"
        << 2 << "the title is 15728640 characters long, more than a heading shows (at most 200)";
    QTest::newRow("a step's text longer than a page")
        << head + "    {\"at\": {\"stage\": \"cull\"},\n\"text\": \"" + QByteArray(8001, 'x') +
               "\"}\n  ]\n}"
        << 6 << "a step's \"text\" is 8001 characters long, more than a page shows (at most 8000)";
    QTest::newRow("nested a million deep")
        << "{\"title\": \"t\", \"scene\": \"scene.txt\", \"steps\": " + QByteArray(1000000, '[')
        << 1 << "nested more than 200 deep: not a lesson or settings file";
    QTest::newRow("a control character in the scene's name")
        << QByteArray("{\"title\": \"t\",\n\"scene\": \"sce\\u0000ne.txt\", \"steps\": []}") << 2
        << "the scene's name has a control character in it: not a file's name";
}

void TestLessons::badLesson()
{
    QFETCH(QByteArray, json);
    QFETCH(int, line);
    QFETCH(QString, what);
    const QString folder = lesson(QString("bad-%1").arg(qHash(json)), json);
    LessonRun run;
    std::vector<LoadError> errors;
    QVERIFY(!loadLesson(folder, run, errors));
    QCOMPARE(errors.size(), size_t(1));
    QCOMPARE(errors[0].what, what);
    QCOMPARE(errors[0].line, line);
    QCOMPARE(errors[0].file, folder + "/lesson.json");
}

void TestLessons::sceneThroughALinkOutsideTheFolder()
{
    const QString outside = m_dir.filePath("outside.txt");
    QFile file(outside);
    file.open(QIODevice::WriteOnly);
    file.write(triangle);
    file.close();
    const QString folder = lesson("linked", "{\"title\": \"t\", \"scene\": \"link.txt\", "
                                            "\"steps\": [{\"at\": {\"stage\": \"input\"}, "
                                            "\"text\": \"a\"}]}");
    QVERIFY(QFile::link(outside, folder + "/link.txt"));
    LessonRun run;
    std::vector<LoadError> errors;
    QVERIFY(!loadLesson(folder, run, errors));
    QVERIFY(errors[0].what.contains("is outside the lesson's folder"));
}

void TestLessons::wrongAnswerIsCaught()
{
    // Polygon 0 of the triangle scene faces the viewer and the light head on: cos = 1.
    const QByteArray step =
        "{\"title\": \"t\", \"scene\": \"scene.txt\", \"steps\": [\n"
        "{\"at\": {\"stage\": \"shade\", \"polygon\": 0}, \"text\": \"a\", "
        "\"prompt\": {\"question\": \"q\", \"quantity\": {\"name\": \"cosine\", "
        "\"polygon\": 0, \"light\": 1}, \"answer\": ANSWER, \"tolerance\": "
        "0.001}}]}";
    LessonRun run;
    std::vector<LoadError> errors;
    QVERIFY(loadLesson(lesson("right", QByteArray(step).replace("ANSWER", "1")), run, errors));
    QVERIFY(!loadLesson(lesson("wrong", QByteArray(step).replace("ANSWER", "0.9")), run, errors));
    QCOMPARE(errors[0].what, QString("step 1: the prompt's answer 0.9 is not the run's 1 "
                                     "(tolerance 0.001)"));
    QCOMPARE(errors[0].line, 2);
}

void TestLessons::stepSettingsRunAgain()
{
    // A step may change a setting; the steps after it without settings go back to the lesson's.
    const QString folder = lesson(
        "settings", "{\"title\": \"t\", \"scene\": \"scene.txt\", \"settings\": {\"fit\": false},\n"
                    "\"steps\": [{\"at\": {\"stage\": \"fit\"}, \"text\": \"a\"},\n"
                    "{\"at\": {\"stage\": \"fit\"}, \"settings\": {\"fit\": true}, \"text\": \"b\","
                    " \"prompt\": {\"question\": \"q\", \"quantity\": {\"name\": \"fit-scale\"}, "
                    "\"answer\": 60}},\n"
                    "{\"at\": {\"stage\": \"fit\"}, \"text\": \"c\"}]}");
    LessonRun run;
    std::vector<LoadError> errors;
    QVERIFY(loadLesson(folder, run, errors));
    QVERIFY(!run.trace(0)->settings.fit);
    QVERIFY(run.trace(1)->settings.fit); // 10 x 10 into 600 x 600: s = 60
    QVERIFY(!run.trace(2)->settings.fit);
    QVERIFY(run.sameRun(0, 2));
    QVERIFY(!run.sameRun(0, 1));
    // One trace at a time: asking for step 2's run after step 1's lets step 1's go.
    std::weak_ptr<const Trace> first = run.trace(1);
    run.trace(2);
    QVERIFY(first.expired());
}

QTEST_MAIN(TestLessons)
#include "tst_lessons.moc"
