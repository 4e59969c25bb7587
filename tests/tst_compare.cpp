// SPDX-License-Identifier: MIT
// Compare mode, driven by keys: Ctrl+D keeps the run as A, B changes in the panels, the
// viewport shows A, B and their difference in step, Ctrl+Shift+D goes back to A alone.
#include "clitest.h"
#include "colourimage.h"
#include "compareactions.h"
#include "comparerun.h"
#include "compareview.h"
#include "imagecompare.h"
#include "imagecomparepanel.h"
#include "lessonpanel.h"
#include "matrixpanel.h"
#include "numbertext.h"
#include "operationtablemodel.h"
#include "pipeline.h"
#include "pixelpanel.h"
#include "polygonspanel.h"
#include "polygontablemodel.h"
#include "rasterview.h"
#include "scenepanel.h"
#include "settingsjson.h"
#include "viewportpanel.h"
#include "windowtest.h"

#include <QAction>
#include <QComboBox>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QListWidget>
#include <QMessageBox>
#include <QPushButton>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>

#include <cmath>
#include <random>
#include <tuple>

using namespace pipestep;
using namespace pipestep::windowtest;

class TestCompare : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    void init();
    void cleanup();
    void flatAgainstGouraudByKeys();
    void anotherSceneMustHaveAsManyPolygons();
    void theMatrixPanelShowsBothMatrices();
    void noComparingInALesson();
    void theLedgerShowsAWhereItDiffers();
    void aLessonStepComparesItsTwoRuns();
    void theCaptionsNameEachSettingThatDiffers();
    void picturesMadeAgainRowByRowAreTheWholeOnes();
    void aSnapshotOfAComparisonHoldsBothRuns();
    void runAHidesTheAnswersOfItsRun();
    void yourImageIsDiagnosedAndAMistakeTurnedOn();
    void theWindowAndDiffDiagnoseAlike();

private:
    // Ctrl+D, and in its dialog the button named `button`.
    void compareWith(const char* button);
    QTemporaryDir m_settings;
    MainWindow* m_window = nullptr;
};

void TestCompare::initTestCase()
{
    const QString problem = prepareWindowTests(m_settings.path());
    QVERIFY2(problem.isEmpty(), qPrintable(problem));
}

void TestCompare::init()
{
    m_window = openWindow();
    QVERIFY(m_window);
}

void TestCompare::cleanup()
{
    delete m_window;
    m_window = nullptr;
}

void TestCompare::compareWith(const char* button)
{
    QTimer::singleShot(0, m_window, [this, button] {
        auto* dialog = m_window->findChild<QMessageBox*>("compareDialog");
        QVERIFY(dialog);
        dialog->findChild<QPushButton*>(button)->click();
    });
    QWidget* focus = m_window->viewportPanel()->views()[0];
    focus->setFocus();
    QTest::keyClick(focus, Qt::Key_D, Qt::ControlModifier);
    // The dialog gone, the window is the active one again (a window manager's part).
    m_window->activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(m_window));
}

void TestCompare::flatAgainstGouraudByKeys()
{
    StepController& c = m_window->controller();
    CompareRun* compare = m_window->compareRun();
    c.runToEnd();
    const Settings a = c.settings();
    compareWith("compareSettingsButton");
    QVERIFY(compare->active());
    CompareView* view = m_window->viewportPanel()->compareView();
    QTRY_VERIFY(view->isVisible());
    QVERIFY(!m_window->viewportPanel()->views()[0]->isVisible());
    QVERIFY(view->legendText().startsWith("0 of "));

    // B: Gouraud, through the Scene panel.
    m_window->scenePanel()->findChild<QComboBox*>("shadingChoice")->setCurrentIndex(1);
    QCOMPARE(c.settings().shading, Shading::Gouraud);
    QCOMPARE(compare->a().settings.shading, Shading::Flat);
    // The same polygons cover the same pixels; the colours differ wherever an 8-bit channel
    // does, counted here from the two runs' buffers.
    const Trace& ta = compare->a();
    const Trace& tb = c.trace();
    const FrameBuffer& fa = ta.finalBuffers;
    const FrameBuffer& fb = tb.finalBuffers;
    int differ = 0;
    for (size_t i = 0; i < fa.pixelCount(); ++i) {
        QCOMPARE(fa.owner[i], fb.owner[i]);
        differ += toRgb(ta.pixelColour(fa, i)) != toRgb(tb.pixelColour(fb, i));
    }
    QVERIFY(differ > 0);
    QCOMPARE(compare->counts()[static_cast<int>(PixelDifference::OtherColour)], differ);
    QVERIFY2(view->legendText().startsWith(
                 QString("%1 of %2 pixels differ").arg(differ).arg(fa.pixelCount())),
             qPrintable(view->legendText()));
    QCOMPARE(compare->whatDiffers(), QString("gouraud shading"));
    QCOMPARE(compare->whatAHas(), QString("flat shading"));

    // Stepping moves both: each F10 a step of B, and A at the same step.
    for (int i = 0; i < 5; ++i)
        QTest::keyClick(m_window, Qt::Key_F10);
    QCOMPARE(compare->aCursor().step(), c.step());
    QVERIFY(compare->aHasTheStep());

    // Ctrl+Shift+D: A alone again, its settings as they were, the viewport's views back.
    QTRY_COMPARE(QApplication::focusWidget(), view); // the keys stay with the viewport
    QTest::keyClick(view, Qt::Key_D, Qt::ControlModifier | Qt::ShiftModifier);
    QVERIFY(!compare->active());
    QCOMPARE(c.settings(), a);
    QTRY_VERIFY(m_window->viewportPanel()->views()[0]->isVisible() ||
                m_window->viewportPanel()->views()[2]->isVisible());
    QVERIFY(!view->isVisible());
}

