// The debugger window driven as a user drives it: real widgets, keys, clicks and dialogs.
#include "edgelistpanel.h"
#include "expectedlocale.h"
#include "lessonpanel.h"
#include "lessonrun.h"
#include "mainwindow.h"
#include "matrixpanel.h"
#include "numbertext.h"
#include "pipelinepanel.h"
#include "pixelpanel.h"
#include "polygonspanel.h"
#include "quantity.h"
#include "rasterview.h"
#include "scenepanel.h"
#include "shadingbreakdown.h"
#include "shadingpanel.h"
#include "shortcutsdialog.h"
#include "viewportpanel.h"

#include <QAbstractItemView>
#include <QApplication>
#include <QCheckBox>
#include <QClipboard>
#include <QComboBox>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QGroupBox>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QListView>
#include <QMenuBar>
#include <QMessageBox>
#include <QPushButton>
#include <QRegularExpression>
#include <QScreen>
#include <QScrollBar>
#include <QSemaphore>
#include <QSettings>
#include <QSignalSpy>
#include <QSlider>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTabBar>
#include <QTableView>
#include <QTemporaryDir>
#include <QTest>
#include <QTextBrowser>
#include <QTextEdit>
#include <QThreadPool>
#include <QTimer>

using namespace pipestep;

namespace {

// The scene most tests open: the repository's own, so every checkout tests the same thing.
QString courseScene()
{
    return QStringLiteral(PIPESTEP_SOURCE_DIR "/lessons/08-z-buffer/blocks.txt");
}

QString n4(float v)
{
    return QString::fromStdString(fixedText(v, 4));
}

// What a student can read on the window: every visible text, tooltip and table cell (all rows:
// a table scrolls), the viewport's readout and its labels, each with where it is. Not the
// lesson's own words, which pose the questions, nor what is under a "Predict first" cover.
struct OnScreen {
    QString where;
    QString text;
};

bool underACover(QWidget* widget)
{
    for (QWidget* w = widget; w; w = w->parentWidget())
        if (auto* dock = qobject_cast<QDockWidget*>(w)) {
            auto* sheet =
                dock->widget()->findChild<QWidget*>("answerCover", Qt::FindDirectChildrenOnly);
            return sheet && sheet->isVisible();
        }
    return false;
}

QList<OnScreen> everythingOnScreen(MainWindow* window)
{
    QList<OnScreen> seen;
    for (QWidget* w : window->findChildren<QWidget*>()) {
        if (!w->isVisible() || w->visibleRegion().isEmpty() || underACover(w))
            continue;
        bool inLesson = false;
        for (QWidget* up = w; up; up = up->parentWidget())
            inLesson |= up == window->lessonPanel();
        if (inLesson)
            continue;
        const QString where =
            w->objectName().isEmpty() ? w->metaObject()->className() : w->objectName();
        if (!w->toolTip().isEmpty())
            seen << OnScreen{where + " tooltip", w->toolTip()};
        if (auto* label = qobject_cast<QLabel*>(w))
            seen << OnScreen{where, label->text()};
        else if (auto* edit = qobject_cast<QTextEdit*>(w))
            seen << OnScreen{where, edit->toPlainText()};
        else if (auto* view = qobject_cast<QAbstractItemView*>(w)) {
            QAbstractItemModel* model = view->model();
            for (int r = 0; model && r < model->rowCount(); ++r)
                for (int c = 0; c < model->columnCount(); ++c)
                    for (int role : {int(Qt::DisplayRole), int(Qt::ToolTipRole)})
                        seen << OnScreen{QStringLiteral("%1 row %2 %3")
                                             .arg(where)
                                             .arg(r)
                                             .arg(model->headerData(c, Qt::Horizontal).toString()),
                                         model->index(r, c).data(role).toString()};
        } else if (auto* raster = qobject_cast<RasterView*>(w)) {
            raster->repaint();
            for (const QString& label : raster->labelsShown())
                seen << OnScreen{where + " label", label};
        }
    }
    return seen;
}

// The numbers a text writes, with the decimals each is written to.
QList<std::pair<double, int>> numbersIn(const QString& text)
{
    static const QRegularExpression number(QStringLiteral("(?<![\\w.])-?\\d+(?:\\.(\\d+))?"));
    QList<std::pair<double, int>> numbers;
    for (auto it = number.globalMatch(text); it.hasNext();) {
        const auto match = it.next();
        numbers << std::pair{match.captured(0).toDouble(), int(match.captured(1).size())};
    }
    return numbers;
}

// How many significant digits a value has: 0.8742 four, 285 three, 50 and 0.8 one.
int significantDigits(double value)
{
    QString digits = QString::fromStdString(numberText(std::abs(value))).remove('.');
    while (digits.startsWith('0'))
        digits.remove(0, 1);
    while (digits.endsWith('0'))
        digits.chop(1);
    return static_cast<int>(digits.size());
}

// Whether a number written to `decimals` is `value`, for a value of at least `digits`
// significant digits (a round number like 1 or 50 is everywhere; 0.8742 is an answer).
bool writes(std::pair<double, int> number, double value, int digits)
{
    const auto [shown, decimals] = number;
    if (std::abs(shown - value) > 0.5 * std::pow(10.0, -decimals) + 1e-9)
        return false;
    if (significantDigits(value) < digits)
        return false;
    // Written to fewer digits than the value has, it must still show `digits` of them.
    const double magnitude = std::abs(value) < 1 ? 0 : std::floor(std::log10(std::abs(value))) + 1;
    return magnitude + decimals >= digits;
}

} // namespace

class TestMainWindow : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    void init();
    void cleanup();
    void opensACourseScene();
    void stepsWithTheKeys();
    void pipelinePanelShowsTheTrace();
    void polygonsPanelShowsTheTrace();
    void selectingARowSelectsThePolygonEverywhere();
    void shadingPanelShowsTheTrace();
    void edgeListPanelFollowsTheScanline();
    void editingAnOperationChangesTheCombinedMatrix();
    void eachPanelShowsOnlyItsStep();
    void numbersAreTheLecturesInAnyLocale();
    void clickingAPixelShowsItsHistory();
    void aWriteOfAPixelLeadsToItsStep();
    void emptyPixelsAreUnmistakableAtAnyZoom();
    void exportFromTheGui();
    void aFailedExportLeavesTheEarlierSnapshot();
    void exportThroughTheDialog();
    void badFileKeepsTheOldScene();
    void changingASettingKeepsTheStep();
    void undoingASettingComesBackToTheStep();
    void everyEditCanBeUndone();
    void aDragWritesOverTheRunBefore();
    void keysWorkWhateverHasFocus();
    void theKeysListedAreTheActionsKeys();
    void timelineScrubs();
    void timelineStaysPutAsTheStepChanges();
    void matrixPanelKeepsItsPlace();
    void lessonSteppingNeedsALesson();
    void aRunTooLargeIsRefusedAndTheOldOneStays();
    void aBigTraceShowsItsSizeInTheStatusBar();
    void bigRunsGoToAWorkerAndCanBeCancelled();
    void largeFilesAreReadOnAWorker();
    void presentationModeScalesTheFonts();
    void presentationGivesAnOpenLessonItsOwnPlace();
    void quittingInPresentationKeepsTheNormalLayout();
    void onAProjector();
    void recentFilesAreRemembered();
    void lessonPanelStepsTheDebugger();
    void lessonBringsItsPanelForward();
    void noAnswerIsOnScreenBeforeItIsGiven();
    void openingASceneLeavesTheLesson();
    void settingsComeBackAfterALesson();
    void lessonHandoutFromTheMenu();
    void firstStartOpensLessonOne();

private:
    QTemporaryDir m_settings;
    MainWindow* m_window = nullptr;
};

void TestMainWindow::initTestCase()
{
    const QString locale = expectedLocaleProblem();
    QVERIFY2(locale.isEmpty(), qPrintable(locale));
    // Settings of this test only, nowhere near a user's: ctest gives the run a home of its own
    // (the file dialogs write there), and Qt's test mode keeps its paths apart.
    const QByteArray home = qgetenv("PIPESTEP_TEST_HOME");
    if (!home.isEmpty())
        QCOMPARE(QDir::homePath(), QString::fromLocal8Bit(home));
    QStandardPaths::setTestModeEnabled(true);
    QSettings::setDefaultFormat(QSettings::IniFormat);
    QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, m_settings.path());
    QApplication::setOrganizationName("PipeStepTest");
    QApplication::setApplicationName("PipeStepTest");
}

