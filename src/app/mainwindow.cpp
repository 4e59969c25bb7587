// SPDX-License-Identifier: MIT
#include "mainwindow.h"

#include "aboutbox.h"
#include "answercovering.h"
#include "compareactions.h"
#include "comparerun.h"
#include "compareview.h"
#include "debuggerkeys.h"
#include "edgelistpanel.h"
#include "imagecompare.h"
#include "imagecomparepanel.h"
#include "lessoncatalogue.h"
#include "lessonpanel.h"
#include "lessonsession.h"
#include "matrixpanel.h"
#include "pipelinepanel.h"
#include "pixelpanel.h"
#include "polygonspanel.h"
#include "presentationmode.h"
#include "rasterview.h"
#include "recentfiles.h"
#include "sceneopening.h"
#include "scenepanel.h"
#include "shadingpanel.h"
#include "shortcutsdialog.h"
#include "statusreport.h"
#include "steppingcontrols.h"
#include "timelinebar.h"
#include "ui_mainwindow.h"
#include "viewactions.h"
#include "viewportpanel.h"
#include "windowexports.h"
#include "windowtidy.h"

#include <QApplication>
#include <QClipboard>
#include <QCloseEvent>
#include <QDragEnterEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QLocale>
#include <QMessageBox>
#include <QMimeData>
#include <QSettings>
#include <QStatusBar>
#include <QTimer>

namespace pipestep {

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent), m_ui(new Ui::MainWindow)
{
    m_ui->setupUi(this);
    // Numbers as the lecture writes them, '.' the decimal point, in every spin box and table of
    // the window, whatever the user's locale (the window's locale is its panels' too).
    setLocale(QLocale::c());
    createPanels();
    // A lesson and a scene opened, with what each sets aside and says.
    m_lessons = new LessonSession(&m_controller, m_lesson, m_viewport, this);
    connect(m_lessons, &LessonSession::failed, this, &MainWindow::showError);
    connect(m_lessons, &LessonSession::message, statusBar(), &QStatusBar::showMessage);
    m_scenes =
        new SceneOpening(&m_controller, m_lessons, new RecentFiles(m_ui->menuRecent, this), this);
    connect(m_scenes, &SceneOpening::failed, this, &MainWindow::showError);
    m_differenceAction =
        (new ViewActions(m_viewport, m_ui->menuView, m_ui->menuView->actions().value(0)))
            ->differenceAction();
    m_defaultState = saveState();
    createToolBars();
    createEditActions();
    createFileActions();
    connectHelpAndView();
    connectRuns();
    connectLessons();
    m_covering = new AnswerCovering(&m_controller, namedPanels(), panels(), this);
    m_exports->setCovering(m_covering);
    connect(m_covering, &AnswerCovering::mistakesWithheld, m_statusReport,
            &StatusReport::setMistakesWithheld);
    connect(m_covering, &AnswerCovering::mistakesWithheld, m_viewport->compareView(),
            &CompareView::setMistakesWithheld);
    new DebuggerKeys(this, m_viewport->views().first());
    // Every action's enable rule is in updateActions(); these are what it depends on.
    connect(&m_controller, &StepController::traceChanged, this, &MainWindow::updateActions);
    connect(&m_controller, &StepController::cursorChanged, this, &MainWindow::updateActions);
    connect(m_lesson, &LessonPanel::lessonOpened, this, &MainWindow::updateActions);
    connect(m_lesson, &LessonPanel::lessonClosed, this, &MainWindow::updateActions);
    connect(m_lesson, &LessonPanel::questionsChanged, this, &MainWindow::updateActions);
    connect(m_imageCompare, &ImageCompare::changed, this, &MainWindow::updateActions);

    loadSettings();
    updateActions();
}

