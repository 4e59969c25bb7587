// SPDX-License-Identifier: MIT
// Stepping the window as a user does: the keys, whatever has focus; the keys the shortcuts
// list shows; the timeline.
#include "edgelistpanel.h"
#include "lessonpanel.h"
#include "matrixpanel.h"
#include "pipelinepanel.h"
#include "pixelpanel.h"
#include "polygonspanel.h"
#include "rasterview.h"
#include "scenepanel.h"
#include "shadingbreakdown.h"
#include "shadingpanel.h"
#include "shortcutsdialog.h"
#include "viewportpanel.h"
#include "windowtest.h"

#include <QApplication>
#include <QDialog>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QMenuBar>
#include <QSlider>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>

using namespace pipestep;
using namespace pipestep::windowtest;

class TestStepping : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    void init();
    void cleanup();
    void stepsWithTheKeys();
    void keysWorkWhateverHasFocus();
    void theKeysListedAreTheActionsKeys();
    void timelineScrubs();
    void timelineStaysPutAsTheStepChanges();

private:
    QTemporaryDir m_settings;
    MainWindow* m_window = nullptr;
};

void TestStepping::initTestCase()
{
    const QString problem = prepareWindowTests(m_settings.path());
    QVERIFY2(problem.isEmpty(), qPrintable(problem));
}

void TestStepping::init()
{
    m_window = openWindow();
    QVERIFY(m_window);
}

void TestStepping::cleanup()
{
    delete m_window;
    m_window = nullptr;
}

void TestStepping::stepsWithTheKeys()
{
    StepController& c = m_window->controller();
    QCOMPARE(c.granularity(), Granularity::Polygon);
    QTest::keyClick(m_window, Qt::Key_F10); // Transform
    QCOMPARE(c.step().stage, Stage::Transform);
    QTest::keyClick(m_window, Qt::Key_F10);
    QTest::keyClick(m_window, Qt::Key_F10); // Cull
    QCOMPARE(c.step().stage, Stage::Cull);
    QTest::keyClick(m_window, Qt::Key_F10); // the first visible polygon, drawn whole
    const int first = c.trace().visiblePolygons[0];
    QCOMPARE(c.step(),
             (Step{Stage::ZBuffer, first,
                   c.trace().polygons[first].firstRow + c.trace().polygons[first].rowCount - 1}));
    QCOMPARE(c.selectedPolygon(), first);
    QTest::keyClick(m_window, Qt::Key_F10, Qt::ShiftModifier); // back to Cull
    QCOMPARE(c.step().stage, Stage::Cull);
    QTest::keyClick(m_window, Qt::Key_Right, Qt::ControlModifier); // next stage: Shade
    QCOMPARE(c.step(), (Step{Stage::Shade, first}));
    QTest::keyClick(m_window, Qt::Key_3, Qt::ControlModifier); // by scanline
    QCOMPARE(c.granularity(), Granularity::Scanline);
    QTest::keyClick(m_window, Qt::Key_F10);
    QCOMPARE(c.step().stage, Stage::EdgeList);
    QTest::keyClick(m_window, Qt::Key_F10);
    QCOMPARE(c.step(), (Step{Stage::ZBuffer, first, c.trace().polygons[first].firstRow}));
    QTest::keyClick(m_window, Qt::Key_Left, Qt::ControlModifier); // previous stage
    QCOMPARE(c.step().stage, Stage::EdgeList);
    QTest::keyClick(m_window, Qt::Key_F5);
    QCOMPARE(c.step().stage, Stage::Image);
    QTest::keyClick(m_window, Qt::Key_Home);
    QCOMPARE(c.index(), int64_t(0));
}

void TestStepping::keysWorkWhateverHasFocus()
{
    // With a Scene panel spin box in focus, every stepping key still steps; Escape leaves the
    // editor for the viewport.
    StepController& c = m_window->controller();
    m_window->scenePanel()->show();
    m_window->scenePanel()->raise();
    auto* yaw = m_window->scenePanel()->findChild<QDoubleSpinBox*>("yawSpin");
    QTRY_VERIFY(yaw->isVisible());
    yaw->setFocus();
    QTRY_VERIFY(yaw->hasFocus());
    QWidget* editor = QApplication::focusWidget();
    QTest::keyClick(editor, Qt::Key_F5);
    QCOMPARE(c.index(), c.stepCount() - 1);
    QTest::keyClick(editor, Qt::Key_Home);
    QCOMPARE(c.index(), int64_t(0));
    QTest::keyClick(editor, Qt::Key_Right, Qt::ControlModifier);
    QCOMPARE(c.step().stage, Stage::Transform);
    QTest::keyClick(editor, Qt::Key_Right, Qt::ControlModifier);
    QTest::keyClick(editor, Qt::Key_Left, Qt::ControlModifier);
    QCOMPARE(c.step().stage, Stage::Transform);
    QTest::keyClick(editor, Qt::Key_F10);
    QCOMPARE(c.step().stage, Stage::Fit);
    QCOMPARE(yaw->value(), 0.0); // the keys did not edit the value either
    QTest::keyClick(editor, Qt::Key_Escape);
    QVERIFY(!yaw->hasFocus());
    QVERIFY(qobject_cast<RasterView*>(QApplication::focusWidget()));
    // In a field of free text, Home is the text's: the answer field keeps it.
    QVERIFY(m_window->openLesson(PIPESTEP_SOURCE_DIR "/lessons/06-lambert-shading"));
    auto* answer = m_window->lessonPanel()->findChild<QLineEdit*>("answerEdit");
    QTRY_VERIFY(answer->isVisible());
    answer->setFocus();
    QTest::keyClicks(answer, "0.8");
    const int64_t at = c.index();
    QTest::keyClick(answer, Qt::Key_Home);
    QCOMPARE(answer->cursorPosition(), 0);
    QCOMPARE(c.index(), at);
    // Not a key of text: F10 is the window's, which holds the run at the open question and
    // says why beside it.
    QTest::keyClick(answer, Qt::Key_F10);
    QCOMPARE(c.index(), at);
    QVERIFY(m_window->lessonPanel()->feedback().startsWith("Held here"));
    QTest::keyClick(answer, Qt::Key_End);
    QCOMPARE(answer->cursorPosition(), 3);
    QCOMPARE(c.index(), at);
    QTest::keyClick(answer, Qt::Key_Home, Qt::ShiftModifier);
    QTest::keyClick(answer, Qt::Key_Backspace);
    QVERIFY(answer->text().isEmpty()); // the text's keys stay the text's
}

