// SPDX-License-Identifier: MIT
// The window in front of a class: presentation mode, its layout kept apart, a 1280 x 720 projector.
#include "edgelistpanel.h"
#include "lessonpanel.h"
#include "pixelpanel.h"
#include "polygonspanel.h"
#include "scenepanel.h"
#include "shadingpanel.h"
#include "shortcutsdialog.h"
#include "viewportpanel.h"
#include "windowtest.h"

#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDialog>
#include <QDialogButtonBox>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QScrollBar>
#include <QSettings>
#include <QTabBar>
#include <QTableView>
#include <QTemporaryDir>
#include <QTest>
#include <QTextBrowser>
#include <QTimer>

using namespace pipestep;
using namespace pipestep::windowtest;

class TestPresentation : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    void init();
    void cleanup();
    void presentationModeScalesTheFonts();
    void quittingInPresentationKeepsTheNormalLayout();
    void presentationGivesAnOpenLessonItsOwnPlace();
    void onAProjector();

private:
    QTemporaryDir m_settings;
    MainWindow* m_window = nullptr;
};

void TestPresentation::initTestCase()
{
    const QString problem = prepareWindowTests(m_settings.path());
    QVERIFY2(problem.isEmpty(), qPrintable(problem));
}

void TestPresentation::init()
{
    m_window = openWindow();
    QVERIFY(m_window);
}

void TestPresentation::cleanup()
{
    delete m_window;
    m_window = nullptr;
}

void TestPresentation::presentationModeScalesTheFonts()
{
    const qreal normal = QApplication::font().pointSizeF();
    QTest::keyClick(m_window, Qt::Key_P, Qt::ControlModifier | Qt::ShiftModifier);
    QCOMPARE(QApplication::font().pointSizeF(), normal * 1.5);
    QVERIFY(QSettings().value("presentation").toBool());
    QTest::keyClick(m_window, Qt::Key_P, Qt::ControlModifier | Qt::ShiftModifier);
    QCOMPARE(QApplication::font().pointSizeF(), normal);
}

// Where each panel is: its area, the panels it shares tabs with, shown or not.
QStringList layoutOf(MainWindow* window)
{
    QStringList layout;
    for (QDockWidget* panel : window->panels()) {
        QStringList tabs;
        for (QDockWidget* other : window->tabifiedDockWidgets(panel))
            tabs << other->objectName();
        tabs.sort();
        layout << QStringLiteral("%1 area %2 %3 tabs %4")
                      .arg(panel->objectName())
                      .arg(window->dockWidgetArea(panel))
                      .arg(panel->isHidden() ? "hidden" : "shown", tabs.join(' '));
    }
    return layout;
}

void TestPresentation::quittingInPresentationKeepsTheNormalLayout()
{
    // The Polygons panel closed and the Scene panel moved: a layout of the user's own.
    m_window->polygonsPanel()->close();
    m_window->addDockWidget(Qt::LeftDockWidgetArea, m_window->scenePanel());
    const QStringList normal = layoutOf(m_window);
    QTest::keyClick(m_window, Qt::Key_P, Qt::ControlModifier | Qt::ShiftModifier);
    QVERIFY(layoutOf(m_window) != normal);
    m_window->close(); // quit in presentation mode
    delete m_window;

    m_window = new MainWindow; // and start again: presentation mode comes back
    m_window->resize(1400, 900);
    m_window->show();
    QVERIFY(QTest::qWaitForWindowExposed(m_window));
    QVERIFY(m_window->findChild<QAction*>("actionPresentation")->isChecked());
    QVERIFY(layoutOf(m_window) != normal);
    m_window->setPresentation(false);
    QCOMPARE(layoutOf(m_window), normal);
}