void MainWindow::createPanels()
{
    m_viewport = new ViewportPanel(&m_controller, this);
    m_compare = new CompareRun(&m_controller, this);
    m_viewport->setCompare(m_compare);
    m_pipeline = new PipelinePanel(&m_controller, this);
    m_polygons = new PolygonsPanel(&m_controller, this);
    m_polygons->setCompare(m_compare);
    m_matrix = new MatrixPanel(&m_controller, this);
    m_matrix->setCompare(m_compare);
    m_shading = new ShadingPanel(&m_controller, this);
    m_edgeList = new EdgeListPanel(&m_controller, this);
    m_pixel = new PixelPanel(&m_controller, this);
    m_scene = new ScenePanel(&m_controller, this);
    m_lesson = new LessonPanel(&m_controller, this);
    m_lesson->setCompare(m_compare);
    m_imageCompare = new ImageCompare(&m_controller, this);
    m_imageComparePanel = new ImageComparePanel(&m_controller, m_imageCompare, this);
    m_viewport->setImageCompare(m_imageCompare);
    m_pixel->setImageCompare(m_imageCompare);
    // In the View > Panels menu's order.
    for (Panel* panel : std::initializer_list<Panel*>{m_viewport, m_lesson, m_pipeline, m_scene,
                                                      m_polygons, m_matrix, m_shading, m_edgeList,
                                                      m_pixel, m_imageComparePanel})
        m_registry.add(panel);
    m_tidy = new WindowTidy(this, panels()); // before the panels make their tab bars
    arrangePanels();
    m_presentation = new PresentationMode(
        this, m_viewport, m_lesson,
        {m_shading, m_pipeline, m_matrix, m_edgeList, m_pixel, m_polygons, m_scene},
        [this] { return panelNamed(m_lessonPanel); });
    for (QDockWidget* panel : panels())
        m_ui->menuPanels->addAction(panel->toggleViewAction());
}

Panels MainWindow::namedPanels() const
{
    return {m_viewport, m_pipeline, m_polygons, m_matrix, m_shading,
            m_edgeList, m_pixel,    m_scene,    m_lesson};
}

void MainWindow::createToolBars()
{
    // The stepping toolbar: the steps and granularity, then the timeline over every step.
    new SteppingControls(&m_controller,
                         {m_ui->actionStep,
                          m_ui->actionStepBack,
                          m_ui->actionRunToEnd,
                          m_ui->actionReset,
                          m_ui->actionNextStage,
                          m_ui->actionPreviousStage,
                          {m_ui->actionByStage, m_ui->actionByPolygon, m_ui->actionByScanline}},
                         m_ui->steppingToolBar);
    // The timeline on a row of its own, so it stays long on a narrow projector.
    addToolBarBreak();
    addToolBar(new TimelineBar(&m_controller, this));
    m_statusReport = new StatusReport(statusBar(), &m_controller, &m_scenes->opener());
}

void MainWindow::createEditActions()
{
    // Edit: every change to the settings, undone and redone (the stack names each one, so its
    // two actions are the stack's, not the form's).
    QAction* undo = m_controller.edits()->createUndoAction(this, tr("&Undo"));
    undo->setObjectName("actionUndo");
    undo->setShortcuts(QKeySequence::Undo);
    QAction* redo = m_controller.edits()->createRedoAction(this, tr("&Redo"));
    redo->setObjectName("actionRedo");
    redo->setShortcuts(QKeySequence::Redo);
    m_ui->menuEdit->addActions({undo, redo});
    // The platform's own keys for what every program has.
    m_ui->actionOpen->setShortcuts(QKeySequence::Open);
    // (Qt knows Quit's key on KDE and GNOME only; everywhere else it is Ctrl+Q as well.)
    const QList<QKeySequence> quit = QKeySequence::keyBindings(QKeySequence::Quit);
    m_ui->actionQuit->setShortcuts(quit.isEmpty() ? QList{QKeySequence(Qt::CTRL | Qt::Key_Q)}
                                                  : quit);
    m_ui->actionShortcuts->setShortcuts(QKeySequence::HelpContents);
}

