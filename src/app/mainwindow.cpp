// SPDX-License-Identifier: MIT
#include "mainwindow.h"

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
#include "lessonreader.h"
#include "matrixpanel.h"
#include "numbertext.h"
#include "pipelinepanel.h"
#include "pixelpanel.h"
#include "polygonspanel.h"
#include "presentationmode.h"
#include "rasterview.h"
#include "recentfiles.h"
#include "sceneloader.h"
#include "scenepanel.h"
#include "shadingpanel.h"
#include "shippedlessons.h"
#include "shortcutsdialog.h"
#include "statusreport.h"
#include "steppingcontrols.h"
#include "timelinebar.h"
#include "ui_mainwindow.h"
#include "viewportpanel.h"
#include "windowexports.h"
#include "windowtidy.h"

#include <QAbstractItemView>
#include <QAbstractSpinBox>
#include <QActionGroup>
#include <QApplication>
#include <QClipboard>
#include <QCloseEvent>
#include <QComboBox>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDir>
#include <QDragEnterEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QKeyEvent>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QMessageBox>
#include <QMimeData>
#include <QProgressBar>
#include <QPushButton>
#include <QScreen>
#include <QSettings>
#include <QSlider>
#include <QStyleFactory>
#include <QTabBar>
#include <QTimer>
#include <QVBoxLayout>

