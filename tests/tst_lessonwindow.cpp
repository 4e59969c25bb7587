// SPDX-License-Identifier: MIT
// A lesson in the window: its panel steps the debugger, covers its answers, gives the settings
// back.
#include "compareview.h"
#include "lessonpanel.h"
#include "lessonrun.h"
#include "matrixpanel.h"
#include "pixelpanel.h"
#include "polygonspanel.h"
#include "quantity.h"
#include "rasterview.h"
#include "scenepanel.h"
#include "shadingpanel.h"
#include "viewportpanel.h"
#include "windowtest.h"

#include <QApplication>
#include <QClipboard>
#include <QFileDialog>
#include <QGroupBox>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QRegularExpression>
#include <QSettings>
#include <QStatusBar>
#include <QTableView>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>

#include <bit>

using namespace pipestep;
using namespace pipestep::windowtest;

class TestLessonWindow : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    void init();
    void cleanup();
    void lessonSteppingNeedsALesson();
    void lessonPanelStepsTheDebugger();
    void noAnswerIsOnScreenBeforeItIsGiven();
    void aMistakeAskedForIsNamedNowhere();
    void lessonBringsItsPanelForward();
    void openingASceneLeavesTheLesson();
    void settingsComeBackAfterALesson();
    void lessonHandoutFromTheMenu();
    void aHandoutCarriesTheLessonsAnimations();
    void firstStartOpensLessonOne();

private:
    QTemporaryDir m_settings;
    MainWindow* m_window = nullptr;
};

void TestLessonWindow::initTestCase()
{
    const QString problem = prepareWindowTests(m_settings.path());
    QVERIFY2(problem.isEmpty(), qPrintable(problem));
}

void TestLessonWindow::init()
{
    m_window = openWindow();
    QVERIFY(m_window);
}

void TestLessonWindow::cleanup()
{
    delete m_window;
    m_window = nullptr;
}

void TestLessonWindow::lessonSteppingNeedsALesson()
{
    // With no lesson open, in presentation mode or not, the lesson's Back and Next (buttons and
    // keys) are off; they come on with a lesson and go off again when it closes.
    auto* back = m_window->lessonPanel()->findChild<QPushButton*>("backButton");
    auto* next = m_window->lessonPanel()->findChild<QPushButton*>("nextButton");
    auto* nextAction = m_window->findChild<QAction*>("actionNextLessonStep");
    auto* backAction = m_window->findChild<QAction*>("actionPreviousLessonStep");
    QVERIFY(nextAction && backAction);
    auto off = [&] {
        return !back->isEnabled() && !next->isEnabled() && !nextAction->isEnabled() &&
               !backAction->isEnabled();
    };
    m_window->closeLesson();
    QVERIFY(off());
    QVERIFY(m_window->openLesson(PIPESTEP_SOURCE_DIR "/lessons/01-homogeneous-coordinates"));
    QVERIFY(next->isEnabled() && nextAction->isEnabled() && backAction->isEnabled());
    m_window->closeLesson();
    QVERIFY(off());
    QTest::keyClick(m_window, Qt::Key_P, Qt::ControlModifier | Qt::ShiftModifier);
    QVERIFY(off());
    QTest::keyClick(m_window, Qt::Key_PageDown);
    QVERIFY(!m_window->lessonPanel()->hasLesson());
    QTest::keyClick(m_window, Qt::Key_P, Qt::ControlModifier | Qt::ShiftModifier);
    QVERIFY(off());
}