void MainWindow::createFileActions()
{
    connect(m_ui->actionOpen, &QAction::triggered, this, &MainWindow::openSceneDialog);
    m_compareActions = new CompareActions(&m_controller, m_compare, this, m_ui->actionCompare,
                                          m_ui->actionStopComparing);
    connect(m_lesson, &LessonPanel::lessonOpened, m_compareActions,
            [this] { m_compareActions->setLessonOpen(true); });
    connect(m_lesson, &LessonPanel::lessonClosed, m_compareActions,
            [this] { m_compareActions->setLessonOpen(false); });
    m_compareActions->setLessonOpen(m_lesson->hasLesson());
    // File > Compare with an image...: the PNG a student's renderer saved, against this run.
    auto chooseImage = [this] {
        if (!m_ui->actionCompareImage->isEnabled())
            return; // the panel's button too: not in a lesson
        const QString path = QFileDialog::getOpenFileName(this, tr("Your renderer's image"),
                                                          QString(), tr("PNG images (*.png)"));
        if (!path.isEmpty())
            compareWithImage(path);
    };
    connect(m_ui->actionCompareImage, &QAction::triggered, this, chooseImage);
    connect(m_imageComparePanel, &ImageComparePanel::openWanted, this, chooseImage);
    // In a lesson the diagnosis would give away what its questions ask.
    connect(m_lesson, &LessonPanel::lessonOpened, m_imageCompare, [this] {
        if (m_imageCompare->active())
            m_imageCompare->close();
    });
    m_exports = new WindowExports(this, &m_controller, namedPanels(), &m_registry);
    connect(m_exports, &WindowExports::failed, this, &MainWindow::showError);
    connect(m_exports, &WindowExports::written, this,
            [this](const QString& message) { statusBar()->showMessage(message, 8000); });
    connect(m_ui->actionExport, &QAction::triggered, m_exports, &WindowExports::exportSnapshot);
    m_animationTip = m_ui->actionExportAnimation->toolTip();
    connect(m_ui->actionExportAnimation, &QAction::triggered, m_exports,
            &WindowExports::exportAnimation);
    connect(m_ui->actionCopyViewport, &QAction::triggered, this, &MainWindow::copyViewport);
    connect(m_ui->actionQuit, &QAction::triggered, this, &QWidget::close);
}

void MainWindow::connectHelpAndView()
{
    connect(m_ui->actionPresentation, &QAction::toggled, this, &MainWindow::setPresentation);
    connect(m_ui->actionResetLayout, &QAction::triggered, this, &MainWindow::resetLayout);
    connect(m_ui->actionResetSettings, &QAction::triggered, this, [this] {
        if (m_controller.hasTrace())
            m_controller.editSettings(Settings(), tr("reset settings"));
    });
    connect(m_ui->actionShortcuts, &QAction::triggered, this, &MainWindow::showShortcuts);
    connect(m_ui->actionAbout, &QAction::triggered, this, [this] { showAboutBox(this); });
    connect(m_viewport, &ViewportPanel::colormapChanged, this, [this] { saveSettings(); });
}

void MainWindow::connectRuns()
{
    connect(&m_controller, &StepController::runRefused, this, [this](const QString& why) {
        showError(tr("The pipeline cannot run this"),
                  tr("%1.\n\nThe scene and settings shown before are kept.").arg(why));
    });
    connect(&m_controller, &StepController::held, this,
            [this](const QString& why) { statusBar()->showMessage(why, 8000); });
    // A clicked pixel's history comes to the front, and the polygon that shows there at this
    // step is selected everywhere (the ledger's row too), unless a question asks which it is.
    connect(&m_controller, &StepController::pixelSelected, this, [this](QPoint pixel) {
        if (pixel.x() < 0)
            return; // cleared
        m_pixel->show();
        m_pixel->raise();
        const Trace& trace = m_controller.trace();
        const int32_t owner =
            m_controller.cursor()
                .buffers()
                .owner[static_cast<size_t>(pixel.y()) * trace.width() + pixel.x()];
        if (owner >= 0 && !m_covering->guard().hidesPixel(pixel.x(), pixel.y()))
            m_controller.selectPolygon(owner);
    });
}

void MainWindow::connectLessons()
{
    connect(m_lesson, &LessonPanel::panelWanted, this, [this](const QString& name) {
        m_lessonPanel = name;
        showPanel(name);
    });
    connect(m_lesson, &LessonPanel::viewWanted, this, [this](const QString& view) {
        if (const std::optional<ViewportView> named = viewportViewNamed(view.toStdString()))
            m_viewport->setView(*named);
    });
    connect(m_lesson, &LessonPanel::pastTheEnd, m_lessons, &LessonSession::next);
    connect(m_lesson, &LessonPanel::beforeTheStart, m_lessons, &LessonSession::previous);
    connect(m_lesson, &LessonPanel::lessonOpened, this,
            [this](const QString& title) { setWindowTitle(tr("%1 - PipeStep").arg(title)); });
    m_catalogue = new LessonCatalogue(m_ui->menuLessons, m_lesson, this);
    connect(m_catalogue, &LessonCatalogue::openWanted, this, &MainWindow::openLesson);
    connect(m_catalogue, &LessonCatalogue::openFolderWanted, m_lessons, &LessonSession::openDialog);
    connect(m_catalogue, &LessonCatalogue::handoutWanted, m_exports, &WindowExports::writeHandout);
    connect(m_catalogue, &LessonCatalogue::closeWanted, this, &MainWindow::closeLesson);
}

