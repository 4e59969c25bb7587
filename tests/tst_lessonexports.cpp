// SPDX-License-Identifier: MIT
// An open question stays closed: the run stops where it is asked, whichever way it is moved,
// and a file written meanwhile holds what the screen shows and no more. Every shipped prompt,
// checked by what each kind of quantity is read from: the ledger's cells, the arrays' pixels,
// the matrix's files, the manifest's lights, counts and mistakes.
#include "lessonpanel.h"
#include "lessonrun.h"
#include "pipelinepanel.h"
#include "polygonspanel.h"
#include "quantity.h"
#include "stepcontroller.h"
#include "windowtest.h"

#include <QAction>
#include <QApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLineEdit>
#include <QListView>
#include <QRegularExpression>
#include <QSet>
#include <QSlider>
#include <QStatusBar>
#include <QTableView>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>

#include <cmath>
#include <cstring>

using namespace pipestep;
using namespace pipestep::windowtest;

namespace {

// A polygons.csv row by its polygon, each cell by its column's name.
QMap<QString, QString> ledgerRow(const QString& path, int polygon)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return {};
    const QStringList header = QString::fromUtf8(file.readLine()).trimmed().split(',');
    while (!file.atEnd()) {
        const QStringList cells = QString::fromUtf8(file.readLine()).trimmed().split(',');
        if (cells.value(0).toInt() != polygon)
            continue;
        QMap<QString, QString> row;
        for (int c = 0; c < header.size(); ++c)
            row[header[c]] = cells.value(c);
        return row;
    }
    return {};
}

// A pixel of a 2-D .npy array (version 1 header, little-endian float32 or int32), as a double.
std::optional<double> npyPixel(const QString& path, int x, int y)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return std::nullopt;
    const QByteArray bytes = file.readAll();
    const int headerLength = uchar(bytes[8]) | (uchar(bytes[9]) << 8);
    const QByteArray header = bytes.mid(10, headerLength);
    const int columns = QRegularExpression(R"(\((\d+), (\d+)\))").match(header).captured(2).toInt();
    const qsizetype at = 10 + headerLength + (qsizetype(y) * columns + x) * 4;
    if (header.contains("<f4")) {
        float v;
        std::memcpy(&v, bytes.constData() + at, 4);
        return v;
    }
    int32_t v;
    std::memcpy(&v, bytes.constData() + at, 4);
    return v;
}

bool isNumber(const QString& cell)
{
    bool ok = false;
    cell.toDouble(&ok);
    return ok;
}

} // namespace

class TestLessonExports : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    void init();
    void cleanup();
    void anExportHoldsNoAnswerBeforeItIsGiven();
    void noWayOfSteppingPassesAnOpenQuestion();
    void showTheAnswerLetsTheRunGoOn();
    void theWindowsKeysWorkFromTheAnswerField();
    void aLessonOpenedAtStartTakesTheAnswerAtOnce();

private:
    // What step `t`'s question would give away in the snapshot in `folder`, if anything.
    QStringList leaksOf(const Quantity& q, bool open, int selected, const QString& folder);
    QTemporaryDir m_settings;
    MainWindow* m_window = nullptr;
};

void TestLessonExports::initTestCase()
{
    const QString problem = prepareWindowTests(m_settings.path());
    QVERIFY2(problem.isEmpty(), qPrintable(problem));
}

void TestLessonExports::init()
{
    m_window = openWindow();
    QVERIFY(m_window);
}

void TestLessonExports::cleanup()
{
    delete m_window;
    m_window = nullptr;
}