void TestPresentation::presentationGivesAnOpenLessonItsOwnPlace()
{
    QDockWidget* lesson = m_window->lessonPanel();
    QDockWidget* shading = m_window->shadingPanel();
    const Qt::DockWidgetArea normalArea = m_window->dockWidgetArea(lesson);
    QTest::keyClick(m_window, Qt::Key_P, Qt::ControlModifier | Qt::ShiftModifier);
    // No lesson yet: it is one tab among the panels beside the viewport, out of the way.
    QVERIFY(m_window->tabifiedDockWidgets(shading).contains(lesson));
    QCOMPARE(m_window->dockWidgetArea(m_window->viewportPanel()), Qt::LeftDockWidgetArea);

    // Opened, its words stand above the panel it brings forward, both in sight.
    QVERIFY(m_window->openLesson(PIPESTEP_SOURCE_DIR "/lessons/06-lambert-shading"));
    QVERIFY(!m_window->tabifiedDockWidgets(shading).contains(lesson));
    QCOMPARE(m_window->dockWidgetArea(lesson), Qt::RightDockWidgetArea);
    QTRY_VERIFY(lesson->isVisible() && shading->isVisible());
    QVERIFY(lesson->geometry().bottom() < shading->geometry().top());
    QVERIFY(lesson->height() > 150);

    // Closed, it goes back among the tabs, its Back and Next greyed as in the normal layout;
    // the view the user had comes back.
    m_window->closeLesson();
    QTRY_VERIFY(m_window->tabifiedDockWidgets(shading).contains(lesson));
    QVERIFY(!lesson->findChild<QPushButton*>("backButton")->isEnabled());
    QVERIFY(!lesson->findChild<QPushButton*>("nextButton")->isEnabled());
    QVERIFY(!m_window->findChild<QAction*>("actionNextLessonStep")->isEnabled());

    QTest::keyClick(m_window, Qt::Key_P, Qt::ControlModifier | Qt::ShiftModifier);
    QCOMPARE(m_window->dockWidgetArea(lesson), normalArea);
}