void TestLessonWindow::lessonPanelStepsTheDebugger()
{
    StepController& c = m_window->controller();
    QVERIFY(m_window->openLesson(PIPESTEP_SOURCE_DIR "/lessons/08-z-buffer"));
    LessonPanel* lesson = m_window->lessonPanel();
    QCOMPARE(lesson->stepIndex(), 0);
    QCOMPARE(c.step().stage, Stage::Cull);
    QCOMPARE(c.trace().width(), 12); // the lesson's own settings
    QVERIFY(lesson->narration().contains("Three triangles"));

    // Page Down, as a presentation clicker sends it, moves the lesson and the debugger.
    QTest::keyClick(m_window, Qt::Key_PageDown);
    QCOMPARE(lesson->stepIndex(), 1); // "How many pixels will polygon 1 write?"
    QCOMPARE(c.step(), (Step{Stage::ZBuffer, 0, 11}));
    QCOMPARE(c.selectedPixel(), std::optional<QPoint>(QPoint(6, 7)));
    QTRY_VERIFY(m_window->pixelPanel()->isVisible());

    auto* answer = lesson->findChild<QLineEdit*>("answerEdit");
    QVERIFY(answer->isVisible());
    QTest::keyClicks(answer, "40");
    QTest::keyClick(answer, Qt::Key_Return);
    QVERIFY(lesson->feedback().startsWith("Not quite"));
    QCOMPARE(c.step(), (Step{Stage::ZBuffer, 0, 11})); // still before polygon 1
    answer->clear();
    // Polygon 1 covers x < y on rows 0 to 9: 0 + 1 + ... + 9 = 45 pixels, all nearer than 9.
    QTest::keyClicks(answer, "45");
    QTest::keyClick(answer, Qt::Key_Return);
    // Predicted, then revealed: the run goes on to polygon 1 drawn (its last row is 9).
    QCOMPARE(lesson->feedback(), QString("Right: 45. The run is now at Z-buffer, polygon 1."));
    QCOMPARE(c.step(), (Step{Stage::ZBuffer, 1, 9}));
    QTest::mouseClick(lesson->findChild<QPushButton*>("revealButton"), Qt::LeftButton);
    QCOMPARE(lesson->feedback(), QString("The answer: 45. The run is now at Z-buffer, polygon 1."));
    QVERIFY(lesson->worked().contains("polygon 1 has passed the depth test at"));

    QTest::keyClick(m_window, Qt::Key_PageDown);
    QCOMPARE(lesson->stepIndex(), 2);
    QTest::keyClick(m_window, Qt::Key_PageUp);
    QCOMPARE(lesson->stepIndex(), 1);
    QCOMPARE(c.step(), (Step{Stage::ZBuffer, 0, 11}));

    // Past the last step, the next lesson.
    lesson->showStep(lesson->stepCount() - 1);
    QTest::keyClick(m_window, Qt::Key_PageDown);
    QVERIFY(lesson->path().endsWith("09-whole-pipeline"));
    QCOMPARE(lesson->stepIndex(), 0);
    QCOMPARE(c.scene().polygons.size(), size_t(400));
}