void TestStepping::theKeysListedAreTheActionsKeys()
{
    // F1's list is read from the actions: every key any menu's action has is in it, beside
    // that action's name, the ones people reach for first among them.
    QString listed;
    QTimer::singleShot(100, this, [&] {
        auto* dialog = m_window->findChild<QDialog*>("shortcutsDialog");
        if (!dialog)
            return;
        listed = dialog->findChild<QLabel*>("shortcutsList")->text();
        dialog->accept();
    });
    QTest::keyClick(m_window, Qt::Key_F1);
    QVERIFY(!listed.isEmpty());
    int keys = 0;
    QList<QAction*> actions = m_window->menuBar()->actions();
    for (int i = 0; i < actions.size(); ++i) {
        QAction* action = actions[i];
        if (action->menu())
            actions << action->menu()->actions();
        for (const QKeySequence& key : action->shortcuts()) {
            if (ShortcutsDialog::onFewKeyboards(key))
                continue;
            QVERIFY2(listed.contains(key.toString(QKeySequence::NativeText).toHtmlEscaped()),
                     qPrintable(key.toString()));
            ++keys;
        }
    }
    QVERIFY(keys >= 25);
    for (const char* key : {"Ctrl+Q", "F1", "Alt+Left", "Alt+Right", "Ctrl+Z", "Ctrl+Shift+Z",
                            "Ctrl+O", "PgDown", "F10", "Alt+4"})
        QVERIFY2(listed.contains(QStringLiteral("<b>%1").arg(key)) ||
                     listed.contains(QStringLiteral(" or %1").arg(key)),
                 key);
    QVERIFY(listed.contains("<b>Ctrl+Q</b></td><td>Quit"));
    QVERIFY(listed.contains("<b>F1</b></td><td>Keyboard shortcuts"));
    QVERIFY(!listed.contains("F14"));
}

void TestStepping::timelineScrubs()
{
    StepController& c = m_window->controller();
    auto* timeline = m_window->findChild<QSlider*>("timeline");
    QCOMPARE(timeline->maximum(), static_cast<int>(c.stepCount() - 1));
    timeline->setValue(timeline->maximum() / 2);
    QCOMPARE(c.index(), static_cast<int64_t>(timeline->maximum() / 2));
    c.runToEnd();
    QCOMPARE(timeline->value(), timeline->maximum());
}

void TestStepping::timelineStaysPutAsTheStepChanges()
{
    // "step 1 of N: Input" and "step 900 of N: Z-buffer, polygon 12, scanline 300" take the
    // same room: the slider beside them neither moves nor changes its width.
    StepController& c = m_window->controller();
    auto* timeline = m_window->findChild<QSlider*>("timeline");
    auto* label = m_window->findChild<QLabel*>("stepLabel");
    QCoreApplication::processEvents();
    const QRect at = timeline->geometry();
    QSet<int> lengths;
    c.setGranularity(Granularity::Scanline);
    for (int i = 0; i < 40; ++i) {
        lengths << label->text().size();
        QCoreApplication::processEvents();
        QCOMPARE(timeline->geometry(), at);
        QVERIFY2(label->width() >= label->sizeHint().width(), qPrintable(label->text()));
        c.stepForward();
    }
    c.goTo({Stage::ZBuffer, c.trace().visiblePolygons.back(), c.trace().height() - 1});
    lengths << label->text().size();
    QCoreApplication::processEvents();
    QCOMPARE(timeline->geometry(), at);
    QVERIFY2(label->width() >= label->sizeHint().width(), qPrintable(label->text()));
    QVERIFY(lengths.size() >= 3); // the text did change length
}

QTEST_MAIN(TestStepping)
#include "tst_stepping.moc"