namespace pipestep {

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent), m_ui(new Ui::MainWindow)
{
    m_ui->setupUi(this);
    // Numbers as the lecture writes them, '.' the decimal point, in every spin box and table of
    // the window, whatever the user's locale (the window's locale is its panels' too).
    setLocale(QLocale::c());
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
    // The viewport's views, from the keyboard too: Alt+1 ... in the table's order.
    auto* viewGroup = new QActionGroup(this);
    QAction* before = m_ui->menuView->actions().value(0);
    for (const ViewportViewInfo& info : viewportViews()) {
        const int i = static_cast<int>(info.view);
        QString title = tr(info.title);
        title.insert(info.view == ViewportView::Scene ? 1 : 0, '&'); // S&cene: Alt+S is Step
        QAction* action = new QAction(title, this);
        action->setObjectName(QStringLiteral("actionView%1").arg(i));
        action->setShortcut(QKeySequence(Qt::ALT | static_cast<Qt::Key>(Qt::Key_1 + i)));
        action->setCheckable(true);
        viewGroup->addAction(action);
        m_ui->menuView->insertAction(before, action);
        const ViewportView view = info.view;
        connect(action, &QAction::triggered, this, [this, view] { m_viewport->setView(view); });
    }
    m_ui->menuView->insertSeparator(before);
    connect(m_viewport, &ViewportPanel::viewChanged, this, [viewGroup](ViewportView view) {
        if (QAction* action = viewGroup->actions().value(static_cast<int>(view)))
            action->setChecked(true);
    });
    // Your image's difference is there while an image is open.
    QAction* differenceAction =
        viewGroup->actions().value(static_cast<int>(ViewportView::Difference));
    differenceAction->setEnabled(false);
    connect(m_imageCompare, &ImageCompare::changed, differenceAction,
            [this, differenceAction] { differenceAction->setEnabled(m_imageCompare->active()); });
    m_defaultState = saveState();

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

    m_statusReport = new StatusReport(statusBar(), &m_controller, &m_opener);

    // Edit: every change to the settings, undone and redone (the stack names each one).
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

    connect(m_ui->actionOpen, &QAction::triggered, this, &MainWindow::openSceneDialog);
    m_compareActions =
        new CompareActions(&m_controller, m_compare, this, m_ui->menuFile, m_ui->actionExport);
    connect(m_lesson, &LessonPanel::lessonOpened, m_compareActions,
            [this] { m_compareActions->setLessonOpen(true); });
    connect(m_lesson, &LessonPanel::lessonClosed, m_compareActions,
            [this] { m_compareActions->setLessonOpen(false); });
    m_compareActions->setLessonOpen(m_lesson->hasLesson());
    // File > Compare with an image...: the PNG a student's renderer saved, against this run.
    m_compareImageAction = new QAction(tr("Compare with an &image..."), this);
    m_compareImageAction->setObjectName("actionCompareImage");
    m_compareImageAction->setToolTip(
        tr("Open the PNG your own renderer saved and compare it with this run, pixel by pixel, "
           "with the mistakes that would draw it"));
    m_ui->menuFile->insertAction(m_ui->actionExport, m_compareImageAction);
    m_ui->menuFile->insertSeparator(m_ui->actionExport);
    auto chooseImage = [this] {
        const QString path = QFileDialog::getOpenFileName(this, tr("Your renderer's image"),
                                                          QString(), tr("PNG images (*.png)"));
        if (!path.isEmpty())
            compareWithImage(path);
    };
    connect(m_compareImageAction, &QAction::triggered, this, chooseImage);
    connect(m_imageComparePanel, &ImageComparePanel::openWanted, this, chooseImage);
    auto imageActionState = [this] {
        // In a lesson the diagnosis would give away what its questions ask.
        const bool lesson = m_lesson->hasLesson();
        m_compareImageAction->setEnabled(m_controller.hasTrace() && !lesson);
        if (lesson && m_imageCompare->active())
            m_imageCompare->close();
    };
    connect(m_lesson, &LessonPanel::lessonOpened, this, imageActionState);
    connect(m_lesson, &LessonPanel::lessonClosed, this, imageActionState);
    connect(&m_controller, &StepController::traceChanged, this, imageActionState);
    imageActionState();
    const Panels named{m_viewport, m_pipeline, m_polygons, m_matrix, m_shading,
                       m_edgeList, m_pixel,    m_scene,    m_lesson};
    m_exports = new WindowExports(this, &m_controller, named, &m_registry);
    connect(m_exports, &WindowExports::failed, this, &MainWindow::showError);
    connect(m_exports, &WindowExports::written, this,
            [this](const QString& message) { statusBar()->showMessage(message, 8000); });
    connect(m_ui->actionExport, &QAction::triggered, m_exports, &WindowExports::exportSnapshot);
    // File > Export animation...: after the snapshot, for slides.
    m_animationAction = new QAction(tr("Export &animation..."), this);
    m_animationAction->setObjectName("actionExportAnimation");
    m_animationAction->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_E));
    m_ui->menuFile->insertAction(m_ui->actionCopyViewport, m_animationAction);
    connect(m_animationAction, &QAction::triggered, m_exports, &WindowExports::exportAnimation);
    auto animationActionState = [this] {
        // It plays on past the step: while the run is held at a lesson's question it would
        // show what the question asks.
        const bool held = m_controller.stepLimit().has_value();
        m_animationAction->setEnabled(m_controller.hasTrace() && !held);
        m_animationAction->setToolTip(
            held ? tr("Not while the run is held at a lesson's question: the animation would "
                      "show its answer")
                 : tr("Write an animated GIF of the run from this step on, frame by frame, for "
                      "slides"));
    };
    connect(m_lesson, &LessonPanel::questionsChanged, this, animationActionState);
    connect(&m_controller, &StepController::traceChanged, this, animationActionState);
    animationActionState();
    connect(m_ui->actionCopyViewport, &QAction::triggered, this, &MainWindow::copyViewport);
    connect(m_ui->actionQuit, &QAction::triggered, this, &QWidget::close);
    connect(m_ui->actionPresentation, &QAction::toggled, this, &MainWindow::setPresentation);
    connect(m_ui->actionResetLayout, &QAction::triggered, this, &MainWindow::resetLayout);
    connect(m_ui->actionResetSettings, &QAction::triggered, this, [this] {
        if (m_controller.hasTrace())
            m_controller.editSettings(Settings(), tr("reset settings"));
    });
    connect(m_ui->actionShortcuts, &QAction::triggered, this, &MainWindow::showShortcuts);
    connect(m_ui->actionAbout, &QAction::triggered, this, [this] {
        QMessageBox::about(
            this, tr("About PipeStep"),
            tr("<p><b>PipeStep %1</b></p><p>A step-through debugger for the z-buffer rendering "
               "pipeline of the lecture: every number a student can see, check by hand and "
               "export.</p><p>Free software under the MIT licence. Its README (installed in "
               "/usr/share/doc/pipestep) credits the course and the colormaps.</p>")
                .arg(QApplication::applicationVersion()));
    });

    connect(&m_controller, &StepController::traceChanged, this, &MainWindow::updateStepInfo);
    connect(&m_controller, &StepController::cursorChanged, this, &MainWindow::updateStepInfo);
    connect(&m_opener, &SceneOpener::opened, this,
            [this](const QString& path, std::shared_ptr<const Scene> scene) {
                showScene(path, std::move(scene));
            });
    connect(&m_opener, &SceneOpener::failed, this, [this](const LoadError& error) {
        showError(tr("Cannot open %1").arg(QFileInfo(error.file).fileName()), error.message());
    });
    connect(&m_controller, &StepController::runRefused, this, [this](const QString& why) {
        showError(tr("The pipeline cannot run this"),
                  tr("%1.\n\nThe scene and settings shown before are kept.").arg(why));
    });
    connect(&m_controller, &StepController::held, this,
            [this](const QString& why) { statusBar()->showMessage(why, 8000); });
    connect(m_viewport, &ViewportPanel::colormapChanged, this, [this] { saveSettings(); });
    connect(m_lesson, &LessonPanel::panelWanted, this, [this](const QString& name) {
        m_lessonPanel = name;
        showPanel(name);
    });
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
    connect(m_lesson, &LessonPanel::viewWanted, this, [this](const QString& view) {
        if (const std::optional<ViewportView> named = viewportViewNamed(view.toStdString()))
            m_viewport->setView(*named);
    });
    connect(m_lesson, &LessonPanel::pastTheEnd, this, &MainWindow::nextLesson);
    connect(m_lesson, &LessonPanel::beforeTheStart, this, &MainWindow::previousLesson);
    connect(m_lesson, &LessonPanel::lessonOpened, this,
            [this](const QString& title) { setWindowTitle(tr("%1 - PipeStep").arg(title)); });
    m_catalogue = new LessonCatalogue(m_ui->menuLessons, m_lesson, this);
    connect(m_catalogue, &LessonCatalogue::openWanted, this, &MainWindow::openLesson);
    connect(m_catalogue, &LessonCatalogue::openFolderWanted, this, &MainWindow::openLessonDialog);
    connect(m_catalogue, &LessonCatalogue::handoutWanted, m_exports, &WindowExports::writeHandout);
    connect(m_catalogue, &LessonCatalogue::closeWanted, this, &MainWindow::closeLesson);
    m_recent = new RecentFiles(m_ui->menuRecent, this);
    connect(m_recent, &RecentFiles::openWanted, this, &MainWindow::openScene);
    m_covering = new AnswerCovering(&m_controller, named, panels(), this);
    m_exports->setCovering(m_covering);
    connect(m_covering, &AnswerCovering::mistakesWithheld, m_statusReport,
            &StatusReport::setMistakesWithheld);
    connect(m_covering, &AnswerCovering::mistakesWithheld, m_viewport->compareView(),
            &CompareView::setMistakesWithheld);
    new DebuggerKeys(this, m_viewport->views().first());

    loadSettings();
    updateStepInfo();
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
    std::vector<LoadError> errors;
    const bool inLesson = m_lesson->hasLesson();
    // Taken before the lesson's first step sets a view of its own.
    BeforeLesson before{m_viewport->view(), nullptr, Settings(), windowTitle()};
    if (m_controller.hasTrace()) {
        before.scene = m_controller.trace().scene;
        before.settings = m_controller.settings();
    }
    if (!m_lesson->openLesson(path, errors)) {
        QStringList lines;
        for (const LoadError& e : errors)
            lines << e.message();
        showError(tr("Cannot open the lesson %1").arg(QFileInfo(path).fileName()),
                  lines.join('\n'));
        return false;
    }
    if (!inLesson)
        m_beforeLesson = before;
    m_lesson->show();
    m_lesson->raise();
    m_lesson->setNeighbours(!LessonCatalogue::before(path).isEmpty(),
                            !LessonCatalogue::after(path).isEmpty());
    QSettings().setValue("lastLesson", path);
    return true;
}