void TestCompare::anotherSceneMustHaveAsManyPolygons()
{
    StepController& c = m_window->controller();
    CompareRun* compare = m_window->compareRun();
    const int polygons = c.trace().polygonCount();
    QTemporaryDir dir;
    // One triangle is not the course scene's count: refused, said why, A alone as it was.
    const QString one = dir.filePath("one.txt");
    QFile file(one);
    QVERIFY(file.open(QIODevice::WriteOnly));
    file.write("0 0 -1\n0 0 0 0 10 0 10 10 0 200 0 0\n");
    file.close();
    QTimer::singleShot(0, m_window, [this] {
        QTRY_VERIFY(QApplication::activeModalWidget());
        auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
        QVERIFY(box && box->text().contains("has 1 polygons and A"));
        box->close();
    });
    QVERIFY(!m_window->compareActions()->compareWithScene(one));
    QVERIFY(!compare->active());
    QCOMPARE(c.trace().polygonCount(), polygons);

    // The same scene file again, as B: nothing differs.
    QVERIFY(m_window->compareActions()->compareWithScene(courseScene()));
    QVERIFY(compare->active());
    QCOMPARE(compare->whatDiffers(), QString("another scene"));
    QCOMPARE(compare->whatAHas(), QString("as it was"));
    QCOMPARE(compare->counts()[0], static_cast<int64_t>(c.trace().finalBuffers.pixelCount()));
    // Another scene opened as usual ends compare mode.
    QVERIFY(m_window->openScene(PIPESTEP_SOURCE_DIR "/lessons/08-z-buffer/crossing.txt"));
    QVERIFY(!compare->active());
}

void TestCompare::theMatrixPanelShowsBothMatrices()
{
    // Unfitted, B adds translate (100, 0, 0): M = T, so only row 1, column 4 differs, 0 in A
    // and 100 in B, worked by hand.
    StepController& c = m_window->controller();
    Settings unfitted = c.settings();
    unfitted.fit = false;
    c.setSettings(unfitted);
    c.runToEnd();
    compareWith("compareSettingsButton");
    QVERIFY(m_window->compareRun()->active());
    MatrixPanel* matrix = m_window->matrixPanel();
    QVERIFY(matrix->text().contains("The combined matrices of A and B are the same"));
    OperationTableModel& operations = matrix->model();
    operations.addOperation(OperationKind::Translate);
    QVERIFY(operations.setData(operations.index(0, OperationTableModel::X), 100.0));
    QCOMPARE(c.settings().operations.size(), size_t(1));
    const QString text = matrix->text();
    QVERIFY2(text.contains("M differs at row 1, column 4: 0 in A, 100 in B"), qPrintable(text));
    QCOMPARE(text.count("M differs at"), 1);
    QVERIFY(matrix->html().contains("<b>100.0000</b>"));
    // Back to A alone: no comparison.
    m_window->compareRun()->stop();
    QVERIFY(!matrix->text().contains("M of run A"));
}

