// SPDX-License-Identifier: MIT
// The debugger window's panels driven as a user drives them: real widgets, keys and clicks.
#include "appicon.h"
#include "colourimage.h"
#include "edgelistpanel.h"
#include "lessonpanel.h"
#include "matrixpanel.h"
#include "numbertext.h"
#include "panel.h"
#include "panelids.h"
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

#include <QAbstractButton>
#include <QAbstractItemView>
#include <QAbstractSlider>
#include <QAbstractSpinBox>
#include <QAccessible>
#include <QApplication>
#include <QClipboard>
#include <QComboBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QListView>
#include <QPaintEvent>
#include <QPushButton>
#include <QRegularExpression>
#include <QScrollBar>
#include <QSignalSpy>
#include <QTabBar>
#include <QTableView>
#include <QTemporaryDir>
#include <QTest>
#include <QTextBrowser>
#include <QTextDocument>
#include <QTextEdit>
#include <QToolBar>
#include <QToolButton>

using namespace pipestep;
using namespace pipestep::windowtest;

class TestMainWindow : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    void init();
    void cleanup();
    void opensACourseScene();
    void theViewMenuChecksTheViewShown();
    void theViewportIsSharpOnADenseScreen();
    void theBoldRowsAreWhole();
    void everyControlHasANameAndTheKeyboard();
    void theIconComesInTheDesktopsSizes();
    void everyPanelHasItsIdInOneRegistry();
    void aPixelIsChosenWithTheKeyboard();
    void pipelinePanelShowsTheTrace();
    void polygonsPanelShowsTheTrace();
    void selectingARowSelectsThePolygonEverywhere();
    void shadingPanelShowsTheTrace();
    void edgeListPanelFollowsTheScanline();
    void aPanelBehindATabCatchesUpWhenRaised();
    void aPanelInSightIsWorkedOutOnceAStep();
    void theDrawOrderRepaintsTheCountsInSight();
    void editingAnOperationChangesTheCombinedMatrix();
    void eachPanelShowsOnlyItsStep();
    void numbersAreTheLecturesInAnyLocale();
    void clickingAPixelShowsItsHistory();
    void aWriteOfAPixelLeadsToItsStep();
    void emptyPixelsAreUnmistakableAtAnyZoom();
    void matrixPanelKeepsItsPlace();

private:
    QTemporaryDir m_settings;
    MainWindow* m_window = nullptr;
};

void TestMainWindow::initTestCase()
{
    const QString problem = prepareWindowTests(m_settings.path());
    QVERIFY2(problem.isEmpty(), qPrintable(problem));
}