void TestMainWindow::init()
{
    QSettings().clear();
    m_window = new MainWindow;
    m_window->resize(1400, 900);
    m_window->show();
    QVERIFY(QTest::qWaitForWindowExposed(m_window));
    m_window->activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(m_window));
    QVERIFY(m_window->openScene(courseScene()));
}

void TestMainWindow::cleanup()
{
    delete m_window;
    m_window = nullptr;
}

void TestMainWindow::opensACourseScene()
{
    StepController& c = m_window->controller();
    QVERIFY(c.hasTrace());
    QVERIFY(c.scene().polygons.size() >= 24);
    QCOMPARE(c.index(), int64_t(0));
    QVERIFY(m_window->windowTitle().startsWith(QFileInfo(courseScene()).fileName()));
    auto* label = m_window->findChild<QLabel*>("stepLabel");
    QVERIFY2(label->text().startsWith("step 1 of "), qPrintable(label->text()));
}

void TestMainWindow::stepsWithTheKeys()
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

void TestMainWindow::pipelinePanelShowsTheTrace()
{
    StepController& c = m_window->controller();
    const Trace& t = c.trace();
    PipelineModel& model = m_window->pipelinePanel()->model();
    QCOMPARE(model.index(PipelineModel::CullRow, 1).data().toString(), QString("(still to come)"));
    c.goTo({Stage::Cull});
    const QString cull = model.index(PipelineModel::CullRow, 1).data().toString();
    QCOMPARE(cull, QString("%1 polygons: %2 culled, %3 degenerate, %4 clipped, %5 visible")
                       .arg(t.polygonCount())
                       .arg(t.statusCount(PolygonStatus::Culled))
                       .arg(t.statusCount(PolygonStatus::Degenerate))
                       .arg(t.statusCount(PolygonStatus::Clipped))
                       .arg(t.statusCount(PolygonStatus::Visible)));
    // Clicking a stage takes the cursor there; the stage is then marked.
    auto* stages = m_window->pipelinePanel()->findChild<QTableView*>("stageTable");
    const QModelIndex fit = model.index(PipelineModel::FitRow, 0);
    QTest::mouseClick(stages->viewport(), Qt::LeftButton, {}, stages->visualRect(fit).center());
    QCOMPARE(c.step().stage, Stage::Fit);
    QVERIFY(fit.data(Qt::FontRole).value<QFont>().bold());
    // And a polygon in stage 4's order, which the Cull step decides.
    auto* order = m_window->pipelinePanel()->findChild<QListView*>("orderList");
    QCOMPARE(order->model()->rowCount(), 0);
    c.goTo({Stage::Cull});
    QCOMPARE(order->model()->rowCount(), static_cast<int>(t.visiblePolygons.size()));
    const QModelIndex second = order->model()->index(1, 0);
    QTest::mouseClick(order->viewport(), Qt::LeftButton, {}, order->visualRect(second).center());
    QCOMPARE(c.step(), (Step{Stage::Shade, t.visiblePolygons[1]}));
    QVERIFY(second.data(Qt::FontRole).value<QFont>().bold());
}

void TestMainWindow::polygonsPanelShowsTheTrace()
{
    m_window->controller().runToEnd(); // everything known
    const Trace& t = m_window->controller().trace();
    auto* table = m_window->polygonsPanel()->findChild<QTableView*>("polygonTable");
    QAbstractItemModel* shown = table->model();
    QCOMPARE(shown->rowCount(), t.polygonCount());
    const int p = t.visiblePolygons[0];
    const int row = m_window->polygonsPanel()
                        ->proxy()
                        .mapFromSource(m_window->polygonsPanel()->model().index(p, 0))
                        .row();
    const PolygonTableModel& model = m_window->polygonsPanel()->model();
    QCOMPARE(shown->index(row, PolygonTableModel::Status).data().toString(), QString("visible"));
    QCOMPARE(shown->index(row, PolygonTableModel::Nx).data().toString(),
             n4(t.polygons[p].unitNormal().x));
    QCOMPARE(shown->index(row, PolygonTableModel::FirstCosine).data().toString(),
             n4(t.cosine(p, 0)));
    QCOMPARE(shown->index(row, model.colourColumn() + 2).data().toString(),
             n4(t.polygons[p].colour.b));
    QCOMPARE(shown->index(row, model.keptColumn()).data().toUInt(), t.polygons[p].pixelsFinal);
    // Filter to the culled ones.
    auto* filter = m_window->polygonsPanel()->findChild<QComboBox*>("statusFilter");
    filter->setCurrentIndex(2);
    QCOMPARE(shown->rowCount(), t.statusCount(PolygonStatus::Culled));
    for (int r = 0; r < shown->rowCount(); ++r)
        QCOMPARE(shown->index(r, PolygonTableModel::Status).data().toString(), QString("culled"));
    // Copy as CSV: a header and one line per row shown.
    auto* copy = m_window->polygonsPanel()->findChild<QPushButton*>("copyButton");
    table->clearSelection();
    QTest::mouseClick(copy, Qt::LeftButton);
    const QStringList lines = QApplication::clipboard()->text().trimmed().split('\n');
    QCOMPARE(lines.size(), 1 + t.statusCount(PolygonStatus::Culled));
    QVERIFY(lines[0].startsWith("polygon,status,nx,ny,nz,cos"));
    QVERIFY2(lines[1].contains(",culled,"), qPrintable(lines[1]));
    // Every row, unsorted: the very bytes of the snapshot's polygons.csv at this step.
    filter->setCurrentIndex(0);
    QTest::mouseClick(copy, Qt::LeftButton);
    QTemporaryDir folder;
    QVERIFY(m_window->exportSnapshotTo(folder.path()));
    QFile file(folder.filePath("polygons.csv"));
    QVERIFY(file.open(QIODevice::ReadOnly));
    QCOMPARE(QApplication::clipboard()->text().toUtf8(), file.readAll());
}

void TestMainWindow::selectingARowSelectsThePolygonEverywhere()
{
    StepController& c = m_window->controller();
    c.runToEnd();
    const int p = c.trace().visiblePolygons[2];
    auto* table = m_window->polygonsPanel()->findChild<QTableView*>("polygonTable");
    const QModelIndex row = m_window->polygonsPanel()->proxy().mapFromSource(
        m_window->polygonsPanel()->model().index(p, 0));
    table->scrollTo(row);
    QTest::mouseClick(table->viewport(), Qt::LeftButton, {}, table->visualRect(row).center());
    QCOMPARE(c.selectedPolygon(), p);
    QVERIFY(m_window->shadingPanel()->text().contains(QString("Polygon %1").arg(p)));
    QVERIFY(m_window->edgeListPanel()->heading().startsWith(QString("Polygon %1:").arg(p)));
}

void TestMainWindow::shadingPanelShowsTheTrace()
{
    StepController& c = m_window->controller();
    const int p = c.trace().visiblePolygons[0];
    c.goTo({Stage::Shade, p});
    const QString text = m_window->shadingPanel()->text();
    const ShadingBreakdown b = shadingBreakdown(c.trace(), p);
    const PolygonRecord& r = c.trace().polygons[p];
    QVERIFY(text.contains(QString("Polygon %1").arg(p)));
    QVERIFY(text.contains(n4(r.unitNormal().x)));
    QVERIFY(text.contains(n4(c.trace().cosine(p, 0))));
    for (int ch = 0; ch < 3; ++ch) {
        QVERIFY2(text.contains(n4(r.colour[ch])), qPrintable(text));
        QVERIFY(text.contains(n4(b.unclamped[ch])));
    }
    QCOMPARE(text.contains("(clamped)"), b.clamped[0] || b.clamped[1] || b.clamped[2]);
    // A culled polygon is not shaded.
    for (int q = 0; q < c.trace().polygonCount(); ++q)
        if (c.trace().polygons[q].status == PolygonStatus::Culled) {
            c.selectPolygon(q);
            QVERIFY(m_window->shadingPanel()->text().contains("Only visible polygons are shaded"));
            break;
        }
}