void TestLessonWindow::noAnswerIsOnScreenBeforeItIsGiven()
{
    // Every step of every lesson, by the clicker's key, no question answered: at each, no
    // answer of this step's question or of one further on in the same run is to be read
    // anywhere. Where a question's own kind of number is shown (its polygon's cells, its
    // pixel's readout, its light's label, the panels that work it out) not even a small whole
    // number; anywhere else no number of three significant digits or more.
    LessonPanel* lesson = m_window->lessonPanel();
    QVERIFY(m_window->openLesson(PIPESTEP_SOURCE_DIR "/lessons/01-homogeneous-coordinates"));
    QStringList leaks;
    int checked = 0;
    for (int walk = 0; walk < 100; ++walk) {
        for (int round = 0; round < 4; ++round) {
            QCoreApplication::sendPostedEvents();
            QCoreApplication::processEvents();
        }
        const LessonRun& run = lesson->run();
        const int s = lesson->stepIndex();
        for (size_t t = s; t < run.lesson.steps.size(); ++t) {
            const LessonStep& asked = run.lesson.steps[t];
            if (!asked.prompt || !run.sameRun(s, t) ||
                asked.prompt->quantity.kind == QuantityKind::ModelVertex)
                continue;
            const Quantity& q = asked.prompt->quantity;
            Cursor cursor = run.answerCursorAt(t);
            const std::vector<double> answer = evaluate(q, cursor).values;
            // Hover the pixel a question asks about, as a student would.
            if (q.x >= 0)
                emit m_window->viewportPanel()->views().first()->pixelHovered(QPoint(q.x, q.y));
            const QString name = quantityInfo(q.kind).name;
            // The ledger's columns that hold this kind of number.
            QStringList ownColumns;
            if (name == "cosine")
                ownColumns = {"cos", "cos 1", "cos 2"};
            else if (name == "colour")
                ownColumns = {"r", "g", "b", "colour"};
            else if (name.contains("normal"))
                ownColumns = {"reason", "n", "n^x", "n^y", "n^z"};
            else if (name == "pixels-drawn")
                ownColumns = {"written"};
            else if (name == "pixels-kept")
                ownColumns = {"owned"};
            for (const OnScreen& seen : everythingOnScreen(m_window)) {
                static const QRegularExpression cell(QStringLiteral("^(\\w+) row (\\d+) (.*)$"));
                const QRegularExpressionMatch where = cell.match(seen.where);
                const QString table = where.captured(1), column = where.captured(3);
                const int row = where.hasMatch() ? where.captured(2).toInt() : -1;
                // The question's own kind of number, where it is shown.
                const bool ownKind =
                    (seen.where.contains("readout") && q.x >= 0) ||
                    (table == "polygonTable" && row == q.polygon && ownColumns.contains(column)) ||
                    (table == "edgeTable" && (name == "edge-row" || name == "pixels-in-row")) ||
                    (seen.where.endsWith("label") && name == "view-light") ||
                    (seen.where == "shadingText" &&
                     (name == "cosine" || name == "colour" || name.contains("normal") ||
                      name == "view-light"));
                // The scene's and the settings' own numbers: what the questions start from.
                const bool input =
                    table == "lightTable" || table == "operationTable" ||
                    (table == "polygonTable" && QStringList{"#", "R", "G", "B"}.contains(column)) ||
                    (table == "edgeTable" && column == "y") ||
                    (table == "stageTable" && row <= 1) || seen.where.contains("Spin") ||
                    seen.where == "stepLabel";
                if (input)
                    continue;
                for (const auto& number : numbersIn(seen.text))
                    for (double v : answer)
                        if (writes(number, v, ownKind ? 1 : 3))
                            leaks << QStringLiteral(
                                         "%1 step %2, the answer %3 of step %4 (%5), in %6: %7")
                                         .arg(QFileInfo(lesson->path()).fileName())
                                         .arg(s + 1)
                                         .arg(v)
                                         .arg(t + 1)
                                         .arg(name, seen.where, seen.text.left(120));
            }
            // Counted polygons are drawn alike: no legend, no status of theirs to count.
            if (name == "count")
                for (const OnScreen& seen : everythingOnScreen(m_window))
                    if (seen.where.endsWith("label") && seen.text.contains("culled"))
                        leaks << QStringLiteral("%1 step %2, the statuses step %3 counts, in %4")
                                     .arg(QFileInfo(lesson->path()).fileName())
                                     .arg(s + 1)
                                     .arg(t + 1)
                                     .arg(seen.where);
            ++checked;
        }
        if (lesson->path().endsWith("09-whole-pipeline") &&
            lesson->stepIndex() + 1 == lesson->stepCount())
            break;
        QTest::keyClick(m_window, Qt::Key_PageDown);
    }
    QVERIFY(checked > 50);
    leaks.removeDuplicates();
    QVERIFY2(leaks.isEmpty(), qPrintable(leaks.mid(0, 30).join("\n")));
}

void TestLessonWindow::aMistakeAskedForIsNamedNowhere()
{
    // "Why does mine look wrong?": each picture's question asks which mistake B is made with.
    // Until it is answered no text on screen names that mistake or the line it stands for (the
    // status bar, the comparison's captions, the panels all left open); answered, it is named.
    LessonPanel* lesson = m_window->lessonPanel();
    QVERIFY(m_window->openLesson(PIPESTEP_SOURCE_DIR "/lessons/14-why-does-mine-look-wrong"));
    int asked = 0;
    for (int s = 0; s < lesson->stepCount(); ++s) {
        lesson->showStep(s);
        for (int round = 0; round < 4; ++round) {
            QCoreApplication::sendPostedEvents();
            QCoreApplication::processEvents();
        }
        const LessonStep& step = lesson->run().lesson.steps[s];
        if (!step.prompt || step.prompt->quantity.kind != QuantityKind::Mistake)
            continue;
        ++asked;
        const Mistakes made = m_window->controller().trace().settings.mistakes;
        QCOMPARE(std::popcount(made), 1);
        const MistakeInfo* info = nullptr;
        for (const MistakeInfo& i : mistakeTable())
            if (mistakeBit(i.mistake) == made)
                info = &i;
        QVERIFY(info);
        auto named = [&] {
            QStringList where;
            for (const OnScreen& seen : everythingOnScreen(m_window))
                if (seen.text.contains(QLatin1String(info->name)) ||
                    seen.text.contains(QLatin1String(info->wrote)))
                    where << seen.where;
            return where;
        };
        const QStringList before = named();
        QVERIFY2(before.isEmpty(), qPrintable(QStringLiteral("step %1 names %2 in %3")
                                                  .arg(s + 1)
                                                  .arg(info->name, before.join(", "))));
        QVERIFY(m_window->viewportPanel()->compareView()->toolTip().contains(
            "B: a student's renderer"));
        // Answered: the window says which it was.
        auto* answer = lesson->findChild<QLineEdit*>("answerEdit");
        QVERIFY(answer->isVisible());
        QTest::keyClicks(answer, QString::number(step.prompt->answer[0]));
        QTest::keyClick(answer, Qt::Key_Return);
        QVERIFY2(lesson->feedback().startsWith("Right"), qPrintable(lesson->feedback()));
        for (int round = 0; round < 4; ++round) {
            QCoreApplication::sendPostedEvents();
            QCoreApplication::processEvents();
        }
        QVERIFY2(!named().isEmpty(), info->name);
    }
    QCOMPARE(asked, 6); // lesson 14's six pictures
}