QStringList TestLessonExports::leaksOf(const Quantity& q, bool open, int selected,
                                       const QString& folder)
{
    const QDir dir(folder);
    const QString name = quantityInfo(q.kind).name;
    QStringList leaks;
    auto absent = [&](const QString& file) {
        if (dir.exists(file))
            leaks << file;
    };
    // The ledger's cells of the polygon asked about: none may hold a number.
    auto cellsHidden = [&](const QStringList& columns) {
        const QMap<QString, QString> row = ledgerRow(dir.filePath("polygons.csv"), q.polygon);
        for (const QString& column : columns)
            if (isNumber(row.value(column)))
                leaks << QStringLiteral("polygons.csv %1 of polygon %2: %3")
                             .arg(column)
                             .arg(q.polygon)
                             .arg(row.value(column));
    };
    const QJsonObject manifest =
        QJsonDocument::fromJson([&] {
            QFile f(dir.filePath("manifest.json"));
            return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
        }())
            .object();
    if (!manifest.value("withheld").isObject() ||
        manifest.value("withheld").toObject().value("reproducible").toBool(true))
        leaks << "manifest.json says nothing is withheld";
    const bool itsPolygonShown = open || selected == q.polygon;

    if (name == "screen-vertex" || name == "combined-entry" || name == "fit-scale") {
        absent("matrix.json"); // M, and M v for every vertex
        absent("vertices.csv");
        absent("panel-matrix.png");
    } else if (name == "view-light") {
        const QJsonValue d = manifest.value("lights_in_effect")
                                 .toObject()
                                 .value("lights")
                                 .toArray()
                                 .at(q.light - 1)
                                 .toObject()
                                 .value("direction_view");
        if (!d.isNull())
            leaks << "manifest.json direction_view";
        if (open)
            absent("panel-shading.png");
    } else if (name == "normal" || name == "normal-z" || name == "unit-normal") {
        cellsHidden({"nx", "ny", "nz"});
        if (itsPolygonShown)
            absent("panel-shading.png");
    } else if (name == "cosine" || name == "reflection") {
        cellsHidden({"cos"});
        if (itsPolygonShown)
            absent("panel-shading.png");
    } else if (name == "colour") {
        cellsHidden({"r", "g", "b"});
        if (itsPolygonShown)
            absent("panel-shading.png");
    } else if (name == "pixels-drawn" || name == "pixels-kept") {
        cellsHidden({name == "pixels-drawn" ? "pixels_drawn" : "pixels_final"});
        if (open)
            absent("panel-pipeline.png");
    } else if (name == "count") {
        absent("polygons.csv"); // its status column
        absent("panel-pipeline.png");
        if (!manifest.value("counts").isNull())
            leaks << "manifest.json counts";
    } else if (name == "edge-row" || name == "pixels-in-row") {
        absent("edges.csv");
        if (itsPolygonShown)
            absent("panel-edge-list.png");
    } else if (name == "depth" || name == "owner" || name == "pixel-colour") {
        const std::optional<double> depth = npyPixel(dir.filePath("depth.npy"), q.x, q.y);
        if (depth && !std::isnan(*depth))
            leaks << QStringLiteral("depth.npy (%1, %2): %3").arg(q.x).arg(q.y).arg(*depth);
        const std::optional<double> owner = npyPixel(dir.filePath("owner.npy"), q.x, q.y);
        if (owner && *owner != -2)
            leaks << QStringLiteral("owner.npy (%1, %2): %3").arg(q.x).arg(q.y).arg(*owner);
        if (open)
            absent("panel-pixel.png");
    } else if (name == "mistake") {
        if (manifest.value("settings").toObject().value("mistakes").toString() != "withheld")
            leaks << "manifest.json settings.mistakes";
        for (const char* table : {"matrix.json", "vertices.csv", "polygons.csv", "edges.csv"})
            absent(table);
    } else if (name == "vertex-normal") {
        if (itsPolygonShown)
            absent("panel-shading.png");
    }
    return leaks;
}

void TestLessonExports::anExportHoldsNoAnswerBeforeItIsGiven()
{
    // Ctrl+E at every step of every lesson, no question answered: for the step's own question
    // and each one further on in the same run, the snapshot leaves out what gives it.
    LessonPanel* lesson = m_window->lessonPanel();
    QStringList leaks;
    QSet<QString> kinds;
    int checked = 0;
    const QDir lessons(QStringLiteral(PIPESTEP_SOURCE_DIR "/lessons"));
    for (const QString& folder : lessons.entryList(QDir::Dirs | QDir::NoDotAndDotDot)) {
        QVERIFY(m_window->openLesson(lessons.filePath(folder)));
        for (;;) {
            QCoreApplication::sendPostedEvents();
            QCoreApplication::processEvents();
            const LessonRun& run = lesson->run();
            const size_t s = size_t(lesson->stepIndex());
            std::vector<size_t> asked;
            for (size_t t = s; t < run.lesson.steps.size(); ++t)
                if (run.lesson.steps[t].prompt && run.sameRun(s, t) &&
                    run.lesson.steps[t].prompt->quantity.kind != QuantityKind::ModelVertex)
                    asked.push_back(t);
            if (!asked.empty()) {
                QTemporaryDir folder;
                QVERIFY(m_window->exportSnapshotTo(folder.path()));
                const int selected = m_window->controller().selectedPolygon();
                for (size_t t : asked) {
                    const Quantity& q = run.lesson.steps[t].prompt->quantity;
                    for (const QString& leak : leaksOf(q, t == s, selected, folder.path()))
                        leaks << QStringLiteral("%1 step %2, step %3's %4: %5")
                                     .arg(QFileInfo(lesson->path()).fileName())
                                     .arg(s + 1)
                                     .arg(t + 1)
                                     .arg(quantityInfo(q.kind).name, leak);
                    kinds << quantityInfo(q.kind).name;
                    ++checked;
                }
            }
            if (lesson->stepIndex() + 1 == lesson->stepCount())
                break;
            QTest::keyClick(m_window, Qt::Key_PageDown); // the clicker's Next
        }
    }
    QVERIFY(checked > 50);
    // Every kind a shipped lesson asks (but a vertex of the scene file, which is its input).
    for (const char* kind :
         {"screen-vertex", "fit-scale", "view-light", "normal", "cosine", "colour", "count",
          "pixels-in-row", "pixels-drawn", "depth", "owner", "mistake"})
        QVERIFY2(kinds.contains(kind), kind);
    leaks.removeDuplicates();
    QVERIFY2(leaks.isEmpty(), qPrintable(leaks.mid(0, 30).join("\n")));
}