void TestMainWindow::edgeListPanelFollowsTheScanline()
{
    StepController& c = m_window->controller();
    const Trace& t = c.trace();
    int p = -1;
    for (int q : t.visiblePolygons)
        if (t.polygons[q].rowCount >= 3) {
            p = q;
            break;
        }
    QVERIFY(p >= 0);
    const int y = t.polygons[p].firstRow + 1;
    c.goTo({Stage::ZBuffer, p, y});
    EdgeListModel& model = m_window->edgeListPanel()->model();
    const std::vector<EdgeRow> rows = c.cursor().edgeList(p);
    QCOMPARE(model.rowCount(), static_cast<int>(rows.size()));
    QCOMPARE(model.index(1, EdgeListModel::Y).data().toInt(), y);
    QCOMPARE(model.index(1, EdgeListModel::XLeft).data().toString(), n4(rows[1].xL));
    QCOMPARE(model.index(1, EdgeListModel::ZRight).data().toString(), n4(rows[1].zR));
    QVERIFY(model.index(1, 0).data(Qt::BackgroundRole).isValid());
    QVERIFY(m_window->edgeListPanel()->heading().contains(QString("scanline %1").arg(y)));
    // The row being drawn, worked out under the table: its crossings are the row's, its span
    // the pixels counted.
    auto* working = m_window->edgeListPanel()->findChild<QTextBrowser*>("working");
    const QString worked = working->toPlainText();
    QVERIFY2(worked.contains(QString("Scanline %1, centre y + 0.5 = %2").arg(y).arg(n4(y + 0.5))),
             qPrintable(worked));
    QVERIFY(worked.contains(") = " + n4(rows[1].xL) + ", z = "));
    QVERIFY(worked.contains(") = " + n4(rows[1].zR)));
    const PixelSpan span = coveredPixels(rows[1], t.width());
    QVERIFY2(
        worked.contains(
            QString("x = %1 to %2, %3 pixel").arg(span.first).arg(span.end - 1).arg(span.count())),
        qPrintable(worked));
    c.goTo({Stage::EdgeList, p}); // no row is being drawn: nothing worked out
    QVERIFY(working->isHidden());

    // A late row of a tall polygon, stepped to while the panel was behind another tab: raised,
    // the panel shows that row.
    int tall = t.visiblePolygons.front();
    for (int q : t.visiblePolygons)
        if (t.polygons[q].rowCount > t.polygons[tall].rowCount)
            tall = q;
    m_window->shadingPanel()->raise();
    QTRY_VERIFY(m_window->edgeListPanel()->visibleRegion().isEmpty());
    const int late = t.polygons[tall].firstRow + t.polygons[tall].rowCount - 2;
    c.goTo({Stage::ZBuffer, tall, late});
    m_window->edgeListPanel()->raise();
    auto* table = m_window->edgeListPanel()->findChild<QTableView*>("edgeTable");
    QTRY_VERIFY(table->isVisible());
    QVERIFY(t.polygons[tall].rowCount * table->rowHeight(0) > 2 * table->viewport()->height());
    QTRY_VERIFY(table->viewport()->rect().contains(
        table->visualRect(model.index(model.rowOf(late), 0)).center()));
}

void TestMainWindow::editingAnOperationChangesTheCombinedMatrix()
{
    // Through the real table: add translate, type 100 into x; then add rotate-x 90. With fit off
    // the combined matrix is Rx(90) T(100, 0, 0): top row (1, 0, 0, 100).
    StepController& c = m_window->controller();
    c.runToEnd();
    Settings noFit = c.settings();
    noFit.fit = false;
    c.setSettings(noFit);
    MatrixPanel* panel = m_window->matrixPanel();
    panel->show();
    panel->raise();
    OperationTableModel& model = panel->model();
    model.addOperation(OperationKind::Translate);
    QCOMPARE(c.settings().operations.size(), size_t(1));
    auto* table = panel->findChild<QTableView*>("operationTable");
    const QModelIndex x = table->model()->index(0, OperationTableModel::X);
    table->setCurrentIndex(x);
    table->edit(x);
    QWidget* editor = QApplication::focusWidget();
    QVERIFY(editor);
    QTest::keyClick(editor, Qt::Key_A, Qt::ControlModifier);
    QTest::keyClicks(editor, "100");
    QTest::keyClick(editor, Qt::Key_Return); // the delegate commits on the next loop
    QTRY_COMPARE(c.settings().operations[0].amount, glm::dvec3(100, 0, 0));
    model.addOperation(OperationKind::RotateX);
    QVERIFY(model.setData(model.index(1, OperationTableModel::Degrees), 90));
    const glm::dmat4& m = c.trace().combined;
    QCOMPARE(m[3][0], 100.0f); // row 0, column 3
    QCOMPARE(m[0][0], 1.0f);
    QVERIFY(std::abs(m[1][2] - 1.0f) < 1e-6f); // row 2, column 1: sin 90
    QVERIFY(panel->text().contains("Op 1: translate 100, 0, 0"));
    QVERIFY(panel->text().contains("Op 2: rotate-x 90"));
    QVERIFY(panel->text().contains("M = F V Op2 Op1"));
    // The vertex multiplied out ends in the trace's screen vertex.
    const int p = c.selectedPolygon() >= 0 ? c.selectedPolygon() : 0;
    const glm::dvec3 v = c.trace().screenVertex(p, 0);
    QVERIFY(panel->text().contains(QString("= %1").arg(n4(v.x))));
}

void TestMainWindow::eachPanelShowsOnlyItsStep()
{
    // A debugger shows the state at the cursor: at each step, nothing a later one makes.
    StepController& c = m_window->controller();
    const Trace& t = c.trace();
    const PolygonTableModel& ledger = m_window->polygonsPanel()->model();
    PipelineModel& stages = m_window->pipelinePanel()->model();
    const int first = t.visiblePolygons[0], second = t.visiblePolygons[1];
    // A pixel the second polygon writes and keeps.
    int pixel = -1;
    for (size_t i = 0; i < t.finalBuffers.pixelCount() && pixel < 0; ++i)
        if (t.finalBuffers.owner[i] == second)
            pixel = static_cast<int>(i);
    QVERIFY(pixel >= 0);
    const QPoint at(pixel % t.width(), pixel / t.width());
    RasterView* view = m_window->viewportPanel()->views().first();
    auto readout = [&] {
        emit view->pixelHovered(at);
        return m_window->viewportPanel()->findChild<QLabel*>("readout")->text();
    };
    c.selectPolygon(first);

    c.reset(); // Input
    QVERIFY(ledger.index(first, PolygonTableModel::Status).data().isNull());
    QVERIFY(ledger.index(first, PolygonTableModel::Nz).data().isNull());
    QCOMPARE(stages.index(PipelineModel::TransformRow, 1).data().toString(),
             QString("(still to come)"));
    QVERIFY(m_window->matrixPanel()->text().contains("no matrix is made yet"));
    QVERIFY(m_window->shadingPanel()->text().contains("has not run yet"));
    QVERIFY(m_window->edgeListPanel()->heading().contains("still to come"));
    QVERIFY(readout().contains("empty"));
    const QAbstractItemModel& order = m_window->pipelinePanel()->drawOrder();
    QCOMPARE(order.rowCount(), 0);

    c.goTo({Stage::Transform});
    QVERIFY(m_window->matrixPanel()->text().contains("V = Rx"));
    QVERIFY(!m_window->matrixPanel()->text().contains("F, fit to the"));
    QVERIFY(m_window->matrixPanel()->text().contains("come at step 3 (Fit)"));
    QCOMPARE(stages.index(PipelineModel::FitRow, 1).data().toString(), QString("(still to come)"));

    c.goTo({Stage::Cull});
    QCOMPARE(ledger.index(first, PolygonTableModel::Status).data().toString(), QString("visible"));
    QVERIFY(ledger.index(first, PolygonTableModel::FirstCosine).data().isNull());
    QVERIFY(m_window->shadingPanel()->text().contains("no cosine or colour yet"));
    QVERIFY(!m_window->shadingPanel()->text().contains("cos = n^ . d^"));
    QVERIFY(m_window->edgeListPanel()->heading().contains("not yet at this step"));

    // The first polygon shaded, the second not yet; its pixels not written yet either.
    c.goTo({Stage::Shade, first});
    QVERIFY(!ledger.index(first, PolygonTableModel::FirstCosine).data().isNull());
    QVERIFY(ledger.index(second, PolygonTableModel::FirstCosine).data().isNull());
    QVERIFY(ledger.index(second, ledger.colourColumn()).data().isNull());
    QVERIFY(m_window->shadingPanel()->text().contains("cos = n^ . d^"));
    c.selectPolygon(second);
    QVERIFY(m_window->shadingPanel()->text().contains("no cosine or colour yet"));
    QCOMPARE(ledger.index(second, ledger.drawnColumn()).data().toInt(), 0);
    QVERIFY(readout().contains("empty"));
    QVERIFY(!readout().contains(QString("polygon %1").arg(second)));
    QCOMPARE(order.index(1, 0).data().toString(), QString("polygon %1: still to come").arg(second));

    // The second polygon drawn whole: its pixel shows it; the ledger counts as of the step.
    c.goTo({Stage::ZBuffer, second, -1});
    QVERIFY(readout().contains(QString("polygon %1").arg(second)));
    QCOMPARE(ledger.index(second, ledger.drawnColumn()).data().toUInt(),
             t.polygons[second].pixelsDrawn);
    QCOMPARE(stages.index(PipelineModel::ImageRow, 1).data().toString(),
             QString("(still to come)"));
    QVERIFY(order.index(1, 0).data().toString().endsWith(
        QString("%1 pixels drawn so far").arg(t.polygons[second].pixelsDrawn)));
    c.runToEnd();
    QVERIFY(order.index(1, 0).data().toString().endsWith(QString("%1 pixels drawn, %2 kept")
                                                             .arg(t.polygons[second].pixelsDrawn)
                                                             .arg(t.polygons[second].pixelsFinal)));
    QCOMPARE(ledger.index(second, ledger.keptColumn()).data().toUInt(),
             t.polygons[second].pixelsFinal);
    QVERIFY(stages.index(PipelineModel::ImageRow, 1).data().toString().contains("pixels drawn"));
}