void MainWindow::updateActions()
{
    const bool has = m_controller.hasTrace();
    m_ui->actionResetSettings->setEnabled(has && !(m_controller.settings() == Settings()));
    m_ui->actionExport->setEnabled(has);
    m_ui->actionCopyViewport->setEnabled(has);
    // In a lesson the diagnosis would give away what its questions ask.
    m_ui->actionCompareImage->setEnabled(has && !m_lesson->hasLesson());
    // The animation plays on past the step: while the run is held at a lesson's question it
    // would show what the question asks.
    const bool held = m_controller.stepLimit().has_value();
    m_ui->actionExportAnimation->setEnabled(has && !held);
    m_ui->actionExportAnimation->setToolTip(
        held ? tr("Not while the run is held at a lesson's question: the animation would show "
                  "its answer")
             : m_animationTip);
    // Your image's difference is there while an image is open.
    m_differenceAction->setEnabled(m_imageCompare->active());
}

MainWindow::~MainWindow()
{
    delete m_ui;
}

bool MainWindow::compareWithImage(const QString& path)
{
    QString error;
    QApplication::setOverrideCursor(Qt::WaitCursor); // the diagnosis runs the pipeline often
    const bool opened = m_imageCompare->open(path, error);
    QApplication::restoreOverrideCursor();
    if (!opened) {
        QMessageBox::warning(this, tr("Cannot compare with %1").arg(QFileInfo(path).fileName()),
                             error);
        return false;
    }
    // Their image is a whole run's: it is compared with this run's end, so the run goes there.
    m_controller.runToEnd();
    m_imageComparePanel->show();
    m_imageComparePanel->raise();
    m_viewport->setView(ViewportView::Difference);
    return true;
}

QList<QDockWidget*> MainWindow::panels() const
{
    QList<QDockWidget*> docks;
    for (Panel* panel : m_registry.all())
        docks << panel;
    return docks;
}

void MainWindow::arrangePanels()
{
    // The viewport large in the middle; the stages and the scene settings on the left; the
    // numbers of the current polygon on the right; the ledger below.
    addDockWidget(Qt::LeftDockWidgetArea, m_pipeline);
    splitDockWidget(m_pipeline, m_viewport, Qt::Horizontal);
    tabifyDockWidget(m_pipeline, m_scene);
    tabifyDockWidget(m_scene, m_lesson);
    m_pipeline->raise();
    addDockWidget(Qt::RightDockWidgetArea, m_matrix);
    tabifyDockWidget(m_matrix, m_shading);
    tabifyDockWidget(m_shading, m_edgeList);
    tabifyDockWidget(m_edgeList, m_pixel);
    tabifyDockWidget(m_pixel, m_imageComparePanel);
    m_imageComparePanel->hide(); // until an image is opened
    m_shading->raise();
    addDockWidget(Qt::BottomDockWidgetArea, m_polygons);
    resizeDocks({m_pipeline, m_viewport, m_matrix}, {330, 700, 420}, Qt::Horizontal);
    resizeDocks({m_viewport, m_polygons}, {560, 300}, Qt::Vertical);
}

QDockWidget* MainWindow::panelNamed(const QString& name) const
{
    return m_registry.find(name);
}

void MainWindow::showPanel(const QString& name)
{
    QDockWidget* panel = panelNamed(name);
    if (!panel)
        return;
    // A lesson's words stay in sight beside the panel it brings forward: out of a tab group
    // the two share, below it.
    if (panel != m_lesson && m_lesson->hasLesson() && tabifiedDockWidgets(panel).contains(m_lesson))
        addDockWidget(dockWidgetArea(panel), m_lesson, Qt::Vertical);
    panel->show();
    panel->raise();
}