void TestLessonExports::noWayOfSteppingPassesAnOpenQuestion()
{
    // Every shipped prompt, shown by its lesson and not answered, then moved by each of the
    // window's ways: the run stays at or before the step the question is asked at (and before
    // those of the questions further on in the same run); what the screen then shows is what
    // the lesson walks check, and a snapshot holds nothing the question asks.
    LessonPanel* lesson = m_window->lessonPanel();
    StepController& c = m_window->controller();
    auto* timeline = m_window->findChild<QSlider*>("timeline");
    auto* stages = m_window->pipelinePanel()->findChild<QTableView*>("stageTable");
    auto* order = m_window->pipelinePanel()->findChild<QListView*>("orderList");
    auto* ledger = m_window->polygonsPanel()->findChild<QTableView*>("polygonTable");
    QVERIFY(timeline && stages && order && ledger);
    auto clickLastRow = [](QAbstractItemView* view) {
        const QModelIndex last = view->model()->index(view->model()->rowCount() - 1, 0);
        view->scrollTo(last);
        QTest::mouseClick(view->viewport(), Qt::LeftButton, {}, view->visualRect(last).center());
    };
    const std::vector<std::pair<QString, std::function<void(const Quantity&)>>> moves = {
        {"F10", [&](const Quantity&) { QTest::keyClick(m_window, Qt::Key_F10); }},
        {"F10 x 5",
         [&](const Quantity&) {
             for (int k = 0; k < 5; ++k)
                 QTest::keyClick(m_window, Qt::Key_F10);
         }},
        {"F5", [&](const Quantity&) { QTest::keyClick(m_window, Qt::Key_F5); }},
        {"Ctrl+Right",
         [&](const Quantity&) { QTest::keyClick(m_window, Qt::Key_Right, Qt::ControlModifier); }},
        {"End", [&](const Quantity&) { QTest::keyClick(m_window, Qt::Key_End); }},
        {"the slider", [&](const Quantity&) { timeline->setValue(timeline->maximum()); }},
        {"the Pipeline panel's last stage", [&](const Quantity&) { clickLastRow(stages); }},
        {"the Pipeline panel's last polygon", [&](const Quantity&) { clickLastRow(order); }},
        {"the ledger's row of the polygon asked",
         [&](const Quantity& q) {
             m_window->polygonsPanel()->show();
             const QModelIndex row = ledger->model()->index(std::max(0, q.polygon), 0);
             QTest::mouseClick(ledger->viewport(), Qt::LeftButton, {},
                               ledger->visualRect(row).center());
         }},
    };
    QStringList passed, leaks;
    int checked = 0;
    const QDir lessons(QStringLiteral(PIPESTEP_SOURCE_DIR "/lessons"));
    for (const QString& folder : lessons.entryList(QDir::Dirs | QDir::NoDotAndDotDot)) {
        QVERIFY(m_window->openLesson(lessons.filePath(folder)));
        const LessonRun& run = lesson->run();
        for (size_t s = 0; s < run.lesson.steps.size(); ++s) {
            if (!run.lesson.steps[s].prompt)
                continue;
            for (const auto& [how, move] : moves) {
                lesson->showStep(int(s));
                const Quantity& q = run.lesson.steps[s].prompt->quantity;
                move(q);
                QCoreApplication::processEvents();
                // The furthest the run may be: the first asking step of this run from here.
                int64_t furthest = run.stepIndex[s];
                for (size_t t = s + 1; t < run.lesson.steps.size(); ++t)
                    if (run.lesson.steps[t].prompt && run.sameRun(s, t) &&
                        run.stepIndex[t] >= run.stepIndex[s])
                        furthest = std::min(furthest, run.stepIndex[t]);
                if (c.index() > furthest)
                    passed << QStringLiteral("%1 step %2 by %3: at %4, asked at %5")
                                  .arg(folder)
                                  .arg(s + 1)
                                  .arg(how)
                                  .arg(c.index() + 1)
                                  .arg(furthest + 1);
                if (q.kind == QuantityKind::ModelVertex)
                    continue;
                QTemporaryDir out;
                QVERIFY(m_window->exportSnapshotTo(out.path()));
                for (const QString& leak : leaksOf(q, true, c.selectedPolygon(), out.path()))
                    leaks << QStringLiteral("%1 step %2 by %3: %4")
                                 .arg(folder)
                                 .arg(s + 1)
                                 .arg(how, leak);
                ++checked;
            }
        }
    }
    QVERIFY(checked > 400);
    QVERIFY2(passed.isEmpty(), qPrintable(passed.mid(0, 30).join("\n")));
    leaks.removeDuplicates();
    QVERIFY2(leaks.isEmpty(), qPrintable(leaks.mid(0, 30).join("\n")));
}