void TestLessonWindow::lessonBringsItsPanelForward()
{
    // Lesson 6 asks about shading at every step: the Shading panel comes forward each time,
    // whatever the student looked at in between, the question beside it.
    QVERIFY(m_window->openLesson(PIPESTEP_SOURCE_DIR "/lessons/06-lambert-shading"));
    LessonPanel* lesson = m_window->lessonPanel();
    QTRY_VERIFY(!m_window->shadingPanel()->visibleRegion().isEmpty());
    m_window->matrixPanel()->raise();
    QTRY_VERIFY(m_window->shadingPanel()->visibleRegion().isEmpty());
    QTest::keyClick(m_window, Qt::Key_PageDown);
    QVERIFY(lesson->findChild<QLineEdit*>("answerEdit")->isVisible());
    QTRY_VERIFY(!m_window->shadingPanel()->visibleRegion().isEmpty());
    QVERIFY(m_window->matrixPanel()->visibleRegion().isEmpty());
    QVERIFY(!lesson->visibleRegion().isEmpty());

    // What would give the answer away (the colour, worked out) is covered until it is given.
    auto covered = [](QDockWidget* panel) {
        auto* sheet = panel->widget()->findChild<QWidget*>("answerCover");
        return sheet && sheet->isVisible() && sheet->size() == panel->widget()->size();
    };
    QVERIFY(covered(m_window->shadingPanel()));
    QVERIFY(covered(m_window->polygonsPanel()));
    QVERIFY(!covered(m_window->viewportPanel()));
    QTest::mouseClick(lesson->findChild<QPushButton*>("revealButton"), Qt::LeftButton);
    QVERIFY(!covered(m_window->shadingPanel()));
    QVERIFY(!covered(m_window->polygonsPanel()));
    // Back to step 1 (cos for polygon 0 = n^ . d^ = (0, 0, -1) . (0.6, 0, -0.8) = 0.8), the
    // question open again; the right answer takes the cover away.
    QTest::keyClick(m_window, Qt::Key_PageUp);
    QVERIFY(covered(m_window->shadingPanel()));
    auto* answer = lesson->findChild<QLineEdit*>("answerEdit");
    QTest::keyClicks(answer, "0.5");
    QTest::keyClick(answer, Qt::Key_Return);
    QVERIFY(covered(m_window->shadingPanel())); // a wrong answer changes nothing
    // One number as a comma-decimal keyboard types it, as the hint says.
    QVERIFY(answer->placeholderText().contains("0,83"));
    answer->clear();
    QTest::keyClicks(answer, "0,8");
    QTest::keyClick(answer, Qt::Key_Return);
    QVERIFY(!covered(m_window->polygonsPanel()));
    QCOMPARE(lesson->feedback(), QString("Right: 0.8."));
    // Answered, the ledger shows the cosine, but not what later questions ask: polygon 0's
    // colour is step 2's answer (already shown above, so open), polygon 1's colour step 3's,
    // polygon 3's cosine step 4's. The Shading panel of polygon 0 is open again.
    PolygonTableModel& ledger = m_window->polygonsPanel()->model();
    QCOMPARE(ledger.index(0, PolygonTableModel::FirstCosine).data().toString(), QString("0.8000"));
    QCOMPARE(ledger.index(0, ledger.colourColumn()).data().toString(), QString("0.7843"));
    QCOMPARE(ledger.index(1, ledger.colourColumn()).data().toString(), QString("?"));
    QCOMPARE(ledger.index(1, ledger.swatchColumn()).data().toString(), QString("?"));
    QCOMPARE(ledger.index(3, PolygonTableModel::FirstCosine).data().toString(), QString("?"));
    QCOMPARE(ledger.index(3, PolygonTableModel::FirstCosine).data(Qt::UserRole).toString(),
             QString("?")); // not by sorting or copying either
    m_window->polygonsPanel()->findChild<QTableView*>("polygonTable")->clearSelection();
    QTest::mouseClick(m_window->polygonsPanel()->findChild<QPushButton*>("copyButton"),
                      Qt::LeftButton);
    const QStringList copied = QApplication::clipboard()->text().split('\n');
    QVERIFY(copied.size() > 4);
    // Polygon 3's cosine: kept back ("?"), or not yet worked out at this step (empty).
    const QString kept = copied[1 + 3].split(',').value(5);
    QVERIFY2(kept.isEmpty() || kept == "?", qPrintable(kept));
    QCOMPARE(copied[1 + 0].split(',').value(5), QString("0.8"));
    QVERIFY(!covered(m_window->shadingPanel()));
    // Selecting polygon 1, whose colour a later question asks for, covers its shading.
    m_window->controller().selectPolygon(1);
    QVERIFY(covered(m_window->shadingPanel()));
    m_window->controller().selectPolygon(0);
    QVERIFY(!covered(m_window->shadingPanel()));
    QTest::keyClick(m_window, Qt::Key_PageDown);
    lesson->showStep(lesson->stepCount() - 1); // the image: no question, nothing covered
    QVERIFY(!covered(m_window->shadingPanel()) && !covered(m_window->polygonsPanel()));

    // Lesson 3 starts on the Scene panel, which shares a tab group with the lesson: the
    // lesson moves out of it rather than going out of sight.
    QVERIFY(m_window->openLesson(PIPESTEP_SOURCE_DIR "/lessons/03-viewing-along-z"));
    QTRY_VERIFY(!m_window->scenePanel()->visibleRegion().isEmpty());
    QVERIFY(!lesson->visibleRegion().isEmpty());
    QVERIFY(!lesson->narration().isEmpty());
}