bool MainWindow::openLesson(const QString& path)
{
    return m_lessons->open(path);
}

void MainWindow::closeLesson()
{
    m_lessons->close();
}

void MainWindow::openFirstLessonOnFirstStart()
{
    m_lessons->openFirstOnFirstStart();
}

void MainWindow::resetLayout()
{
    for (QDockWidget* panel : panels()) {
        panel->setFloating(false);
        panel->show();
    }
    restoreState(m_defaultState);
}

bool MainWindow::openScene(const QString& path)
{
    return m_scenes->open(path);
}

void MainWindow::openSceneDialog()
{
    m_scenes->openDialog();
}

void MainWindow::showError(const QString& title, const QString& text)
{
    // Window-modal and not blocking: the window stays as it was behind it.
    auto* box = new QMessageBox(QMessageBox::Critical, title, text, QMessageBox::Ok, this);
    box->setObjectName("errorDialog");
    box->setAttribute(Qt::WA_DeleteOnClose);
    box->setTextInteractionFlags(Qt::TextSelectableByMouse);
    box->open();
}

bool MainWindow::exportSnapshotTo(const QString& folder)
{
    return m_exports->exportSnapshotTo(folder);
}

bool MainWindow::writeHandoutTo(const QString& folder, bool answers)
{
    return m_exports->writeHandoutTo(folder, answers);
}

void MainWindow::copyViewport()
{
    QApplication::clipboard()->setImage(m_viewport->snapshot());
    statusBar()->showMessage(tr("Viewport copied to the clipboard."), 3000);
}

bool MainWindow::event(QEvent* event)
{
    const bool done = QMainWindow::event(event);
    if (m_tidy) // events come while the window is being built
        m_tidy->handled(event);
    return done;
}

void MainWindow::setPresentation(bool on)
{
    m_presentation->setOn(on);
    // Larger fonts ask for more room than a projector has: the window stays on the screen
    // (event() keeps it there once the new fonts have been laid out).
    WindowTidy::fitOnScreen(this);
    m_viewport->setPresentation(on);
    m_lesson->setCompact(on);
    const QSignalBlocker block(m_ui->actionPresentation);
    m_ui->actionPresentation->setChecked(on);
    QSettings().setValue("presentation", on);
}

void MainWindow::showShortcuts()
{
    ShortcutsDialog dialog(menuBar(), this);
    dialog.exec();
}

void MainWindow::loadSettings()
{
    QSettings settings;
    restoreGeometry(settings.value("geometry").toByteArray());
    const bool arranged = restoreState(settings.value("windowState").toByteArray());
    WindowTidy::fitOnScreen(
        this);     // a smaller screen than last time, or the first start on a projector
    if (!arranged) // once shown: the ledger keeps a third of a smaller window too
        QTimer::singleShot(0, this, [this] {
            resizeDocks({m_viewport, m_polygons}, {height() * 2 / 3, height() / 3}, Qt::Vertical);
        });
    if (const auto colormap = colormapFromName(settings.value("colormap").toString()))
        m_viewport->setColormap(*colormap);
    m_viewport->setView(viewportViewNamed(settings.value("view", "all").toString().toStdString())
                            .value_or(ViewportView::All));
    m_exports->setLastFolder(settings.value("lastExportFolder").toString());
    if (settings.value("presentation", false).toBool())
        setPresentation(true);
}

void MainWindow::saveSettings()
{
    QSettings settings;
    // In presentation mode the layout to keep is the one it will go back to: the next start
    // arranges the presentation again from it.
    settings.setValue("geometry", m_presentation->normalGeometry());
    settings.setValue("windowState", m_presentation->normalState());
    settings.setValue("colormap", colormapName(m_viewport->colormap()));
    settings.setValue("view", QString::fromLatin1(viewportViewInfo(m_viewport->view()).name));
    settings.setValue("lastExportFolder", m_exports->lastFolder());
}

void MainWindow::closeEvent(QCloseEvent* event)
{
    saveSettings();
    m_controller.cancelRun();
    event->accept();
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event)
{
    if (event->mimeData()->hasUrls())
        event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* event)
{
    const QList<QUrl> urls = event->mimeData()->urls();
    if (!urls.isEmpty() && urls.first().isLocalFile())
        openScene(urls.first().toLocalFile());
}

} // namespace pipestep