void TestCompare::noComparingInALesson()
{
    // Run A would show what a lesson's questions ask: a lesson opened ends compare mode, and
    // Compare with... waits until it is closed.
    compareWith("compareSettingsButton");
    QVERIFY(m_window->compareRun()->active());
    QAction* compare = m_window->compareActions()->compareAction();
    QVERIFY(m_window->openLesson(PIPESTEP_SOURCE_DIR "/lessons/10-matte-and-shiny"));
    QVERIFY(!m_window->compareRun()->active());
    QVERIFY(!compare->isEnabled());
    m_window->compareActions()->compareWithSettings();
    QVERIFY(!m_window->compareRun()->active());
    m_window->closeLesson();
    QVERIFY(compare->isEnabled());
}

void TestCompare::theLedgerShowsAWhereItDiffers()
{
    // B with more ambient light: the same statuses, cosines and pixels, other colours. The
    // ledger gains A's columns, filled only where A differs: the colour of each polygon whose
    // colour changed (not every one: a clamped channel stays 1), nothing else.
    StepController& c = m_window->controller();
    c.runToEnd();
    PolygonsPanel* polygons = m_window->polygonsPanel();
    const PolygonTableModel& ledger = polygons->model();
    const int plain = ledger.columnCount();
    compareWith("compareSettingsButton");
    QCOMPARE(ledger.columnCount(), plain + 7);
    const int first = ledger.otherColumn();
    QStringList headings;
    for (int q = 0; q < 7; ++q)
        headings << ledger.headerData(first + q, Qt::Horizontal).toString();
    QCOMPARE(headings.join(", "), QString("status in A, n^ in A, cos in A, spec in A, colour in A, "
                                          "written in A, owned in A"));
    Settings brighter = c.settings();
    brighter.ambient = glm::dvec3(0.9);
    c.setSettings(brighter);
    const Trace& a = m_window->compareRun()->a();
    const Trace& b = c.trace();
    int differ = 0;
    for (int p = 0; p < b.polygonCount(); ++p) {
        const bool changed = a.polygons[p].colour != b.polygons[p].colour;
        differ += changed;
        for (int q : {0, 1, 2, 3, 5, 6}) // all but the colour: the same, or none (spec: matte)
            QVERIFY(ledger.index(p, first + q).data().isNull());
        const QVariant colour = ledger.index(p, first + 4).data();
        if (!changed) {
            QVERIFY(colour.isNull());
            continue;
        }
        const glm::dvec3 was = a.polygons[p].colour;
        QCOMPARE(colour.toString(), QString("(%1, %2, %3)")
                                        .arg(QString::fromStdString(fixedText(was.r, 4)),
                                             QString::fromStdString(fixedText(was.g, 4)),
                                             QString::fromStdString(fixedText(was.b, 4))));
    }
    QVERIFY(differ > 0);
    // Show: differing from A keeps exactly those rows.
    auto* show = polygons->findChild<QComboBox*>("statusFilter");
    QCOMPARE(show->itemText(5), QString("differing from A"));
    show->setCurrentIndex(5);
    QCOMPARE(polygons->proxy().rowCount(), differ);
    // Back to A alone: the columns and the choice go.
    QTest::keyClick(m_window->viewportPanel()->compareView(), Qt::Key_D,
                    Qt::ControlModifier | Qt::ShiftModifier);
    QCOMPARE(ledger.columnCount(), plain);
    QCOMPARE(show->count(), 5);
    QCOMPARE(polygons->proxy().rowCount(), c.trace().polygonCount()); // B's run is gone
}