void TestLessonWindow::openingASceneLeavesTheLesson()
{
    StepController& c = m_window->controller();
    const Settings mine = c.settings(); // the course scene's, fitted
    QVERIFY(mine.fit);
    QVERIFY(m_window->openLesson(PIPESTEP_SOURCE_DIR "/lessons/01-homogeneous-coordinates"));
    LessonPanel* lesson = m_window->lessonPanel();
    auto* close = m_window->findChild<QAction*>("actionCloseLesson");
    QVERIFY(close->isEnabled());
    lesson->showStep(1); // a prompt: where does v1 = (10, 5, 5) go under T(20, 10, 0)?
    auto* answer = lesson->findChild<QLineEdit*>("answerEdit");
    QVERIFY(answer->isVisible());
    QTest::keyClicks(answer, "30, 16, 6");
    QTest::keyClick(answer, Qt::Key_Return);
    QCOMPARE(lesson->feedback(), QString("Not quite: y and z are not within 0.001. Try again, or "
                                         "show the answer."));
    answer->clear();
    QTest::keyClicks(answer, "30 15 5");
    QTest::keyClick(answer, Qt::Key_Return);
    QCOMPARE(lesson->feedback(), QString("Right: (30, 15, 5)."));
    QVERIFY(!c.settings().fit); // the lesson's own settings: no fit, a 100 x 80 window
    QCOMPARE(c.trace().width(), 100);

    QVERIFY(m_window->openScene(courseScene()));
    QVERIFY(!lesson->hasLesson());
    QVERIFY(!close->isEnabled());
    QVERIFY(!lesson->findChild<QGroupBox*>("promptBox")->isVisible());
    QVERIFY(c.settings() == Settings()); // a scene opens with the defaults
    QCOMPARE(c.trace().width(), mine.width);
    QCOMPARE(c.trace().height(), mine.height);
    QTest::keyClick(m_window, Qt::Key_PageDown); // no lesson to step: the scene stays
    QCOMPARE(c.tracePointer()->scene->sourcePath,
             QFileInfo(courseScene()).filePath().toStdString());

    // Closing a lesson from the menu gives back the scene and the settings from before it.
    QVERIFY(m_window->openLesson(PIPESTEP_SOURCE_DIR "/lessons/08-z-buffer"));
    close->trigger();
    QVERIFY(!lesson->hasLesson());
    QCOMPARE(c.tracePointer()->scene->sourcePath,
             QFileInfo(courseScene()).filePath().toStdString());
    QVERIFY(c.settings() == mine);
    QCOMPARE(lesson->narration(), QString());
}