void MainWindow::closeLesson()
{
    // The lesson's scene and settings were set aside for it: the ones before come back (or,
    // with nothing open before, the defaults on the lesson's scene).
    if (!m_lesson->hasLesson())
        return;
    m_lesson->closeLesson();
    if (m_beforeLesson && m_beforeLesson->scene) {
        m_controller.setScene(m_beforeLesson->scene, m_beforeLesson->settings);
        setWindowTitle(m_beforeLesson->title);
    } else if (m_controller.hasTrace()) {
        m_controller.edits()->clear(); // edits made in the lesson were of its settings
        m_controller.setSettings(Settings());
        setWindowTitle(
            tr("%1 - PipeStep")
                .arg(QFileInfo(QString::fromStdString(m_controller.trace().scene->sourcePath))
                         .fileName()));
    }
    if (m_beforeLesson)
        m_viewport->setView(m_beforeLesson->view);
    m_beforeLesson.reset();
}

void MainWindow::openLessonDialog()
{
    const QString folder =
        QFileDialog::getExistingDirectory(this, tr("Open a lesson folder"), shippedLessonsFolder());
    if (!folder.isEmpty())
        openLesson(folder);
}

void MainWindow::nextLesson()
{
    const QString next = LessonCatalogue::after(m_lesson->path());
    if (!next.isEmpty())
        openLesson(next);
    else
        statusBar()->showMessage(tr("That was the last lesson."), 4000);
}