void TestCompare::aLessonStepComparesItsTwoRuns()
{
    // Lesson 2 ends with B = T Rx (the step's run) against A = Rx T. Worked by hand: unfitted,
    // the square's corners (100 or 300, 100 or 300, 0) go under Rx T to y = 0.866025 (y + 100)
    // = 173.205 .. 346.410 and under T Rx to y = 0.866025 y + 100 = 186.603 .. 359.808; x is
    // 150 .. 350 in both. With pixel centres at +0.5 and half-open spans, A covers rows 173 ..
    // 345 and B rows 187 .. 359, both columns 150 .. 349: 14 rows of 200 pixels in A only,
    // 14 in B only.
    StepController& c = m_window->controller();
    const Settings before = c.settings();
    CompareRun* compare = m_window->compareRun();
    LessonPanel* lesson = m_window->lessonPanel();
    QVERIFY(m_window->openLesson(PIPESTEP_SOURCE_DIR "/lessons/02-combining-transformations"));
    QVERIFY(!compare->active());
    const int last = lesson->stepCount() - 1;
    lesson->showStep(last);
    QVERIFY(compare->active());
    QTRY_VERIFY(m_window->viewportPanel()->compareView()->isVisible());
    QCOMPARE(c.settings().operations[0].kind, OperationKind::RotateX); // B: T Rx
    QCOMPARE(compare->a().settings.operations[0].kind, OperationKind::Translate);
    QCOMPARE(compare->whatDiffers(), QString("the operations rotate-x 30, then translate 50, "
                                             "100, 0"));
    QCOMPARE(compare->whatAHas(), QString("the operations translate 50, 100, 0, then rotate-x 30"));
    const auto& counts = compare->counts();
    QCOMPARE(counts[int(PixelDifference::OnlyInA)], int64_t(14 * 200));
    QCOMPARE(counts[int(PixelDifference::OnlyInB)], int64_t(14 * 200));
    // The same rotation turns both normals alike: one colour for the square in both runs.
    QCOMPARE(counts[int(PixelDifference::OtherColour)], int64_t(0));
    // Where both are drawn, the diagonal from corner (100, 100) to (300, 300) splits the
    // triangles, A's 13.3975 rows above B's: the centres between the two lines are the other
    // triangle's. Counted centre by centre.
    const double c30 = std::sqrt(3.0) / 2; // cos 30
    int64_t between = 0;
    for (int y = 187; y <= 345; ++y)
        for (int x = 150; x < 350; ++x) {
            const double u = (x + 0.5 - 150) * c30; // the diagonal's y above its first corner
            const bool lowerInA = y + 0.5 - 200 * c30 > u,
                       lowerInB = y + 0.5 - (100 * c30 + 100) > u;
            between += lowerInA != lowerInB;
        }
    QCOMPARE(counts[int(PixelDifference::OtherPolygon)], between);

    // A follows B back through the stages.
    // B's last z-buffer step is polygon 1's last row, 359; A's square ends at row 345, its
    // nearest step.
    QWidget* view = m_window->viewportPanel()->compareView();
    QTest::keyClick(view, Qt::Key_Left, Qt::ControlModifier);
    QCOMPARE(c.step(), (Step{Stage::ZBuffer, 1, 359}));
    QVERIFY(!compare->aHasTheStep());
    QCOMPARE(compare->aCursor().step(), (Step{Stage::ZBuffer, 1, 345}));
    // At the fit stage, where M is made, the Matrix panel shows the two: Rx T's translation
    // column is (50, 86.6025, 50) and T Rx's (50, 100, 0), so rows 2 and 3 of column 4 differ.
    QTest::keyClick(view, Qt::Key_Home);
    QTest::keyClick(view, Qt::Key_Right, Qt::ControlModifier);
    QTest::keyClick(view, Qt::Key_Right, Qt::ControlModifier);
    QCOMPARE(c.step().stage, Stage::Fit);
    QVERIFY(compare->aHasTheStep());
    QCOMPARE(compare->aCursor().step(), c.step());
    const QString matrices = m_window->matrixPanel()->text();
    // (Written exactly: 100 sin 30 is 49.99999999999999 in doubles.)
    for (const auto& [row, a, b] : {std::tuple{2, 100 * c30, 100.0}, std::tuple{3, 50.0, 0.0}}) {
        const QRegularExpressionMatch m =
            QRegularExpression(
                QString("M differs at row %1, column 4: (\\S+) in A, (\\S+) in B").arg(row))
                .match(matrices);
        QVERIFY2(m.hasMatch(), qPrintable(matrices.right(600)));
        QVERIFY(std::abs(m.captured(1).toDouble() - a) < 1e-9);
        QVERIFY(std::abs(m.captured(2).toDouble() - b) < 1e-9);
    }
    QCOMPARE(matrices.count("M differs at"), 2);
    // The step before compares nothing; the comparison comes back with its step.
    lesson->showStep(last - 1);
    QVERIFY(!compare->active());
    QTRY_VERIFY(!m_window->viewportPanel()->compareView()->isVisible());
    lesson->showStep(last);
    QVERIFY(compare->active());
    // Stop comparing, in a lesson, shows the step's own run alone.
    m_window->compareActions()->stopAction()->trigger();
    QVERIFY(!compare->active());
    QCOMPARE(c.settings().operations[0].kind, OperationKind::RotateX);
    // Closing the lesson ends a comparison and gives the settings back.
    lesson->showStep(last);
    QVERIFY(compare->active());
    m_window->closeLesson();
    QVERIFY(!compare->active());
    QVERIFY(c.settings() == before);
}