void TestMainWindow::init()
{
    m_window = openWindow();
    QVERIFY(m_window);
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

void TestMainWindow::theViewMenuChecksTheViewShown()
{
    // View's actions, one a view in the table's order: the one shown is checked from the start,
    // and choosing another shows it and checks it alone.
    ViewportPanel* viewport = m_window->viewportPanel();
    auto action = [this](ViewportView view) {
        return m_window->findChild<QAction*>(
            QStringLiteral("actionView%1").arg(static_cast<int>(view)));
    };
    QVERIFY(action(viewport->view()));
    QVERIFY(action(viewport->view())->isChecked());
    action(ViewportView::Depth)->trigger();
    QCOMPARE(viewport->view(), ViewportView::Depth);
    for (const ViewportViewInfo& info : viewportViews())
        QCOMPARE(action(info.view)->isChecked(), info.view == ViewportView::Depth);
    // The difference is there only while an image is compared.
    QVERIFY(!action(ViewportView::Difference)->isEnabled());
}

void TestMainWindow::theViewportIsSharpOnADenseScreen()
{
    // Run with QT_SCALE_FACTOR=2 (the mainwindow-scale-2 test): two device pixels to a
    // widget's pixel each way.
    RasterView* view = m_window->viewportPanel()->views().first();
    if (view->devicePixelRatioF() < 2)
        QSKIP("a screen of device pixel ratio 2 only (QT_SCALE_FACTOR=2)");
    m_window->viewportPanel()->setView(ViewportView::Image); // the image alone
    StepController& c = m_window->controller();
    c.seek(c.stepCount() - 1);
    const Trace& t = c.trace();
    // Half a widget pixel to a window pixel: every window pixel has a device pixel of its own,
    // so the device picture is the image itself, not one sample of every two stretched.
    view->setView(0.5, QPointF(t.width() / 2.0, t.height() / 2.0), false);
    const QImage grabbed = view->grab().toImage().convertToFormat(QImage::Format_RGB32);
    QCOMPARE(grabbed.devicePixelRatio(), 2.0);
    const QImage image = colourImage(t, t.finalBuffers).convertToFormat(QImage::Format_RGB32);
    const QPointF corner = view->toWidget(QPointF(0, 0)) * 2.0;
    const int x0 = static_cast<int>(std::lround(corner.x())),
              y0 = static_cast<int>(std::lround(corner.y()));
    int same = 0, checked = 0;
    // The part of the window in sight, a few pixels in from its edges.
    for (int y = std::max(2, 2 - y0); y < std::min(t.height(), grabbed.height() - y0) - 2; y += 3)
        for (int x = std::max(2, 2 - x0); x < std::min(t.width(), grabbed.width() - x0) - 2;
             x += 3) {
            ++checked;
            same += grabbed.pixel(x0 + x, y0 + y) == image.pixel(x, y);
        }
    QVERIFY(checked > 1000);
    QVERIFY2(same == checked, qPrintable(QString("%1 of %2").arg(same).arg(checked)));
}

void TestMainWindow::everyControlHasANameAndTheKeyboard()
{
    // Every panel and every control in it as a screen reader names it, and each one a user
    // works reachable by Tab: nothing only a mouse can use.
    m_window->controller().seek(static_cast<int>(Stage::Cull));
    QStringList unnamed, unreachable;
    const QList<QWidget*> all = m_window->findChildren<QWidget*>();
    for (QWidget* w : all) {
        if (w->isWindow())
            continue;
        const bool control = qobject_cast<QAbstractButton*>(w) || qobject_cast<QComboBox*>(w) ||
                             qobject_cast<QAbstractSpinBox*>(w) || qobject_cast<QLineEdit*>(w) ||
                             qobject_cast<QAbstractSlider*>(w) ||
                             qobject_cast<QAbstractItemView*>(w) || qobject_cast<RasterView*>(w) ||
                             qobject_cast<QDockWidget*>(w) || qobject_cast<QTextEdit*>(w);
        if (!control || qobject_cast<QScrollBar*>(w) || qobject_cast<QHeaderView*>(w) ||
            QByteArray(w->metaObject()->className()) == "QTableCornerButton" ||
            QByteArray(w->metaObject()->className()) == "QComboBoxListView")
            continue; // Qt's own parts of a table or a scroll area
        if (w->parentWidget() && qobject_cast<QAbstractSpinBox*>(w->parentWidget()))
            continue; // a spin box's own line edit
        if (qobject_cast<QAbstractButton*>(w) && w->parentWidget() &&
            (qobject_cast<QTabBar*>(w->parentWidget()) || w->objectName().startsWith("qt_")))
            continue; // Qt's own scroll, float and close buttons, named and keyed by Qt
        QAccessibleInterface* face = QAccessible::queryAccessibleInterface(w);
        const QString name = face ? face->text(QAccessible::Name) : QString();
        const QString what = QString("%1 %2 in %3")
                                 .arg(w->metaObject()->className(), w->objectName(),
                                      w->parentWidget() ? w->parentWidget()->objectName() : "");
        if (name.trimmed().isEmpty())
            unnamed << what;
        if (!qobject_cast<QDockWidget*>(w) && !(w->focusPolicy() & Qt::TabFocus) &&
            !qobject_cast<QToolButton*>(w))
            unreachable << what;
    }
    QVERIFY2(unnamed.isEmpty(), qPrintable("no accessible name: " + unnamed.join("; ")));
    QVERIFY2(unreachable.isEmpty(), qPrintable("not reached by Tab: " + unreachable.join("; ")));
}

void TestMainWindow::everyPanelHasItsIdInOneRegistry()
{
    // Each dock of the window is a Panel with an id of its own, known to its object name; the
    // ids lessons may name are all there; the window finds each by it.
    QStringList ids;
    for (QDockWidget* dock : m_window->findChildren<QDockWidget*>()) {
        const auto* panel = qobject_cast<const Panel*>(dock);
        QVERIFY2(panel, qPrintable(dock->objectName()));
        QCOMPARE(dock->objectName(), Panel::objectNameOf(panel->id()));
        QVERIFY2(!ids.contains(panel->id()), qPrintable(panel->id()));
        ids << panel->id();
    }
    QCOMPARE(ids.size(), m_window->panels().size());
    for (const std::string& id : panelIds())
        QVERIFY2(ids.contains(QString::fromStdString(id)), id.c_str());
    QCOMPARE(Panel::objectNameOf("edge-list"), QString("edgeListPanel"));
}

void TestMainWindow::theIconComesInTheDesktopsSizes()
{
    const QIcon icon = applicationIcon();
    for (int size : {16, 24, 32, 48, 64, 128, 256})
        QVERIFY2(icon.availableSizes().contains(QSize(size, size)),
                 qPrintable(QString::number(size)));
    // The drawing: the dark tile, the yellow edge of the triangle down its left side at
    // (0.4, 7.6) to (3.2, 0.5) of the 8 x 8 grid, the magenta scanline across at row 4.5.
    const QImage large = icon.pixmap(QSize(256, 256)).toImage();
    QCOMPARE(large.size(), QSize(256, 256));
    QCOMPARE(QColor(large.pixel(128, 12)), QColor(0x1d, 0x22, 0x30));
    QCOMPARE(QColor(large.pixel(22, 140)), QColor(0xff, 0x3c, 0xc8));
    QCOMPARE(qAlpha(large.pixel(1, 1)), 0); // outside the rounded tile
}

void TestMainWindow::aPixelIsChosenWithTheKeyboard()
{
    m_window->viewportPanel()->setView(ViewportView::Image); // the image alone
    StepController& c = m_window->controller();
    c.seek(c.stepCount() - 1);
    RasterView* view = m_window->viewportPanel()->views().first();
    view->setFocus();
    QVERIFY(!c.selectedPixel());
    // Enter: the pixel in the middle of the view, as a click there would take it.
    QTest::keyClick(view, Qt::Key_Return);
    const QPoint middle = view->pixelAt(QPointF(view->width() / 2.0, view->height() / 2.0));
    QCOMPARE(c.selectedPixel(), std::optional<QPoint>(middle));
    QTest::keyClick(view, Qt::Key_Right, Qt::AltModifier);
    QCOMPARE(c.selectedPixel(), std::optional<QPoint>(middle + QPoint(1, 0)));
    QTest::keyClick(view, Qt::Key_Down, Qt::AltModifier | Qt::ShiftModifier);
    QCOMPARE(c.selectedPixel(), std::optional<QPoint>(middle + QPoint(1, 10)));
    QVERIFY(m_window->pixelPanel()->heading().contains(
        QString("(%1, %2)").arg(middle.x() + 1).arg(middle.y() + 10)));
    // It stays in the window.
    for (int k = 0; k < 80; ++k)
        QTest::keyClick(view, Qt::Key_Left, Qt::AltModifier | Qt::ShiftModifier);
    QCOMPARE(c.selectedPixel()->x(), 0);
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

    // The filter and the order follow the steps: before Cull no polygon has a status, so the
    // visible ones' filter shows none, and they come back after it; sorted by the pixels kept,
    // most first, the order is the step's own.
    StepController& c = m_window->controller();
    QLabel* count = m_window->polygonsPanel()->findChild<QLabel*>("countLabel");
    filter->setCurrentIndex(1);
    QCOMPARE(shown->rowCount(), t.statusCount(PolygonStatus::Visible));
    c.seek(0);
    QCOMPARE(shown->rowCount(), 0);
    QCOMPARE(count->text(), QString("0 of %1").arg(t.polygonCount()));
    c.runToEnd();
    QCOMPARE(shown->rowCount(), t.statusCount(PolygonStatus::Visible));
    filter->setCurrentIndex(0);
    table->sortByColumn(model.keptColumn(), Qt::DescendingOrder);
    auto mostKeptFirst = [&] {
        for (int r = 1; r < shown->rowCount(); ++r)
            if (shown->index(r - 1, model.keptColumn()).data(Qt::UserRole).toUInt() <
                shown->index(r, model.keptColumn()).data(Qt::UserRole).toUInt())
                return false;
        return true;
    };
    QVERIFY(mostKeptFirst());
    c.goTo({Stage::ZBuffer, t.visiblePolygons[2], -1}); // fewer drawn, another order
    QVERIFY(mostKeptFirst());
    QCOMPARE(m_window->polygonsPanel()->proxy().mapToSource(shown->index(0, 0)).row(), [&] {
        const std::vector<uint32_t> kept = c.cursor().pixelsOwned();
        return int(std::max_element(kept.begin(), kept.end()) - kept.begin());
    }());
    table->sortByColumn(PolygonTableModel::Index, Qt::AscendingOrder);
    for (int r = 0; r < shown->rowCount(); ++r)
        QCOMPARE(m_window->polygonsPanel()->proxy().mapToSource(shown->index(r, 0)).row(), r);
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

void TestMainWindow::aPanelBehindATabCatchesUpWhenRaised()
{
    // The Shading panel behind the Matrix panel's tab is not worked out at each step; raised,
    // it shows the polygon of the step it was raised at.
    StepController& c = m_window->controller();
    ShadingPanel* shading = m_window->shadingPanel();
    MatrixPanel* matrix = m_window->matrixPanel();
    QVERIFY(m_window->tabifiedDockWidgets(shading).contains(matrix));
    auto* page = shading->findChild<QTextBrowser*>("shadingText");
    const std::vector<int32_t>& visible = c.trace().visiblePolygons;
    QVERIFY(visible.size() >= 2);
    c.goTo({Stage::Shade, visible[0]});
    shading->raise();
    QTRY_VERIFY(!shading->visibleRegion().isEmpty());
    QTRY_VERIFY(page->toPlainText().startsWith(QString("Polygon %1").arg(visible[0])));
    matrix->raise();
    QTRY_VERIFY(shading->visibleRegion().isEmpty());
    c.goTo({Stage::Shade, visible[1]});
    QVERIFY(page->toPlainText().startsWith(QString("Polygon %1").arg(visible[0]))); // not yet
    shading->raise();
    QTRY_VERIFY(page->toPlainText().startsWith(QString("Polygon %1").arg(visible[1])));
}

void TestMainWindow::aPanelInSightIsWorkedOutOnceAStep()
{
    // A step to another polygon tells the Shading panel twice (the polygon selected, the
    // cursor moved); its page is laid out once, before the window is painted.
    StepController& c = m_window->controller();
    ShadingPanel* shading = m_window->shadingPanel();
    shading->raise();
    QTRY_VERIFY(!shading->visibleRegion().isEmpty());
    const std::vector<int32_t>& visible = c.trace().visiblePolygons;
    QVERIFY(visible.size() >= 2);
    auto* page = shading->findChild<QTextBrowser*>("shadingText");
    c.goTo({Stage::Shade, visible[0]});
    QTRY_VERIFY(page->toPlainText().startsWith(QString("Polygon %1").arg(visible[0])));
    QSignalSpy laidOut(page->document(), &QTextDocument::contentsChanged);
    c.goTo({Stage::Shade, visible[1]});
    QTRY_VERIFY(page->toPlainText().startsWith(QString("Polygon %1").arg(visible[1])));
    QCOMPARE(laidOut.count(), 1);
}

namespace {

// Everything of a widget painted since it was watched.
struct PaintedRegion : QObject {
    QRegion painted;
    bool eventFilter(QObject*, QEvent* event) override
    {
        if (event->type() == QEvent::Paint)
            painted += static_cast<QPaintEvent*>(event)->region();
        return false;
    }
};

} // namespace

void TestMainWindow::theDrawOrderRepaintsTheCountsInSight()
{
    // A jump over a polygon changes its row in the draw order, which is current neither before
    // nor after the jump: it is painted again with what the step knows.
    StepController& c = m_window->controller();
    m_window->pipelinePanel()->raise();
    auto* list = m_window->pipelinePanel()->findChild<QListView*>("orderList");
    QTRY_VERIFY(list->isVisible() && !list->viewport()->visibleRegion().isEmpty());
    const std::vector<int32_t>& visible = c.trace().visiblePolygons;
    QVERIFY(visible.size() >= 3);
    c.goTo({Stage::Shade, visible[0]});
    QCoreApplication::processEvents();
    const QAbstractItemModel& order = m_window->pipelinePanel()->drawOrder();
    const QRect jumpedOver = list->visualRect(order.index(1, 0));
    QVERIFY(list->viewport()->rect().contains(jumpedOver.center()));
    QVERIFY(order.index(1, 0).data().toString().endsWith("still to come"));
    PaintedRegion painted;
    list->viewport()->installEventFilter(&painted);
    c.goTo({Stage::ZBuffer, visible[2], -1});
    QVERIFY(order.index(1, 0).data().toString().endsWith("drawn so far"));
    QTRY_VERIFY(painted.painted.contains(jumpedOver.center()));
    list->viewport()->removeEventFilter(&painted);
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
    m_window->viewportPanel()->setView(ViewportView::Image);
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
    // Flat: the colour is the polygon's, worked out in the Shading panel. Phong on a shiny
    // surface: the Pixel panel works the pixel's own normal and colour out, highlight and all,
    // ending in the colour the z-buffer holds.
    QVERIFY(m_window->pixelPanel()->colourWorking().isEmpty());
    Settings shiny = c.settings();
    shiny.shading = Shading::Phong;
    shiny.specular = {0.5, 10};
    c.setSettings(shiny);
    QCOMPARE(c.selectedPixel(), std::optional<QPoint>(pixel));
    const QString working = m_window->pixelPanel()->colourWorking();
    QVERIFY2(working.contains("n^ = a / |a| = ") && working.contains("r1 . v = -rz = "),
             qPrintable(working));
    const glm::vec3 stored = c.cursor().buffers().colour[pixel.y() * t.width() + pixel.x()];
    QVERIFY2(working.contains(QString("Stored as floats: (%1, %2, %3)")
                                  .arg(QString::fromStdString(fixedText(stored.r, 4)),
                                       QString::fromStdString(fixedText(stored.g, 4)),
                                       QString::fromStdString(fixedText(stored.b, 4)))),
             qPrintable(working));
    // Back at the start, nothing has been drawn there yet.
    c.reset();
    QCOMPARE(model.rowCount(), 0);
    QVERIFY(m_window->pixelPanel()->colourWorking().isEmpty());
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
    m_window->viewportPanel()->setView(ViewportView::Image);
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
    c.setStepLimit(std::nullopt); // past the lesson's questions, to the whole z-buffer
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

void TestMainWindow::theBoldRowsAreWhole()
{
    // The Edge list's row at the scanline being drawn, and the Pixel panel's surface that
    // wins, are bold, and wider: their columns fit them too, every number whole.
    StepController& c = m_window->controller();
    const int polygon = c.trace().visiblePolygons.back();
    QStringList cut;
    int bold = 0;
    for (QDockWidget* panel : {static_cast<QDockWidget*>(m_window->edgeListPanel()),
                               static_cast<QDockWidget*>(m_window->pixelPanel())}) {
        if (panel == m_window->edgeListPanel()) {
            c.goTo({Stage::ZBuffer, polygon, c.trace().height() / 2});
        } else { // a pixel some polygon owns at the end
            c.runToEnd();
            const FrameBuffer& end = c.trace().finalBuffers;
            const auto owned = std::find_if(end.owner.begin(), end.owner.end(),
                                            [](int32_t owner) { return owner >= 0; });
            QVERIFY(owned != end.owner.end());
            const int at = static_cast<int>(owned - end.owner.begin());
            c.selectPixel(QPoint(at % end.width, at / end.width));
        }
        panel->show();
        panel->raise();
        auto* table = panel->findChild<QTableView*>();
        QTRY_VERIFY(table->isVisible());
        for (int round = 0; round < 4; ++round)
            QCoreApplication::processEvents();
        for (int row = 0; row < table->model()->rowCount(); ++row) {
            const QVariant font = table->model()->index(row, 0).data(Qt::FontRole);
            if (!font.canConvert<QFont>())
                continue;
            table->scrollTo(table->model()->index(row, 0));
            for (int round = 0; round < 4; ++round)
                QCoreApplication::processEvents();
            ++bold;
            const QFontMetrics metrics(qvariant_cast<QFont>(font).resolve(table->font()));
            for (int col = 0; col < table->model()->columnCount(); ++col) {
                const QString text = table->model()->index(row, col).data().toString();
                if (metrics.horizontalAdvance(text) + 6 > table->columnWidth(col))
                    cut << QString("%1 row %2: %3 in %4")
                               .arg(panel->windowTitle())
                               .arg(row)
                               .arg(text)
                               .arg(table->columnWidth(col));
            }
        }
    }
    QCOMPARE(bold, 2); // the row drawn now, and the pixel's nearest surface
    QVERIFY2(cut.isEmpty(), qPrintable(cut.join("\n")));
}

QTEST_MAIN(TestMainWindow)
#include "tst_mainwindow.moc"