void TestPresentation::onAProjector()
{
    if (!qEnvironmentVariableIsSet("PIPESTEP_PROJECTOR_TEST"))
        QSKIP("run by the mainwindow-projector test, on a 1280 x 720 screen");
    const QRect screen = m_window->screen()->availableGeometry();
    QCOMPARE(screen.size(), QSize(1280, 720));
    {
        // A first start, its designed size larger than the screen: it opens on the screen.
        MainWindow fresh;
        fresh.show();
        QVERIFY(QTest::qWaitForWindowExposed(&fresh));
        QVERIFY2(screen.contains(fresh.frameGeometry()),
                 qPrintable(QString("%1 %2 %3 %4")
                                .arg(fresh.frameGeometry().x())
                                .arg(fresh.frameGeometry().y())
                                .arg(fresh.frameGeometry().width())
                                .arg(fresh.frameGeometry().height())));
    }
    m_window->resize(1280, 720);
    m_window->move(0, 0);
    m_window->activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(m_window));
    auto onScreen = [&] {
        return QTest::qWaitFor([&] { return screen.contains(m_window->frameGeometry()); });
    };
    QVERIFY(m_window->openLesson(PIPESTEP_SOURCE_DIR "/lessons/01-homogeneous-coordinates"));
    QTest::keyClick(m_window, Qt::Key_P, Qt::ControlModifier | Qt::ShiftModifier);
    QVERIFY(onScreen());
    // The keys' list (F1), in presentation fonts, fits the screen, its OK button too.
    bool listed = false;
    QTimer::singleShot(200, this, [&] {
        auto* dialog = m_window->findChild<QDialog*>("shortcutsDialog");
        if (dialog) {
            auto* ok = dialog->findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Ok);
            listed =
                screen.contains(dialog->frameGeometry()) && dialog->rect().contains(ok->geometry());
            dialog->accept();
        }
    });
    m_window->showShortcuts();
    QVERIFY(listed);
    m_window->activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(m_window));

    LessonPanel* lesson = m_window->lessonPanel();
    auto* answer = lesson->findChild<QLineEdit*>("answerEdit");
    auto* check = lesson->findChild<QPushButton*>("checkButton");
    // Every step of every lesson, by the clicker's key: the window never leaves the screen,
    // the whole narration and the prompt are in sight, the answer on the row of its buttons.
    QStringList seen, scrolled;
    for (int step = 0; step < 100; ++step) {
        const QString where = QString("%1 step %2")
                                  .arg(QFileInfo(lesson->path()).fileName())
                                  .arg(lesson->stepIndex() + 1);
        seen << where;
        QVERIFY2(onScreen(), qPrintable(where));
        // The lesson takes the height its words need, up to three quarters of the column; past
        // that (other fonts, longer words) the narration scrolls. The window settles this
        // after the step's layout: wait for it, however long a busy machine takes.
        const QScrollBar* bar = lesson->findChild<QTextBrowser*>("narration")->verticalScrollBar();
        const QDockWidget* below = m_window->shadingPanel();
        for (QDockWidget* panel : m_window->findChildren<QDockWidget*>())
            if (panel != lesson && panel->x() == lesson->x() && !panel->visibleRegion().isEmpty() &&
                panel->y() > lesson->y())
                below = panel;
        auto settled = [&] {
            const int column = lesson->height() + below->height();
            const bool whole = !bar->isVisible() || bar->maximum() == 0;
            const bool asMuchAsItMay = lesson->height() >= column * 3 / 4 - 2;
            return whole || asMuchAsItMay;
        };
        // What the window posted for itself (the fit, the layouts it asks for) is done first.
        for (int round = 0; round < 8; ++round) {
            QCoreApplication::sendPostedEvents();
            QCoreApplication::processEvents();
        }
        if (!QTest::qWaitFor(settled, 10000))
            scrolled << where + QString(" (%1 of %2, column %3)")
                                    .arg(lesson->height())
                                    .arg(lesson->wantedHeight())
                                    .arg(lesson->height() + below->height());
        if (answer->isVisible()) {
            QCOMPARE(answer->geometry().center().y(), check->geometry().center().y());
            QVERIFY(answer->width() >= 120);
        }
        if (lesson->path().endsWith("14-why-does-mine-look-wrong") &&
            lesson->stepIndex() + 1 == lesson->stepCount())
            break;
        QTest::keyClick(m_window, Qt::Key_PageDown);
    }
    seen.removeDuplicates();
    QCOMPARE(seen.size(), 95); // the 14 lessons' steps, each once
    QVERIFY2(scrolled.isEmpty(), qPrintable("the narration scrolls at " + scrolled.join(", ")));
    QTest::keyClick(m_window, Qt::Key_P, Qt::ControlModifier | Qt::ShiftModifier);
    QVERIFY(onScreen());
    // Back on a narrow column: the answer has a row of its own (lesson 4, step 2 asks).
    QVERIFY(m_window->openLesson(PIPESTEP_SOURCE_DIR "/lessons/04-fitting-the-window"));
    QTest::keyClick(m_window, Qt::Key_PageDown);
    QCOMPARE(lesson->stepIndex(), 1);
    QTRY_VERIFY(answer->isVisible() && answer->y() < check->y());

    // A course scene on the projector, no lesson: nothing is cut. Each combo box reads whole,
    // every tab title too (the bar scrolls instead), the ledger shows at least eight rows and
    // no cell of it or of the pixel's history ends in "...", and no stray tab bar is left over
    // the panels by the change of layout.
    m_window->closeLesson();
    QVERIFY(m_window->openScene(courseScene()));
    StepController& c = m_window->controller();
    c.goTo({Stage::ZBuffer, c.trace().visiblePolygons.back(), c.trace().height() / 2});
    m_window->setPresentation(false);
    const double normalSize = m_window->font().pointSizeF();
    m_window->setPresentation(true);
    QCoreApplication::processEvents();
    QVERIFY(m_window->font().pointSizeF() > normalSize);
    QVERIFY(onScreen());
    QStringList cut;
    // The step's label, its width fixed so that the timeline stays put, in the new font.
    auto* stepLabel = m_window->findChild<QLabel*>("stepLabel");
    if (stepLabel->fontMetrics().horizontalAdvance(stepLabel->text()) >
        stepLabel->contentsRect().width())
        cut << "the step label: " + stepLabel->text();
    c.runToEnd(); // every cell filled in
    const QPoint pixel(c.trace().width() / 2, c.trace().height() / 2);
    c.selectPixel(pixel);
    for (int round = 0; round < 8; ++round) {
        QCoreApplication::sendPostedEvents();
        QCoreApplication::processEvents();
    }
    auto combos = [&] {
        for (QComboBox* combo : m_window->findChildren<QComboBox*>())
            if (combo->isVisible() && combo->width() < combo->sizeHint().width())
                cut << QString("combo %1: %2 of %3 (in %4 wide)")
                           .arg(combo->currentText())
                           .arg(combo->width())
                           .arg(combo->sizeHint().width())
                           .arg(combo->parentWidget()->width());
    };
    combos();
    for (QTabBar* bar : m_window->findChildren<QTabBar*>(QString(), Qt::FindDirectChildrenOnly)) {
        if (!bar->isVisible())
            continue;
        if (bar->count() == 0)
            cut << QString("an empty tab bar at %1, %2").arg(bar->x()).arg(bar->y());
        if (bar->elideMode() != Qt::ElideNone)
            cut << QString("tab bar %1 elides").arg(bar->tabText(0));
    }
    // No cell in sight is cut: its text and the item's margins fit its column, and so does
    // every heading.
    auto cells = [&](QTableView* table, const QString& name) {
        const QFontMetrics metrics(table->font());
        const int top = std::max(0, table->rowAt(0));
        int bottom = table->rowAt(table->viewport()->height() - 1);
        if (bottom < 0)
            bottom = table->model()->rowCount() - 1;
        for (int col = 0; col < table->model()->columnCount(); ++col) {
            const QString heading = table->model()->headerData(col, Qt::Horizontal).toString();
            if (table->columnWidth(col) < table->horizontalHeader()->sectionSizeHint(col))
                cut << QString("%1 heading %2").arg(name, heading);
            for (int row = top; row <= bottom; ++row) {
                const QModelIndex index = table->model()->index(row, col);
                const QString text = index.data().toString();
                // In the cell's own font: the current row is bold.
                const QVariant font = index.data(Qt::FontRole);
                const QFontMetrics own =
                    font.canConvert<QFont>()
                        ? QFontMetrics(qvariant_cast<QFont>(font).resolve(table->font()))
                        : metrics;
                if (own.horizontalAdvance(text) + 6 > table->columnWidth(col))
                    cut << QString("%1 column %2, row %3: %4 in %5")
                               .arg(name, heading)
                               .arg(row)
                               .arg(text)
                               .arg(table->columnWidth(col));
            }
        }
    };
    for (QDockWidget* panel : {static_cast<QDockWidget*>(m_window->polygonsPanel()),
                               static_cast<QDockWidget*>(m_window->edgeListPanel()),
                               static_cast<QDockWidget*>(m_window->pixelPanel())}) {
        panel->raise();
        for (int round = 0; round < 4; ++round)
            QCoreApplication::processEvents();
        QTableView* table = panel->findChild<QTableView*>();
        QVERIFY(table->isVisible());
        combos();
        cells(table, panel->windowTitle());
        if (panel == m_window->polygonsPanel()) {
            const int rows = table->rowAt(table->viewport()->height() - 1) - table->rowAt(0);
            if (rows < 8)
                cut << QString("the ledger shows %1 rows").arg(rows);
        } else {
            QVERIFY(table->model()->rowCount() > 0); // the history of the chosen pixel
        }
    }
    cut.removeDuplicates();
    QVERIFY2(cut.isEmpty(), qPrintable(cut.join("\n")));
    m_window->setPresentation(false);
}

QTEST_MAIN(TestPresentation)
#include "tst_presentation.moc"