void TestCompare::theCaptionsNameEachSettingThatDiffers()
{
    Settings a;
    QCOMPARE(settingsChange(a, a), std::string());
    Settings b = a;
    b.height = 300;
    b.viewYawDegrees = 30;
    b.ambient = {0.2, 0.2, 0.2};
    b.fit = false;
    b.shading = Shading::Phong;
    b.specular = {0.6, 20};
    b.lights = std::vector<Light>{};
    QCOMPARE(settingsChange(a, b), std::string("a 600 x 300 window; the view rotate-x 0, rotate-y "
                                               "30; lights of its own; ambient 0.2, 0.2, 0.2; fit "
                                               "off; phong shading; a highlight of ks 0.6, p 20"));
    QCOMPARE(settingsChange(b, a), std::string("a 600 x 600 window; the view rotate-x 0, rotate-y "
                                               "0; the scene's lights; ambient 0.5, 0.5, 0.5; fit "
                                               "on; flat shading; no highlight"));
    b = a;
    b.operations = {Operation::scale({2, 2, 2})};
    QCOMPARE(settingsChange(b, a), std::string("no operations"));
    // One operation of the same list changed: that one alone, by its number.
    a.operations = {Operation::translate({50, 100, 0}),
                    Operation::rotate(OperationKind::RotateX, 30)};
    b.operations = {a.operations[0], Operation::rotate(OperationKind::RotateX, 60)};
    QCOMPARE(settingsChange(a, b), std::string("operation 2 rotate-x 60"));
    QCOMPARE(settingsChange(b, a), std::string("operation 2 rotate-x 30"));
    std::swap(b.operations[0], b.operations[1]);
    QCOMPARE(settingsChange(a, b),
             std::string("the operations rotate-x 60, then translate 50, 100, 0"));
}

void TestCompare::picturesMadeAgainRowByRowAreTheWholeOnes()
{
    // A move makes again only the rows the two runs wrote since the last one. After each of
    // many moves (scanline by scanline, back, jumps, a new B), the pictures and counts are
    // those made whole from fresh cursors, by colourImage, comparePixels and
    // differencePicture.
    StepController& c = m_window->controller();
    CompareRun* compare = m_window->compareRun();
    compareWith("compareSettingsButton");
    Settings b = c.settings();
    b.shading = Shading::Gouraud;
    b.operations = {Operation::rotate(OperationKind::RotateZ, 20)}; // other rows than A's
    c.setSettings(b);
    auto check = [&](const char* what) {
        Cursor a(compare->aCursor().tracePointer());
        a.seek(compare->aCursor().index());
        Cursor bb(c.tracePointer());
        bb.seek(c.cursor().index());
        const QImage imageA = colourImage(a.trace(), a.buffers());
        const QImage imageB = colourImage(bb.trace(), bb.buffers());
        std::vector<PixelDifference> kinds;
        std::array<int64_t, kPixelDifferences> counts{};
        comparePixels(a.buffers().owner.data(), imageA, bb.buffers().owner.data(), imageB, kinds,
                      counts);
        QVERIFY2(compare->imageA() == imageA, what);
        QVERIFY2(compare->imageB() == imageB, what);
        QVERIFY2(compare->difference() == differencePicture(imageA, kinds), what);
        QVERIFY2(compare->counts() == counts, what);
    };
    c.setGranularity(Granularity::Scanline);
    c.seek(c.stepCount() / 2);
    check("a jump");
    for (int i = 0; i < 40; ++i) {
        c.stepForward();
        check("forward");
    }
    for (int i = 0; i < 15; ++i) {
        c.stepBack();
        check("back");
    }
    std::mt19937 random(7);
    for (int i = 0; i < 15; ++i) {
        c.seek(static_cast<int64_t>(random() % static_cast<uint32_t>(c.stepCount())));
        check("a random jump");
    }
    b.ambient = glm::dvec3(0.8);
    c.setSettings(b);
    check("another B");
    c.runToEnd();
    check("the end");
}