void TestMainWindow::numbersAreTheLecturesInAnyLocale()
{
    // Run again under de_DE.UTF-8 too (ctest's mainwindow-de_DE): the spin boxes, tables and
    // workings write '.', and a typed "0,25" in a cell of one number is 0.25.
    StepController& c = m_window->controller();
    c.seek(c.stepCount() - 1);
    QCOMPARE(m_window->scenePanel()->findChild<QDoubleSpinBox*>("ambientRed")->text(),
             QString("0.500"));
    QCOMPARE(m_window->scenePanel()->findChild<QDoubleSpinBox*>("pitchSpin")->text(),
             QString("0.0°"));
    static const QRegularExpression decimalComma(QStringLiteral("\\d,\\d"));
    c.selectPolygon(0);
    for (const QString& text : {m_window->shadingPanel()->text(), m_window->matrixPanel()->text()})
        QVERIFY2(!decimalComma.match(text).hasMatch(), qPrintable(text));
    PolygonTableModel& ledger = m_window->polygonsPanel()->model();
    QVERIFY(ledger.index(0, PolygonTableModel::Nx).data().toString().contains('.'));
    OperationTableModel& operations = m_window->matrixPanel()->model();
    operations.addOperation(OperationKind::Scale);
    QVERIFY(operations.setData(operations.index(0, OperationTableModel::X), "0,25"));
    QCOMPARE(c.settings().operations[0].amount, glm::dvec3(0.25, 1, 1));
    QVERIFY(!operations.setData(operations.index(0, OperationTableModel::Y), "1,000,000"));
    // The same in a spin box: "0,25" typed is 0.25, shown as 0.250.
    auto* ambient = m_window->scenePanel()->findChild<QDoubleSpinBox*>("ambientRed");
    m_window->scenePanel()->show();
    m_window->scenePanel()->raise();
    QTRY_VERIFY(ambient->isVisible());
    ambient->setFocus();
    ambient->selectAll();
    QTest::keyClicks(ambient, "0,25");
    QTest::keyClick(ambient, Qt::Key_Return);
    QTRY_COMPARE(c.settings().ambient.r, 0.25);
    QCOMPARE(ambient->text(), QString("0.250"));
}

void TestMainWindow::clickingAPixelShowsItsHistory()
{
    StepController& c = m_window->controller();
    c.runToEnd();
    // A pixel some polygon owns: the middle of the first visible polygon's middle row.
    const Trace& t = c.trace();
    QPoint pixel(-1, -1);
    for (size_t i = 0; i < t.finalBuffers.pixelCount() && pixel.x() < 0; i += 97)
        if (t.finalBuffers.owner[i] >= 0)
            pixel = QPoint(static_cast<int>(i % t.width()), static_cast<int>(i / t.width()));
    QVERIFY(pixel.x() >= 0);
    // The image alone, at one screen pixel a pixel or more, so a click hits one pixel.
    m_window->viewportPanel()->setViewChoice(0);
    RasterView* view = m_window->viewportPanel()->views()[0];
    QVERIFY(view->isVisible());
    view->setView(2.0, QPointF(pixel) + QPointF(0.5, 0.5), false);
    const QPoint at = view->toWidget(QPointF(pixel) + QPointF(0.5, 0.5)).toPoint();
    QTest::mouseClick(view, Qt::LeftButton, {}, at);
    QCOMPARE(c.selectedPixel(), std::optional<QPoint>(pixel));
    const PixelHistory expected = c.cursor().pixelHistory(pixel.x(), pixel.y());
    PixelHistoryModel& model = m_window->pixelPanel()->model();
    QCOMPARE(model.rowCount(), static_cast<int>(expected.attempts.size()));
    QCOMPARE(model.history().winner, expected.winner);
    const int owner = t.finalBuffers.owner[pixel.y() * t.width() + pixel.x()];
    QCOMPARE(model.index(expected.winner, PixelHistoryModel::Polygon).data().toInt(), owner);
    QVERIFY(m_window->pixelPanel()->heading().contains(QString("it shows polygon %1").arg(owner)));
    // Back at the start, nothing has been drawn there yet.
    c.reset();
    QCOMPARE(model.rowCount(), 0);
}

void TestMainWindow::aWriteOfAPixelLeadsToItsStep()
{
    // A pixel more than one polygon wrote: clicked, its owner is the ledger's selected row;
    // a write double-clicked in its history goes to that write's step, its polygon selected.
    StepController& c = m_window->controller();
    c.runToEnd();
    const Trace& t = c.trace();
    QPoint pixel(-1, -1);
    for (size_t i = 0; i < t.finalBuffers.pixelCount() && pixel.x() < 0; ++i) {
        const QPoint p(static_cast<int>(i % t.width()), static_cast<int>(i / t.width()));
        const PixelHistory h = c.cursor().pixelHistory(p.x(), p.y());
        if (h.attempts.size() >= 2 && h.winner > 0 &&
            h.attempts[0].polygon != h.attempts[h.winner].polygon)
            pixel = p;
    }
    QVERIFY(pixel.x() >= 0);
    const PixelHistory history = c.cursor().pixelHistory(pixel.x(), pixel.y());
    const int owner = t.finalBuffers.owner[pixel.y() * t.width() + pixel.x()];
    QCOMPARE(history.attempts[history.winner].polygon, owner);
    m_window->viewportPanel()->setViewChoice(0);
    RasterView* view = m_window->viewportPanel()->views()[0];
    view->setView(2.0, QPointF(pixel) + QPointF(0.5, 0.5), false);
    QTest::mouseClick(view, Qt::LeftButton, {},
                      view->toWidget(QPointF(pixel) + QPointF(0.5, 0.5)).toPoint());
    QCOMPARE(c.selectedPolygon(), owner);
    auto* ledger = m_window->polygonsPanel()->findChild<QTableView*>("polygonTable");
    const QModelIndex current =
        m_window->polygonsPanel()->proxy().mapToSource(ledger->currentIndex());
    QCOMPARE(current.row(), owner);

    auto* table = m_window->pixelPanel()->findChild<QTableView*>("historyTable");
    QTRY_VERIFY(table->isVisible());
    const int first = history.attempts[0].polygon;
    const QRect cell = table->visualRect(table->model()->index(0, 0));
    // A double-click as a mouse makes it: a press and release, then the second press.
    QTest::mouseClick(table->viewport(), Qt::LeftButton, {}, cell.center());
    QTest::mouseDClick(table->viewport(), Qt::LeftButton, {}, cell.center());
    QCOMPARE(c.step().stage, Stage::ZBuffer);
    QCOMPARE(c.step().polygon, first);
    QCOMPARE(c.step().scanline, pixel.y());
    QCOMPARE(c.selectedPolygon(), first);
    // At that write the pixel holds the first polygon, and its history ends there.
    QCOMPARE(m_window->pixelPanel()->model().rowCount(), 1);
    QCOMPARE(c.cursor().buffers().owner[pixel.y() * t.width() + pixel.x()], first);
}