void TestLessonWindow::settingsComeBackAfterALesson()
{
    // The window has the user's own settings; a lesson sets them aside and gives them back
    // when it ends, however it ends; a scene opens with the defaults.
    StepController& c = m_window->controller();
    auto* changed = m_window->findChild<QLabel*>("settingsLabel");
    auto* reset = m_window->findChild<QAction*>("actionResetSettings");
    QVERIFY(!changed->isVisible() && !reset->isEnabled()); // a scene opens with the defaults
    Settings mine = c.settings();
    mine.fit = false;
    mine.ambient = glm::dvec3(0.2);
    mine.viewYawDegrees = 30;
    c.setSettings(mine);
    QCOMPARE(changed->text(), QString("Settings: view rotate-x 0, rotate-y 30, ambient 0.2, 0.2, "
                                      "0.2, fit off"));
    QVERIFY(changed->isVisible() && reset->isEnabled());
    const auto scene = c.tracePointer()->scene;
    const QString title = m_window->windowTitle();
    ViewportPanel* viewport = m_window->viewportPanel();
    viewport->setView(ViewportView::Image); // the user's view, which lesson 8 changes

    // Into lesson 8 (a 12 x 12 window, no fit), a step on, a setting changed in the lesson,
    // then on to the next lesson and closed: the scene and settings from before.
    QVERIFY(m_window->openLesson(PIPESTEP_SOURCE_DIR "/lessons/08-z-buffer"));
    QCOMPARE(c.settings().width, 12);
    QTest::keyClick(m_window, Qt::Key_PageDown);
    Settings lessons = c.settings();
    lessons.ambient = glm::dvec3(0.9);
    c.setSettings(lessons);
    QVERIFY(m_window->openLesson(PIPESTEP_SOURCE_DIR "/lessons/09-whole-pipeline"));
    m_window->findChild<QAction*>("actionCloseLesson")->trigger();
    QCOMPARE(c.tracePointer()->scene, scene);
    QVERIFY(c.settings() == mine);
    QVERIFY(c.trace().settings == mine);
    QCOMPARE(m_window->windowTitle(), title);
    QCOMPARE(viewport->view(), ViewportView::Image);

    // Opening a scene, in a lesson or not, starts from the defaults: nothing left over.
    QVERIFY(m_window->openLesson(PIPESTEP_SOURCE_DIR "/lessons/08-z-buffer"));
    QTest::keyClick(m_window, Qt::Key_PageDown); // the Depth heatmap
    QCOMPARE(viewport->view(), ViewportView::Depth);
    QVERIFY(m_window->openScene(PIPESTEP_SOURCE_DIR "/lessons/05-hidden-polygons/cube.txt"));
    QCOMPARE(viewport->view(), ViewportView::Image); // the view is the user's too
    QVERIFY(c.settings() == Settings());
    QVERIFY(!changed->isVisible());
    c.setSettings(mine);
    QVERIFY(m_window->openScene(courseScene()));
    QVERIFY(c.settings() == Settings());

    // Scene > Reset to the defaults.
    c.setSettings(mine);
    reset->trigger();
    QVERIFY(c.settings() == Settings());
    QVERIFY(!reset->isEnabled());
}