void TestCompare::aSnapshotOfAComparisonHoldsBothRuns()
{
    StepController& c = m_window->controller();
    CompareRun* compare = m_window->compareRun();
    c.runToEnd();
    compareWith("compareSettingsButton");
    Settings b = c.settings();
    b.shading = Shading::Gouraud;
    c.setSettings(b);
    auto manifest = [](const QString& path) {
        QFile file(path);
        return file.open(QIODevice::ReadOnly) ? QJsonDocument::fromJson(file.readAll()).object()
                                              : QJsonObject();
    };
    QTemporaryDir folder;
    QVERIFY(m_window->exportSnapshotTo(folder.path()));
    const QDir out(folder.path());
    // B's snapshot, with the comparison as shown and the difference pixel for pixel.
    QCOMPARE(manifest(out.filePath("manifest.json"))["settings"].toObject()["shading"].toString(),
             QString("gouraud"));
    QCOMPARE(QImage(out.filePath("difference.png")).convertToFormat(QImage::Format_RGB32),
             compare->difference());
    QCOMPARE(QImage(out.filePath("compare.png")).size(), QSize(1800, 760));
    // A's own in run-a/, at the same step.
    const QJsonObject a = manifest(out.filePath("run-a/manifest.json"));
    QCOMPARE(a["settings"].toObject()["shading"].toString(), QString("flat"));
    QCOMPARE(a["step"], manifest(out.filePath("manifest.json"))["step"]);
    QVERIFY(a["step"].isObject());
    QCOMPARE(QImage(out.filePath("run-a/image.png")).convertToFormat(QImage::Format_RGB32),
             compare->imageA());
    // The clipboard's picture of the viewport is the comparison too.
    QCOMPARE(m_window->viewportPanel()->snapshot().size(),
             m_window->viewportPanel()->compareView()->size());

    // Compare mode over, a snapshot into the same folder leaves no run A, no comparison.
    compare->stop();
    QVERIFY(m_window->exportSnapshotTo(folder.path()));
    QVERIFY(QFile::exists(out.filePath("manifest.json")));
    for (const char* gone : {"compare.png", "difference.png", "run-a"})
        QVERIFY2(!QFileInfo::exists(out.filePath(gone)), gone);
}

void TestCompare::runAHidesTheAnswersOfItsRun()
{
    // Step 1 compares B (Gouraud) with A (flat, the lesson's run); step 2 asks polygon 104's
    // flat colour. While step 1 shows A, its numbers of polygon 104 are withheld.
    QTemporaryDir dir;
    QVERIFY(QFile::copy(PIPESTEP_SOURCE_DIR "/lessons/10-matte-and-shiny/ball.txt",
                        dir.filePath("ball.txt")));
    QFile file(dir.filePath("lesson.json"));
    QVERIFY(file.open(QIODevice::WriteOnly));
    file.write(R"({"title": "t", "scene": "ball.txt", "steps": [
        {"at": {"stage": "image"}, "text": "a", "settings": {"shading": "gouraud"},
         "compare": {"shading": "flat"}},
        {"at": {"stage": "image"}, "text": "b", "prompt": {"question": "q",
         "quantity": {"name": "colour", "polygon": 104}, "answer": [0.5, 0.5, 0.5],
         "tolerance": 1}}]})");
    file.close();
    QVERIFY(m_window->openLesson(dir.path()));
    QVERIFY(m_window->compareRun()->active());
    const PolygonTableModel& ledger = m_window->polygonsPanel()->model();
    const int a = ledger.otherColumn();
    QCOMPARE(ledger.columnCount(), a + 7);
    for (int q = 0; q < 7; ++q)
        QCOMPARE(ledger.index(104, a + q).data().toString(), QString("?"));
    // Polygon 0 is asked about nowhere: A's colour shows where it differs from B's.
    QVERIFY(!ledger.index(0, a + 4).data().toString().contains('?'));
    // Step 2 shows the flat run alone: no comparison, no A columns.
    m_window->lessonPanel()->showStep(1);
    QVERIFY(!m_window->compareRun()->active());
    QCOMPARE(ledger.columnCount(), a);
    m_window->closeLesson();
}