void TestMainWindow::emptyPixelsAreUnmistakableAtAnyZoom()
{
    // Lesson 8's 12 x 12 window in the depth view, from 1 to 60 screen pixels a window pixel:
    // once a pixel is two screen pixels or more, an empty one shows both squares of the
    // checkerboard and a drawn one a single colour, so neither is taken for the other.
    QVERIFY(m_window->openLesson(PIPESTEP_SOURCE_DIR "/lessons/08-z-buffer"));
    StepController& c = m_window->controller();
    QCOMPARE(c.trace().width(), 12);
    c.runToEnd();
    c.selectPolygon(-1);
    const FrameBuffer& buffers = c.trace().finalBuffers;
    RasterView view;
    view.setController(&c);
    view.setMode(RasterView::Mode::Depth);
    view.resize(900, 900);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    int empty = 0, drawn = 0;
    QStringList wrong;
    for (double zoom : {1, 2, 3, 4, 8, 16, 24, 40, 60}) {
        view.setView(zoom, QPointF(6, 6), false);
        const QImage shot = view.grab().toImage();
        for (int y = 0; y < 12; ++y)
            for (int x = 0; x < 12; ++x) {
                // The pixel's square on the screen; from 8 on, less its edges (the grid lines).
                const int grid = zoom >= 8 ? 1 : 0;
                const QRect square =
                    QRectF(view.toWidget(QPointF(x, y)), view.toWidget(QPointF(x + 1, y + 1)))
                        .toRect()
                        .adjusted(grid, grid, -grid, -grid)
                        .intersected(shot.rect());
                if (square.isEmpty() || zoom < 2)
                    continue;
                QSet<QRgb> colours;
                for (int sy = square.top(); sy <= square.bottom(); ++sy)
                    for (int sx = square.left(); sx <= square.right(); ++sx)
                        colours.insert(shot.pixel(sx, sy));
                const bool isEmpty = std::isinf(buffers.depth[y * 12 + x]);
                (isEmpty ? empty : drawn) += 1;
                if (isEmpty ? colours.size() < 2 : colours.size() != 1)
                    wrong << QString("zoom %1, pixel (%2, %3): %4, %5 colours")
                                 .arg(zoom)
                                 .arg(x)
                                 .arg(y)
                                 .arg(isEmpty ? "empty" : "drawn")
                                 .arg(colours.size());
            }
    }
    QVERIFY(empty > 0 && drawn > 0);
    QVERIFY2(wrong.isEmpty(), qPrintable(wrong.mid(0, 20).join("\n")));
}

void TestMainWindow::exportFromTheGui()
{
    StepController& c = m_window->controller();
    c.goTo({Stage::ZBuffer, c.trace().visiblePolygons[0], -1});
    // The panels go out as clean documents, whether or not they are in front.
    m_window->matrixPanel()->raise();
    QTRY_VERIFY(m_window->shadingPanel()->visibleRegion().isEmpty() ||
                m_window->edgeListPanel()->visibleRegion().isEmpty());
    QTemporaryDir folder;
    QVERIFY(m_window->exportSnapshotTo(folder.path()));
    for (const char* name :
         {"manifest.json", "matrix.json", "vertices.csv", "polygons.csv", "depth.npy", "owner.npy",
          "image.png", "zbuffer.png", "panel-scene.png", "panel-shading.png", "panel-matrix.png",
          "panel-edge-list.png", "panel-pipeline.png", "panel-polygons.png"})
        QVERIFY2(QFileInfo::exists(folder.filePath(name)), name);
    QFile manifest(folder.filePath("manifest.json"));
    QVERIFY(manifest.open(QIODevice::ReadOnly));
    const QByteArray json = manifest.readAll();
    QVERIFY(json.contains("\"stage\": \"z-buffer\""));
    QVERIFY(json.contains(QByteArray("\"polygon\": ") +
                          QByteArray::number(c.trace().visiblePolygons[0])));
    // Drawn on white from what they show, not grabbed from the window.
    for (const char* name : {"panel-shading.png", "panel-edge-list.png", "panel-polygons.png"}) {
        const QImage image(folder.filePath(name));
        QVERIFY2(image.height() > 60 && image.pixel(2, 2) == qRgb(255, 255, 255), name);
    }
    QVERIFY(QImage(folder.filePath("panel-scene.png")).width() > 100);
}

void TestMainWindow::aFailedExportLeavesTheEarlierSnapshot()
{
    // An export into a folder that holds an earlier one, failing part way (a folder where a
    // file goes): the dialog says why, and the folder holds the earlier snapshot, byte for byte.
    StepController& c = m_window->controller();
    c.goTo({Stage::Cull});
    QTemporaryDir folder;
    QVERIFY(m_window->exportSnapshotTo(folder.path()));
    QMap<QString, QByteArray> before;
    for (const QString& name : QDir(folder.path()).entryList(QDir::Files)) {
        QFile file(folder.filePath(name));
        QVERIFY(file.open(QIODevice::ReadOnly));
        before[name] = file.readAll();
    }
    QVERIFY(QFile::remove(folder.filePath("panel-pipeline.png")));
    QVERIFY(QDir(folder.path()).mkdir("panel-pipeline.png"));
    before.remove("panel-pipeline.png");
    c.runToEnd();
    QVERIFY(!m_window->exportSnapshotTo(folder.path()));
    auto* dialog = m_window->findChild<QMessageBox*>("errorDialog");
    QVERIFY(dialog);
    QVERIFY2(dialog->text().contains("panel-pipeline.png: cannot write: a folder of that name is "
                                     "in the way"),
             qPrintable(dialog->text()));
    dialog->close();
    QMap<QString, QByteArray> after;
    for (const QString& name : QDir(folder.path()).entryList(QDir::Files | QDir::Hidden)) {
        QFile file(folder.filePath(name));
        QVERIFY(file.open(QIODevice::ReadOnly));
        after[name] = file.readAll();
    }
    QCOMPARE(after.keys(), before.keys());
    QVERIFY(after == before);
}

void TestMainWindow::exportThroughTheDialog()
{
    QTemporaryDir folder;
    // The dialog blocks in its own loop: look for it until it is there, however slow.
    QTimer answer;
    answer.setInterval(100);
    connect(&answer, &QTimer::timeout, this, [&] {
        for (QWidget* w : QApplication::topLevelWidgets())
            if (auto* dialog = qobject_cast<QFileDialog*>(w); dialog && dialog->isVisible()) {
                answer.stop();
                dialog->setDirectory(folder.path()); // a folder dialog selects where it is
                QMetaObject::invokeMethod(dialog, "accept", Qt::QueuedConnection);
            }
    });
    answer.start();
    QTest::keyClick(m_window, Qt::Key_E, Qt::ControlModifier);
    QTRY_VERIFY(QFileInfo::exists(folder.filePath("manifest.json")));
}

void TestMainWindow::badFileKeepsTheOldScene()
{
    StepController& c = m_window->controller();
    c.seek(5);
    const auto before = c.tracePointer();
    QTemporaryDir dir;
    const QString bad = dir.filePath("bad.txt");
    QFile file(bad);
    QVERIFY(file.open(QIODevice::WriteOnly));
    file.write("0 0 -1\n0 0 0 0 10 0 10 10 0 255 0 0\n0 0 0 0 ten 0 1 1 1 1 1 1\n");
    file.close();
    QVERIFY(!m_window->openScene(bad));
    auto* dialog = m_window->findChild<QMessageBox*>("errorDialog");
    QVERIFY(dialog);
    QTRY_VERIFY(dialog->isVisible());
    QCOMPARE(dialog->text(), bad + ":3: error: 'ten' is not a number");
    QCOMPARE(c.tracePointer(), before); // the old scene is still open, at the same step
    QCOMPARE(c.index(), int64_t(5));
    QTest::keyClick(dialog, Qt::Key_Return);
    QTRY_VERIFY(!m_window->findChild<QMessageBox*>("errorDialog"));
}

void TestMainWindow::changingASettingKeepsTheStep()
{
    StepController& c = m_window->controller();
    const int p = c.trace().visiblePolygons[1];
    c.goTo({Stage::EdgeList, p});
    auto* ambient = m_window->scenePanel()->findChild<QDoubleSpinBox*>("ambientRed");
    ambient->setValue(0.25);
    QCOMPARE(c.settings().ambient.r, 0.25f);
    QCOMPARE(c.trace().settings.ambient.r, 0.25f);
    QCOMPARE(c.step(), (Step{Stage::EdgeList, p})); // same polygon, same stage
    // Every panel shows the new run: the shading panel has the new ambient term.
    QVERIFY(m_window->shadingPanel()->text().contains("0.2500"));
}

