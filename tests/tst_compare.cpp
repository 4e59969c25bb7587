// Compare mode, driven by keys: Ctrl+D keeps the run as A, B changes in the panels, the
// viewport shows A, B and their difference in step, Ctrl+Shift+D goes back to A alone.
#include "colourimage.h"
#include "compareactions.h"
#include "comparerun.h"
#include "compareview.h"
#include "matrixpanel.h"
#include "numbertext.h"
#include "operationtablemodel.h"
#include "polygonspanel.h"
#include "polygontablemodel.h"
#include "rasterview.h"
#include "scenepanel.h"
#include "viewportpanel.h"
#include "windowtest.h"

#include <QComboBox>
#include <QMessageBox>
#include <QPushButton>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>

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
    QVERIFY(compare->whatDiffers().contains("gouraud shading, not flat"));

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
    QCOMPARE(ledger.columnCount(), plain + 5);
    const int first = ledger.otherColumn();
    QCOMPARE(ledger.headerData(first + 2, Qt::Horizontal).toString(), QString("colour in A"));
    Settings brighter = c.settings();
    brighter.ambient = glm::dvec3(0.9);
    c.setSettings(brighter);
    const Trace& a = m_window->compareRun()->a();
    const Trace& b = c.trace();
    int differ = 0;
    for (int p = 0; p < b.polygonCount(); ++p) {
        const bool changed = a.polygons[p].colour != b.polygons[p].colour;
        differ += changed;
        for (int q : {0, 1, 3, 4}) // status, cos, written, owned: the same
            QVERIFY(ledger.index(p, first + q).data().isNull());
        const QVariant colour = ledger.index(p, first + 2).data();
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

QTEST_MAIN(TestCompare)
#include "tst_compare.moc"