void TestCompare::yourImageIsDiagnosedAndAMistakeTurnedOn()
{
    // A student's renderer that culls the wrong way round: its image made here from the course
    // scene with that mistake, saved as their PNG.
    StepController& c = m_window->controller();
    Settings mistaken = c.settings();
    mistaken.mistakes = mistakeBit(Mistake::CullSign);
    const auto theirs = run(c.tracePointer()->scene, mistaken);
    QVERIFY(theirs);
    QTemporaryDir dir;
    const QString path = dir.filePath("mine.png");
    QVERIFY(colourImage(*theirs, theirs->finalBuffers).save(path));
    // Another size is refused, said why, and nothing opened.
    const QString small = dir.filePath("small.png");
    QVERIFY(QImage(20, 10, QImage::Format_RGB32).save(small));
    QTimer::singleShot(0, m_window, [] {
        QTRY_VERIFY(QApplication::activeModalWidget());
        auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
        QVERIFY(box &&
                box->text().contains("small.png is 20 x 10 pixels and the window 600 x 600"));
        box->close();
    });
    QVERIFY(!m_window->compareWithImage(small));
    QVERIFY(!m_window->imageCompare()->active());

    // Opened: the run goes to its end, the viewport shows the difference, and the first
    // candidate is the mistake itself.
    QVERIFY(m_window->compareWithImage(path));
    QCOMPARE(c.step().stage, Stage::Image);
    QCOMPARE(m_window->viewportPanel()->view(), ViewportView::Difference);
    ImageComparePanel* panel = m_window->imageComparePanel();
    QVERIFY(panel->isVisible());
    const ImageCompare* compare = m_window->imageCompare();
    // What differs is what the two images differ in, counted here.
    const QImage lecture = colourImage(c.trace(), c.trace().finalBuffers);
    const QImage mine(path);
    int64_t differ = 0;
    for (int y = 0; y < mine.height(); ++y)
        for (int x = 0; x < mine.width(); ++x)
            differ += !nearColour(lecture.pixel(x, y), mine.pixel(x, y));
    QVERIFY(differ > 1000);
    QCOMPARE(compare->comparison().differing(), differ);
    QVERIFY(panel->legendText().contains("another polygon's colour"));
    const QStringList candidates = panel->candidates();
    QVERIFY(!candidates.isEmpty());
    QVERIFY2(candidates[0].startsWith("cull-sign: draws 100.0% of the differing pixels"),
             qPrintable(candidates[0]));
    // The Pixel panel says what a pixel of theirs is.
    const auto owner = c.trace().finalBuffers.owner;
    int pixel = 0;
    while (pixel < static_cast<int>(owner.size()) &&
           (owner[pixel] < 0 || compare->comparison().verdicts[pixel] <= ImageVerdict::Tie))
        ++pixel;
    c.selectPixel(QPoint(pixel % c.trace().width(), pixel / c.trace().width()));
    QVERIFY2(m_window->pixelPanel()->heading().contains("Your image here: ("),
             qPrintable(m_window->pixelPanel()->heading()));
    // Clicking the candidate makes the run with it: nothing differs any more; undone, it is
    // the lecture's run again.
    auto* list = panel->findChild<QListWidget*>("diagnosisList");
    QVERIFY(list);
    QTest::mouseClick(list->viewport(), Qt::LeftButton, {},
                      list->visualItemRect(list->item(0)).center());
    QCOMPARE(c.trace().settings.mistakes, mistakeBit(Mistake::CullSign));
    QCOMPARE(compare->comparison().differing(), 0);
    QAction* undo = m_window->findChild<QAction*>("actionUndo");
    QVERIFY(undo && undo->isEnabled());
    undo->trigger();
    QCOMPARE(c.trace().settings.mistakes, Mistakes(0));
    QCOMPARE(compare->comparison().differing(), differ);
    // Closed, the difference view goes with it.
    panel->findChild<QPushButton*>("closeButton")->click();
    QVERIFY(!compare->active());
    QVERIFY(m_window->viewportPanel()->view() != ViewportView::Difference);

    // A renderer of the course's own convention: told so, not sent after a mistake.
    Settings course = c.settings();
    course.convention = Convention::Comp261;
    const auto courses = run(c.tracePointer()->scene, course);
    const QString coursePath = dir.filePath("course.png");
    QVERIFY(colourImage(*courses, courses->finalBuffers).save(coursePath));
    QVERIFY(m_window->compareWithImage(coursePath));
    QVERIFY(compare->comparison().differing() > 0);
    // The same words as diff's, the convention decided on the pixels covered: 0 covered
    // otherwise under comp261.
    QVERIFY2(compare->fitNote().startsWith("Your image follows the comp261 convention ("),
             qPrintable(compare->fitNote()));
    QVERIFY2(compare->fitNote().contains("under it the pixels you cover are the lecture's but "
                                         "for 0, under pixel-centres but for "),
             qPrintable(compare->fitNote()));
    QCOMPARE(compare->diagnosis().conventionAssumed, std::optional(Convention::Comp261));
    QCOMPARE(compare->diagnosis().comparison.differing(), 0);
    QVERIFY(panel->candidates().isEmpty()); // nothing to diagnose under it
    // The convention is offered; clicked, the run shown is made under it, and nothing differs.
    auto* offer = panel->findChild<QPushButton*>("conventionButton");
    QVERIFY(offer && offer->isVisible());
    QCOMPARE(offer->text(), QString("Run under comp261, as your image"));
    offer->click();
    QCOMPARE(c.trace().settings.convention, Convention::Comp261);
    QCOMPARE(c.trace().settings.ambient, glm::dvec3(128.0 / 255.0));
    QCOMPARE(compare->comparison().differing(), 0);
    QVERIFY(!offer->isVisible());
}