void TestMainWindow::undoingASettingComesBackToTheStep()
{
    // Half the window height squeezes the polygon's rows; the scanline asked for is not there
    // and the cursor is brought inside them. Back to the old height, it returns.
    StepController& c = m_window->controller();
    const Trace& t = c.trace();
    int p = t.visiblePolygons[0];
    for (int q : t.visiblePolygons)
        if (t.polygons[q].rowCount > t.polygons[p].rowCount)
            p = q;
    const int y = t.polygons[p].firstRow + t.polygons[p].rowCount - 1;
    c.goTo({Stage::ZBuffer, p, y});
    Settings s = c.settings();
    s.height /= 2;
    s.width /= 2;
    c.setSettings(s);
    QVERIFY(c.step().scanline < y);
    QCOMPARE(c.step().polygon, p);
    s.height *= 2;
    s.width *= 2;
    c.setSettings(s);
    QCOMPARE(c.step(), (Step{Stage::ZBuffer, p, y}));
}

void TestMainWindow::everyEditCanBeUndone()
{
    // Edits through the real controls, one of each kind; then Ctrl+Z takes them back one by
    // one, newest first, each at the step the cursor was at, and Ctrl+Shift+Z brings them again.
    StepController& c = m_window->controller();
    const int p = c.trace().visiblePolygons[1];
    c.goTo({Stage::Shade, p});
    const Step at = c.step();
    ScenePanel* scene = m_window->scenePanel();
    scene->show();
    scene->raise();
    QList<Settings> history{c.settings()};
    auto edited = [&](const char* what) {
        QVERIFY2(!(c.settings() == history.last()), what);
        QCOMPARE(c.trace().settings, c.settings());
        QCOMPARE(c.step(), at);
        history << c.settings();
    };
    scene->findChild<QDoubleSpinBox*>("ambientRed")->setValue(0.25);
    edited("ambient");
    scene->findChild<QCheckBox*>("fitCheck")->click();
    edited("fit");
    scene->findChild<QSpinBox*>("widthSpin")->setValue(300);
    edited("width");
    scene->findChild<QComboBox*>("shadingChoice")->setCurrentIndex(2);
    edited("shading");
    LightTableModel& lights = scene->lights();
    QVERIFY(lights.setData(lights.index(0, LightTableModel::X), 0.25));
    edited("light");
    m_window->matrixPanel()->model().addOperation(OperationKind::RotateY);
    edited("operation");
    QCOMPARE(m_window->findChild<QAction*>("actionUndo")->text(),
             QStringLiteral("&Undo add rotate-y 0"));
    // Three quick turns of the view with the keys are one edit.
    m_window->viewportPanel()->setViewChoice(2);
    auto* view = m_window->viewportPanel()->findChild<RasterView*>("sceneView");
    QTRY_VERIFY(view->isVisible());
    view->setFocus();
    for (int i = 0; i < 3; ++i)
        QTest::keyClick(view, Qt::Key_Left);
    QCOMPARE(c.settings().viewYawDegrees, 15.0);
    edited("view");

    QAction* undo = m_window->findChild<QAction*>("actionUndo");
    QAction* redo = m_window->findChild<QAction*>("actionRedo");
    QCOMPARE(undo->shortcut(), QKeySequence(QKeySequence::Undo));
    for (int i = history.size() - 2; i >= 0; --i) {
        QVERIFY(undo->isEnabled());
        QTest::keyClick(view, Qt::Key_Z, Qt::ControlModifier);
        QCOMPARE(c.settings(), history[i]);
        QCOMPARE(c.trace().settings, history[i]);
        QCOMPARE(c.step(), at);
    }
    QVERIFY(!undo->isEnabled());
    for (int i = 1; i < history.size(); ++i) {
        QTest::keyClick(view, Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
        QCOMPARE(c.settings(), history[i]);
        QCOMPARE(c.step(), at);
    }
    QVERIFY(!redo->isEnabled());

    // A control changes its own setting only: a lesson's 12.25 degrees, shown as 12.3, stays.
    Settings lesson = c.settings();
    lesson.viewYawDegrees = 12.25;
    c.setSettings(lesson);
    scene->findChild<QDoubleSpinBox*>("ambientGreen")->setValue(0.75);
    QCOMPARE(c.settings().viewYawDegrees, 12.25);
    QCOMPARE(c.settings().ambient.g, 0.75);

    // Another scene: nothing of this one's to undo.
    QVERIFY(m_window->openScene(courseScene()));
    QVERIFY(!undo->isEnabled());
}

void TestMainWindow::theKeysListedAreTheActionsKeys()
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

void TestMainWindow::aDragWritesOverTheRunBefore()
{
    // Turn after turn, each run writes over the one shown two turns before, which nothing
    // holds any more: the same Trace, and the same numbers as a run of its own.
    StepController& c = m_window->controller();
    c.runToEnd();
    std::vector<const Trace*> shown;
    auto* view = m_window->viewportPanel()->findChild<RasterView*>("sceneView");
    for (int i = 0; i < 4; ++i) {
        emit view->rotateRequested(-3.0, 2.0);
        QTRY_VERIFY(!c.isRunning());
        shown.push_back(c.tracePointer().get());
    }
    QCOMPARE(shown[2], shown[0]);
    QCOMPARE(shown[3], shown[1]);
    const auto fresh = run(c.trace().scene, c.settings());
    QCOMPARE(c.trace().finalBuffers.owner, fresh->finalBuffers.owner);
    QCOMPARE(c.trace().finalBuffers.depth, fresh->finalBuffers.depth);
    QCOMPARE(c.trace().stepCount, fresh->stepCount);
    QCOMPARE(c.trace().log.size(), fresh->log.size());
    for (int p = 0; p < fresh->polygonCount(); ++p) {
        QCOMPARE(c.trace().polygons[p].pixelsFinal, fresh->polygons[p].pixelsFinal);
        QCOMPARE(c.trace().polygons[p].status, fresh->polygons[p].status);
    }
    QCOMPARE(c.index(), c.stepCount() - 1); // the cursor stayed at the image
    // The ledger has the new run's numbers, in index order still.
    const QSortFilterProxyModel& ledger = m_window->polygonsPanel()->proxy();
    for (int r = 0; r < ledger.rowCount(); ++r)
        QCOMPARE(ledger.index(r, PolygonTableModel::Index).data(Qt::UserRole).toInt(), r);
    const int p = c.trace().visiblePolygons[0];
    QCOMPARE(m_window->polygonsPanel()
                 ->model()
                 .index(p, PolygonTableModel::Nz)
                 .data(Qt::UserRole)
                 .toDouble(),
             c.trace().polygons[p].unitNormal().z);
}

void TestMainWindow::keysWorkWhateverHasFocus()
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
    QTest::keyClick(answer, Qt::Key_F10); // not a key of text: it steps
    QVERIFY(c.index() != at);
}

void TestMainWindow::timelineScrubs()
{
    StepController& c = m_window->controller();
    auto* timeline = m_window->findChild<QSlider*>("timeline");
    QCOMPARE(timeline->maximum(), static_cast<int>(c.stepCount() - 1));
    timeline->setValue(timeline->maximum() / 2);
    QCOMPARE(c.index(), static_cast<int64_t>(timeline->maximum() / 2));
    c.runToEnd();
    QCOMPARE(timeline->value(), timeline->maximum());
}

void TestMainWindow::timelineStaysPutAsTheStepChanges()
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