void MainWindow::previousLesson()
{
    // Back from a lesson's first step: the previous lesson, at its last step.
    const QString before = LessonCatalogue::before(m_lesson->path());
    if (!before.isEmpty() && openLesson(before))
        m_lesson->showStep(m_lesson->stepCount() - 1);
}

void MainWindow::openFirstLessonOnFirstStart()
{
    QSettings settings;
    if (settings.value("lessonOffered", false).toBool())
        return;
    settings.setValue("lessonOffered", true);
    const QStringList all = shippedLessons();
    if (!all.isEmpty())
        openLesson(all.first());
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
    // A large file is read on the worker; the scene shown stays until the new one is ready.
    if (QFileInfo(path).size() >= m_backgroundOpening) {
        m_opener.open(path);
        return true;
    }
    auto scene = std::make_shared<Scene>();
    LoadError error;
    if (!loadScene(path, *scene, error)) {
        showError(tr("Cannot open %1").arg(QFileInfo(path).fileName()), error.message());
        return false;
    }
    return showScene(path, scene);
}

bool MainWindow::showScene(const QString& path, std::shared_ptr<const Scene> scene)
{
    // A new scene starts from the default settings, whatever was set before; how the window
    // looks (the colormap, the views, the granularity, the layout) is the user's and stays.
    // It leaves a lesson, and the lesson's settings with it.
    const bool leavingTheLesson = m_lesson->hasLesson();
    m_controller.setScene(scene, Settings());
    if (!m_controller.isRunning() &&
        (!m_controller.hasTrace() || m_controller.trace().scene != scene))
        return false; // refused, and said why; the scene before is still open
    if (leavingTheLesson) {
        m_lesson->closeLesson();
        if (m_beforeLesson)
            m_viewport->setView(m_beforeLesson->view); // the run before is not: a scene opened
        m_beforeLesson.reset();
    }
    setWindowTitle(tr("%1 - PipeStep").arg(QFileInfo(path).fileName()));
    m_recent->add(QFileInfo(path).absoluteFilePath());
    // What the reader noticed (a material file missing, faces not flat) is said with it, long
    // enough to read; the rest is check's to list.
    QString opened = tr("Opened %1: %2 polygons").arg(path).arg(scene->polygons.size());
    const std::vector<SceneWarning>& warnings = scene->readWarnings;
    if (!warnings.empty())
        opened +=
            tr(". Warning: %1").arg(QString::fromStdString(warnings.front().what)) +
            (warnings.size() > 1
                 ? tr(" (and %1 more: pipestep-cli check lists them)").arg(warnings.size() - 1)
                 : QString());
    const int shown = warnings.empty() ? 4000 : 15000;
    if (m_controller.isRunning()) {
        // Not opened until its run is there: the scene before is still shown.
        statusBar()->showMessage(tr("Opening %1: %2 polygons read, running the pipeline...")
                                     .arg(path)
                                     .arg(scene->polygons.size()));
        auto once = std::make_shared<QMetaObject::Connection>();
        *once = connect(&m_controller, &StepController::runFinished, this,
                        [this, once, opened, shown](bool cancelled) {
                            disconnect(*once);
                            if (!cancelled)
                                statusBar()->showMessage(opened, shown);
                        });
        return true;
    }
    statusBar()->showMessage(opened, shown);
    return true;
}

void MainWindow::openSceneDialog()
{
    const QString path = QFileDialog::getOpenFileName(
        this, tr("Open a scene"), QString(),
        tr("Scenes (*.txt *.obj);;COMP261 scenes (*.txt);;Wavefront OBJ (*.obj);;All files (*)"));
    if (!path.isEmpty())
        openScene(path);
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

void MainWindow::updateStepInfo()
{
    const bool has = m_controller.hasTrace();
    m_ui->actionResetSettings->setEnabled(has && !(m_controller.settings() == Settings()));
    for (QAction* action : {m_ui->actionExport, m_ui->actionCopyViewport})
        action->setEnabled(has);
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