void TestCompare::theWindowAndDiffDiagnoseAlike()
{
    // Three students' images of the course's tetras, turned 30 degrees: a renderer of the
    // course's convention that culls the wrong way round, a correct one of the course's, and
    // one that paints a square of its own over a correct picture (no mistake draws that). The
    // window and `pipestep-cli diff --diagnose` say the same of each: the same classes, the
    // convention and fit assumed, the same best, the same sentences.
    const QString scene = PIPESTEP_COURSE_SCENES "/comp261-a-tetras.txt";
    QVERIFY(m_window->openScene(scene));
    StepController& c = m_window->controller();
    Settings turned = c.settings();
    turned.viewYawDegrees = 30;
    c.editSettings(turned, "turned");
    QTemporaryDir dir;
    const QString settingsPath = dir.filePath("settings.json");
    {
        QFile f(settingsPath);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(QJsonDocument(settingsJson(c.settings())).toJson());
    }
    struct Student {
        const char* name;
        Mistakes mistakes;
        bool square;
    };
    for (const Student& student : {Student{"cull-sign", mistakeBit(Mistake::CullSign), false},
                                   Student{"correct", 0, false}, Student{"square", 0, true}}) {
        Settings theirs = c.settings();
        setConvention(theirs, Convention::Comp261);
        theirs.mistakes = student.mistakes;
        const auto drawn = run(c.tracePointer()->scene, theirs);
        QVERIFY(drawn);
        QImage image = colourImage(*drawn, drawn->finalBuffers);
        if (student.square)
            for (int y = 250; y < 330; ++y)
                for (int x = 250; x < 330; ++x)
                    image.setPixel(x, y, qRgb(20, 200, 30));
        const QString png = dir.filePath(QStringLiteral("%1.png").arg(student.name));
        QVERIFY(image.save(png));
        QVERIFY(m_window->compareWithImage(png));
        const ImageDiagnosis& window = m_window->imageCompare()->diagnosis();
        const clitest::Result cli =
            clitest::cli({"diff", scene, png, "--a-settings", settingsPath, "--out",
                          dir.filePath(student.name), "--diagnose"});
        QVERIFY2(cli.exitCode == 0 || cli.exitCode == 3, qPrintable(cli.err));
        const QJsonObject summary = clitest::json(dir.filePath(student.name) + "/summary.json");
        const QJsonObject pixels = summary["pixels"].toObject();
        QCOMPARE(pixels["differ"].toInteger(), window.comparison.differing());
        for (int k = 1; k < kImageVerdicts; ++k)
            QCOMPARE(pixels[imageVerdictKey(static_cast<ImageVerdict>(k))].toInteger(),
                     window.comparison.counts[k]);
        QCOMPARE(summary["convention_assumed"].toString(), QString("comp261"));
        QVERIFY(window.conventionAssumed == Convention::Comp261);
        QVERIFY(summary["fit_assumed"].isNull() && !window.fitAssumed);
        for (const DiagnosisSentence& sentence : diagnosisSentences(window))
            QVERIFY2(cli.out.contains(sentence.text), qPrintable(sentence.text + "\n" + cli.out));
        const QJsonArray ranked = summary["diagnosis"].toArray();
        QCOMPARE(ranked.size(), std::min<qsizetype>(5, window.ranked.size()));
        for (qsizetype k = 0; k < ranked.size(); ++k)
            QCOMPARE(ranked[k].toObject()["explained_pixels"].toInteger(),
                     window.ranked[static_cast<size_t>(k)].explained);
    }
    // What each was told: the mistake, nothing, and that no known mistake draws the square.
    const QString square =
        clitest::cli({"diff", scene, dir.filePath("square.png"), "--a-settings", settingsPath,
                      "--out", dir.filePath("square-again"), "--diagnose"})
            .out;
    QVERIFY2(square.contains("\nbest=none "), qPrintable(square));
    QVERIFY2(square.contains("Most wrong: polygon "), qPrintable(square));
    QVERIFY(m_window->compareWithImage(dir.filePath("correct.png")));
    QCOMPARE(m_window->imageCompare()->diagnosis().comparison.differing(), 0);
    QVERIFY(m_window->imageComparePanel()->candidates().isEmpty());
}

QTEST_MAIN(TestCompare)
#include "tst_compare.moc"