void TestMainWindow::matrixPanelKeepsItsPlace()
{
    // Operations that need the table's width: it opens at its left edge, every name whole;
    // editing one keeps the matrices where the reader had scrolled them.
    StepController& c = m_window->controller();
    MatrixPanel* panel = m_window->matrixPanel();
    panel->show();
    panel->raise();
    Settings s = c.settings();
    for (OperationKind kind :
         {OperationKind::RotateX, OperationKind::RotateY, OperationKind::Scale,
          OperationKind::Translate, OperationKind::RotateZ, OperationKind::RotateX}) {
        Operation op;
        op.kind = kind;
        op.degrees = 10;
        op.amount = kind == OperationKind::Scale ? glm::dvec3(1.5) : glm::dvec3(-12345.5);
        s.operations.push_back(op);
    }
    c.setSettings(s);
    c.runToEnd();
    auto* table = panel->findChild<QTableView*>("operationTable");
    QTRY_VERIFY(table->isVisible());
    QCOMPARE(table->horizontalScrollBar()->value(), 0);
    for (int column = 0; column < table->model()->columnCount(); ++column)
        QVERIFY2(table->columnWidth(column) >=
                     static_cast<QAbstractItemView*>(table)->sizeHintForColumn(column),
                 qPrintable(QString("column %1").arg(column)));
    auto* text = panel->findChild<QTextBrowser*>("matrixText");
    QScrollBar* bar = text->verticalScrollBar();
    QTRY_VERIFY(bar->maximum() > 0);
    bar->setValue(bar->maximum() / 2);
    const int scrolled = bar->value();
    QVERIFY(scrolled > 0);
    OperationTableModel& model = panel->model();
    QVERIFY(model.setData(model.index(0, OperationTableModel::Degrees), 20));
    QCOMPARE(c.settings().operations[0].degrees, 20.0);
    QVERIFY(panel->text().contains("Op 1: rotate-x 20"));
    QCoreApplication::processEvents();
    QCOMPARE(bar->value(), scrolled);
}

void TestMainWindow::lessonSteppingNeedsALesson()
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

void TestMainWindow::aRunTooLargeIsRefusedAndTheOldOneStays()
{
    // With a limit of 50 kB, the course scene at 600 x 600 does not fit: a new scene, a larger
    // window, on the GUI thread or on the worker, are each refused with a dialog, and the run
    // shown before stays with its settings.
    StepController& c = m_window->controller();
    c.seek(5);
    const auto before = c.tracePointer();
    const Settings settings = c.settings();
    RunLimits small;
    small.maxTraceBytes = 50000;
    c.setLimits(small);
    // The dialog says why; closed, it goes.
    auto refusedWith = [&](const QString& words) {
        QMessageBox* dialog = nullptr;
        if (!QTest::qWaitFor(
                [&] { return dialog = m_window->findChild<QMessageBox*>("errorDialog"); }) ||
            !dialog->text().contains(words))
            return false;
        dialog->close();
        return QTest::qWaitFor([&] { return !m_window->findChild<QMessageBox*>("errorDialog"); });
    };
    QVERIFY(!m_window->openScene(PIPESTEP_SOURCE_DIR "/lessons/08-z-buffer/blocks.txt"));
    QVERIFY(refusedWith("the trace of this run would take"));
    QCOMPARE(c.tracePointer(), before);
    QCOMPARE(c.index(), int64_t(5));
    QVERIFY(m_window->windowTitle().startsWith(QFileInfo(courseScene()).fileName()));
    for (double work : {2e9, 0.0}) {
        c.setBackgroundWork(work);
        Settings larger = settings;
        larger.width = 1200;
        c.setSettings(larger);
        QVERIFY(refusedWith("more than the 50 kB allowed"));
        QCOMPARE(c.tracePointer(), before);
        QVERIFY(c.settings() == settings);
        QCOMPARE(m_window->scenePanel()->findChild<QSpinBox*>("widthSpin")->value(), 600);
    }
}

void TestMainWindow::aBigTraceShowsItsSizeInTheStatusBar()
{
    auto* label = m_window->findChild<QLabel*>("traceSizeLabel");
    QVERIFY(label);
    QVERIFY(label->isHidden()); // the course scene's trace is small
    // 28 triangles covering the whole unfitted 1920 x 1080 window, each nearer than the last:
    // every one of their 2,073,600 writes passes. A checkpoint comes after each 4 windows'
    // worth, so 7 copies of the buffers at 8 bytes a pixel, and the final buffers: 8 x 16.59
    // = 132.7 MB. The log keeps 28 x 1080 rows of 40 bytes (1.2 MB, at most twice that held).
    QTemporaryDir folder;
    QFile file(folder.filePath("layers.txt"));
    QVERIFY(file.open(QIODevice::WriteOnly));
    file.write("0 0 -1\n");
    for (int i = 0; i < 28; ++i)
        file.write(QByteArray("-1000000 -1000000 Z 0 1000000 Z 1000000 -1000000 Z 200 200 200\n")
                       .replace("Z", QByteArray::number(100 - i)));
    file.close();
    QVERIFY(m_window->openScene(file.fileName()));
    StepController& c = m_window->controller();
    Settings s = c.settings();
    s.width = 1920;
    s.height = 1080;
    s.fit = false;
    c.setSettings(s);
    QTRY_VERIFY(c.settings().width == 1920 && !label->isHidden());
    QCOMPARE(c.trace().checkpoints.size(), size_t(7));
    static const QRegularExpression size("^Trace: (\\d+) MB$");
    const QRegularExpressionMatch match = size.match(label->text());
    QVERIFY2(match.hasMatch(), qPrintable(label->text()));
    QVERIFY2(match.captured(1).toInt() >= 133 && match.captured(1).toInt() <= 136,
             qPrintable(label->text()));
    // Back to a small run, the label goes.
    QVERIFY(m_window->openScene(courseScene()));
    QTRY_VERIFY(label->isHidden());
}

void TestMainWindow::bigRunsGoToAWorkerAndCanBeCancelled()
{
    StepController& c = m_window->controller();
    c.setBackgroundWork(0); // every run counts as big
    QSignalSpy started(&c, &StepController::runStarted);
    QSignalSpy finished(&c, &StepController::runFinished);
    Settings s = c.settings();
    s.viewYawDegrees = 30;
    c.setSettings(s);
    QCOMPARE(started.count(), 1);
    QTRY_COMPARE(finished.count(), 1);
    QCOMPARE(finished.first().first().toBool(), false);
    QTRY_COMPARE(c.trace().settings.viewYawDegrees, 30.0);

    // Cancel, pressed at any moment of a re-run, brings back the run shown and its settings:
    // at once, once it has made progress, and once it is done but not yet shown. On a scene
    // of 400,000 small triangles, whose run takes long enough to be seen going.
    auto scene = std::make_shared<Scene>();
    scene->lights.push_back(Light{});
    for (int i = 0; i < 400000; ++i) {
        const double x = i % 2000, y = (i / 2000) % 2000;
        scene->addPolygon({{x, y, 1}, {x, y + 1, 1}, {x + 1, y + 1, 1}}, {200, 200, 200});
    }
    c.setScene(scene, s);
    QTRY_VERIFY(c.hasTrace() && c.trace().scene == scene && !c.isRunning());
    auto* cancel = m_window->findChild<QPushButton*>("cancelButton");
    QVERIFY(cancel);
    const auto shown = c.tracePointer();
    auto shownAgain = [&] {
        QTRY_VERIFY(!c.isRunning());
        if (cancel->isDown())
            QTest::mouseRelease(cancel, Qt::LeftButton);
        QCOMPARE(c.tracePointer(), shown);
        QCOMPARE(c.settings().viewYawDegrees, 30.0);
        QCOMPARE(m_window->scenePanel()->findChild<QDoubleSpinBox*>("yawSpin")->value(), 30.0);
    };
    // At once: the worker is held, so the run has not started when Cancel goes down.
    QThreadPool* pool = c.workers();
    const int threads = pool->maxThreadCount();
    QSemaphore held;
    for (int i = 0; i < threads; ++i)
        pool->start([&held] { held.acquire(); });
    s.viewYawDegrees = 60;
    c.setSettings(s);
    QVERIFY(c.isRunning() && cancel->isVisible());
    QTest::mousePress(cancel, Qt::LeftButton);
    held.release(threads);
    shownAgain();
    // Once it has made progress: pressed as the first progress is reported, before the window
    // can take a result.
    bool pressed = false;
    const auto onProgress = connect(&c, &StepController::runProgress, this, [&] {
        if (!pressed && cancel->isVisible()) {
            pressed = true;
            QTest::mousePress(cancel, Qt::LeftButton);
        }
    });
    s.viewYawDegrees = 61;
    c.setSettings(s);
    QTRY_VERIFY(pressed);
    disconnect(onProgress);
    shownAgain();
    // Once it is done on the worker but not yet taken by the window.
    s.viewYawDegrees = 62;
    c.setSettings(s);
    pool->waitForDone();
    QVERIFY(c.isRunning() && cancel->isVisible());
    QTest::mousePress(cancel, Qt::LeftButton);
    shownAgain();
}