void TestLessonExports::showTheAnswerLetsTheRunGoOn()
{
    // Lesson 11, step 3: how many of 5 polygons are culled. F10 is held, and says why; Show the
    // answer (the lecturer's way on) takes the hold away.
    QVERIFY(m_window->openLesson(PIPESTEP_SOURCE_DIR "/lessons/11-the-pipeline"));
    LessonPanel* lesson = m_window->lessonPanel();
    StepController& c = m_window->controller();
    lesson->showStep(2);
    QVERIFY(lesson->openQuestion().has_value());
    const int64_t asked = c.index();
    QTest::keyClick(m_window, Qt::Key_F10);
    QCOMPARE(c.index(), asked);
    QVERIFY(m_window->statusBar()->currentMessage().startsWith("Held here"));
    QVERIFY(lesson->feedback().contains("Show the answer"));
    // An animation would play on past the question.
    auto* animation = m_window->findChild<QAction*>("actionExportAnimation");
    QVERIFY(!animation->isEnabled());
    lesson->reveal();
    QCOMPARE(animation->isEnabled(), !c.stepLimit().has_value());
    const int64_t shown = c.index(); // at the answer's own step, if the question has one
    QVERIFY(shown >= asked);
    QTest::keyClick(m_window, Qt::Key_F5);
    QVERIFY(c.index() > shown || c.index() == c.stepCount() - 1);
    // Back is always the user's.
    QTest::keyClick(m_window, Qt::Key_Home);
    QCOMPARE(c.index(), int64_t(0));
    // Closed, the lesson holds nothing.
    m_window->closeLesson();
    QVERIFY(!c.stepLimit());
    QTest::keyClick(m_window, Qt::Key_F5);
    QCOMPARE(c.index(), c.stepCount() - 1);
    QVERIFY(animation->isEnabled());
}

void TestLessonExports::theWindowsKeysWorkFromTheAnswerField()
{
    // Lesson 5, step 2: "What is n for polygon 2?", the answer field focused and a number in
    // it. Ctrl+E (the line edit's end of line on X11) is the window's export, which leaves n
    // out; the field keeps its text.
    QVERIFY(m_window->openLesson(PIPESTEP_SOURCE_DIR "/lessons/05-hidden-polygons"));
    LessonPanel* lesson = m_window->lessonPanel();
    lesson->showStep(1);
    auto* answer = lesson->findChild<QLineEdit*>("answerEdit");
    QTRY_VERIFY(answer->hasFocus());
    QTest::keyClicks(answer, "1, 2");
    QTemporaryDir folder;
    QTimer dialogs;
    answerFolderDialogs(dialogs, folder.path());
    QTest::keyClick(answer, Qt::Key_E, Qt::ControlModifier);
    QTRY_VERIFY(QFileInfo::exists(folder.filePath("manifest.json")));
    QVERIFY(!QFileInfo::exists(folder.filePath("panel-shading.png")));
    QVERIFY(!QFileInfo::exists(folder.filePath("polygons.csv")));
    QVERIFY(QFileInfo::exists(folder.filePath("image.png")));
    QCOMPARE(answer->text(), QString("1, 2"));
    QVERIFY(m_window->statusBar()->currentMessage().contains("without what the lesson"));
}

void TestLessonExports::aLessonOpenedAtStartTakesTheAnswerAtOnce()
{
    // As pipestep --lesson 06-lambert-shading does: the window shown, then the lesson opened.
    // Its first step asks; typing goes into the answer.
    QVERIFY(m_window->openLesson(PIPESTEP_SOURCE_DIR "/lessons/06-lambert-shading"));
    LessonPanel* lesson = m_window->lessonPanel();
    QVERIFY(lesson->openQuestion().has_value());
    auto* answer = lesson->findChild<QLineEdit*>("answerEdit");
    QTRY_VERIFY(answer->hasFocus());
    QTest::keyClicks(QApplication::focusWidget(), "0.6");
    QCOMPARE(answer->text(), QString("0.6"));
}

QTEST_MAIN(TestLessonExports)
#include "tst_lessonexports.moc"