void TestLessonWindow::lessonHandoutFromTheMenu()
{
    auto* handout = m_window->findChild<QAction*>("actionWriteHandout");
    auto* worksheet = m_window->findChild<QAction*>("actionWriteWorksheet");
    QVERIFY(!handout->isEnabled() && !worksheet->isEnabled()); // no lesson open yet
    QVERIFY(m_window->openLesson(PIPESTEP_SOURCE_DIR "/lessons/07-edge-lists"));
    QVERIFY(handout->isEnabled() && worksheet->isEnabled());

    QTemporaryDir folder;
    QTimer answer; // the folder dialog, answered as a user would
    answerFolderDialogs(answer, folder.path());
    worksheet->trigger();
    QTRY_VERIFY(QFileInfo::exists(folder.filePath("handout.pdf")));
    for (int step = 1; step <= 5; ++step)
        QVERIFY(QFileInfo::exists(folder.filePath(QString("step-0%1/manifest.json").arg(step))));
    QFile html(folder.filePath("handout.html"));
    QVERIFY(html.open(QIODevice::ReadOnly));
    const QString text = QString::fromUtf8(html.readAll());
    QVERIFY(text.contains("How many pixels will polygon 1 cover on row 4?"));
    QVERIFY(!text.contains(">Answers</h2>")); // a worksheet
    QVERIFY(m_window->statusBar()->currentMessage().contains("8 step folders"));
}

void TestLessonWindow::aHandoutCarriesTheLessonsAnimations()
{
    // Lesson 8's first step animates the z-buffer filling in, row by row: the depths and
    // pixels its questions ask, so the window's handout leaves it out until they are answered.
    QVERIFY(m_window->openLesson(PIPESTEP_SOURCE_DIR "/lessons/08-z-buffer"));
    {
        QTemporaryDir open;
        QTimer answer;
        answerFolderDialogs(answer, open.path());
        m_window->findChild<QAction*>("actionWriteHandout")->trigger();
        QTRY_VERIFY(QFileInfo::exists(open.filePath("handout.pdf")));
        QVERIFY(!QFileInfo::exists(open.filePath("step-01/animation.gif")));
        QFile html(open.filePath("handout.html"));
        QVERIFY(html.open(QIODevice::ReadOnly));
        QVERIFY(QString::fromUtf8(html.readAll()).contains("Not answered in the window yet"));
    }
    LessonPanel* lesson = m_window->lessonPanel();
    for (int s = 0; s < lesson->stepCount(); ++s) {
        lesson->showStep(s);
        const LessonStep& step = lesson->run().lesson.steps[size_t(s)];
        if (!step.prompt)
            continue;
        auto* field = lesson->findChild<QLineEdit*>("answerEdit");
        QStringList values;
        for (double v : step.prompt->answer)
            values << QString::number(v);
        field->clear();
        QTest::keyClicks(field, values.join(", "));
        QTest::keyClick(field, Qt::Key_Return);
        QVERIFY2(lesson->feedback().startsWith("Right"), qPrintable(lesson->feedback()));
    }
    QTemporaryDir folder;
    QTimer answer; // the folder dialog, answered as a user would
    answerFolderDialogs(answer, folder.path());
    m_window->findChild<QAction*>("actionWriteHandout")->trigger();
    QTRY_VERIFY(QFileInfo::exists(folder.filePath("handout.pdf")));
    QVERIFY(QFileInfo::exists(folder.filePath("step-01/animation.gif")));
    QVERIFY(!QFileInfo::exists(folder.filePath("step-02/animation.gif")));
    QFile html(folder.filePath("handout.html"));
    QVERIFY(html.open(QIODevice::ReadOnly));
    const QString text = QString::fromUtf8(html.readAll());
    QVERIFY(text.contains("data:image/gif;base64,"));
    QVERIFY(text.contains("Animation: from Cull to Image, a frame per scanline"));
}

void TestLessonWindow::firstStartOpensLessonOne()
{
    QSettings().remove("lessonOffered");
    m_window->openFirstLessonOnFirstStart();
    QVERIFY(m_window->lessonPanel()->path().endsWith("01-homogeneous-coordinates"));
    m_window->openScene(courseScene());
    m_window->openFirstLessonOnFirstStart(); // only the first time
    QCOMPARE(m_window->controller().tracePointer()->scene->sourcePath,
             QFileInfo(courseScene()).filePath().toStdString());
}

QTEST_MAIN(TestLessonWindow)
#include "tst_lessonwindow.moc"