void TestMainWindow::largeFilesAreReadOnAWorker()
{
    // Read on the worker, with the scene shown until the new one is ready; Cancel keeps it.
    StepController& c = m_window->controller();
    const auto before = c.tracePointer();
    m_window->setBackgroundOpening(0); // every file counts as large
    const QString blocks = PIPESTEP_SOURCE_DIR "/lessons/08-z-buffer/blocks.txt";
    QVERIFY(m_window->openScene(blocks));
    QCOMPARE(c.tracePointer(), before); // still the scene before
    QTRY_VERIFY(c.trace().scene->sourcePath == blocks.toStdString());
    QVERIFY(m_window->windowTitle().startsWith("blocks.txt"));

    // A file of 200,000 triangles, cancelled as soon as it is asked for.
    QTemporaryDir dir;
    QFile big(dir.filePath("big.txt"));
    QVERIFY(big.open(QIODevice::WriteOnly));
    QByteArray text = "0 0 -1\n";
    for (int i = 0; i < 200000; ++i)
        text += QByteArray::number(i % 500) + " 0 0 " + QByteArray::number(i % 500) +
                " 10 0 10 10 0 200 100 50\n";
    big.write(text);
    big.close();
    const auto shown = c.tracePointer();
    auto* cancel = m_window->findChild<QPushButton*>("cancelButton");
    QVERIFY(m_window->openScene(big.fileName()));
    QVERIFY(m_window->opener().isOpening() && cancel->isVisible());
    QTest::mousePress(cancel, Qt::LeftButton);
    QTRY_VERIFY(!m_window->opener().isOpening());
    QTest::mouseRelease(cancel, Qt::LeftButton);
    QCOMPARE(c.tracePointer(), shown);
    QVERIFY(m_window->statusBar()->currentMessage().contains("cancelled"));
    QVERIFY(!cancel->isVisible());
    // And a bad file read on the worker is refused with its dialog, the scene kept.
    QFile bad(dir.filePath("bad.txt"));
    QVERIFY(bad.open(QIODevice::WriteOnly));
    bad.write("0 0 -1\n0 0 0 0 ten 0 1 1 1 1 1 1\n");
    bad.close();
    QVERIFY(m_window->openScene(bad.fileName()));
    QTRY_VERIFY(m_window->findChild<QMessageBox*>("errorDialog"));
    QCOMPARE(m_window->findChild<QMessageBox*>("errorDialog")->text(),
             bad.fileName() + ":2: error: 'ten' is not a number");
    QCOMPARE(c.tracePointer(), shown);
}

void TestMainWindow::presentationModeScalesTheFonts()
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

void TestMainWindow::quittingInPresentationKeepsTheNormalLayout()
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

void TestMainWindow::presentationGivesAnOpenLessonItsOwnPlace()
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

    QTest::keyClick(m_window, Qt::Key_P, Qt::ControlModifier | Qt::ShiftModifier);
    QCOMPARE(m_window->dockWidgetArea(lesson), normalArea);
}

void TestMainWindow::onAProjector()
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
        if (lesson->path().endsWith("09-whole-pipeline") &&
            lesson->stepIndex() + 1 == lesson->stepCount())
            break;
        QTest::keyClick(m_window, Qt::Key_PageDown);
    }
    seen.removeDuplicates();
    QCOMPARE(seen.size(), 57); // the 9 lessons' steps, each once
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
                const QString text = table->model()->index(row, col).data().toString();
                if (metrics.horizontalAdvance(text) + 6 > table->columnWidth(col))
                    cut << QString("%1 column %2, row %3: %4 in %5")
                               .arg(name, heading)
                               .arg(row)
                               .arg(text)
                               .arg(table->columnWidth(col));
            }
        }
    };
    for (QDockWidget* panel : {static_cast<QDockWidget*>(m_window->polygonsPanel()),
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

void TestMainWindow::recentFilesAreRemembered()
{
    const QStringList recent = QSettings().value("recentFiles").toStringList();
    QCOMPARE(recent.value(0), QFileInfo(courseScene()).absoluteFilePath());
}

void TestMainWindow::lessonPanelStepsTheDebugger()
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
    QCOMPARE(lesson->stepIndex(), 1);
    QCOMPARE(c.step(), (Step{Stage::ZBuffer, 0, 11}));
    QCOMPARE(c.selectedPixel(), std::optional<QPoint>(QPoint(6, 7)));
    QTest::keyClick(m_window, Qt::Key_PageDown);
    QCOMPARE(lesson->stepIndex(), 2); // "How many pixels has polygon 1 written?"
    QTRY_VERIFY(m_window->pixelPanel()->isVisible());

    auto* answer = lesson->findChild<QLineEdit*>("answerEdit");
    QVERIFY(answer->isVisible());
    QTest::keyClicks(answer, "40");
    QTest::keyClick(answer, Qt::Key_Return);
    QVERIFY(lesson->feedback().startsWith("Not quite"));
    answer->clear();
    QTest::keyClicks(answer, "45");
    QTest::keyClick(answer, Qt::Key_Return);
    QCOMPARE(lesson->feedback(), QString("Right: 45."));
    QTest::mouseClick(lesson->findChild<QPushButton*>("revealButton"), Qt::LeftButton);
    QCOMPARE(lesson->feedback(), QString("The answer: 45"));
    QVERIFY(lesson->worked().contains("polygon 1 has passed the depth test at"));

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

void TestMainWindow::noAnswerIsOnScreenBeforeItIsGiven()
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
            Cursor cursor = run.cursorAt(t);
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

void TestMainWindow::lessonBringsItsPanelForward()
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

void TestMainWindow::openingASceneLeavesTheLesson()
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

void TestMainWindow::settingsComeBackAfterALesson()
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

    // Opening a scene, in a lesson or not, starts from the defaults: nothing left over.
    QVERIFY(m_window->openLesson(PIPESTEP_SOURCE_DIR "/lessons/08-z-buffer"));
    QVERIFY(m_window->openScene(PIPESTEP_SOURCE_DIR "/lessons/05-hidden-polygons/cube.txt"));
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

void TestMainWindow::lessonHandoutFromTheMenu()
{
    auto* handout = m_window->findChild<QAction*>("actionWriteHandout");
    auto* worksheet = m_window->findChild<QAction*>("actionWriteWorksheet");
    QVERIFY(!handout->isEnabled() && !worksheet->isEnabled()); // no lesson open yet
    QVERIFY(m_window->openLesson(PIPESTEP_SOURCE_DIR "/lessons/07-edge-lists"));
    QVERIFY(handout->isEnabled() && worksheet->isEnabled());

    QTemporaryDir folder;
    QTimer answer; // the folder dialog, answered as a user would
    answer.setInterval(100);
    connect(&answer, &QTimer::timeout, this, [&] {
        for (QWidget* w : QApplication::topLevelWidgets())
            if (auto* dialog = qobject_cast<QFileDialog*>(w); dialog && dialog->isVisible()) {
                answer.stop();
                dialog->setDirectory(folder.path());
                QMetaObject::invokeMethod(dialog, "accept", Qt::QueuedConnection);
            }
    });
    answer.start();
    worksheet->trigger();
    QTRY_VERIFY(QFileInfo::exists(folder.filePath("handout.pdf")));
    for (int step = 1; step <= 5; ++step)
        QVERIFY(QFileInfo::exists(folder.filePath(QString("step-0%1/manifest.json").arg(step))));
    QFile html(folder.filePath("handout.html"));
    QVERIFY(html.open(QIODevice::ReadOnly));
    const QString text = QString::fromUtf8(html.readAll());
    QVERIFY(text.contains("How many pixels does polygon 1 cover on row 4?"));
    QVERIFY(!text.contains(">Answers</h2>")); // a worksheet
    QVERIFY(m_window->statusBar()->currentMessage().contains("5 step folders"));
}

void TestMainWindow::firstStartOpensLessonOne()
{
    QSettings().remove("lessonOffered");
    m_window->openFirstLessonOnFirstStart();
    QVERIFY(m_window->lessonPanel()->path().endsWith("01-homogeneous-coordinates"));
    m_window->openScene(courseScene());
    m_window->openFirstLessonOnFirstStart(); // only the first time
    QCOMPARE(m_window->controller().tracePointer()->scene->sourcePath,
             QFileInfo(courseScene()).filePath().toStdString());
}

QTEST_MAIN(TestMainWindow)
#include "tst_mainwindow.moc"
