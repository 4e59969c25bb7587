// SPDX-License-Identifier: MIT
// The window's runs, edits and files: exports, a bad file, undo, a drag, runs too large or slow,
// recent files.
#include "animationdialog.h"
#include "edgelistpanel.h"
#include "matrixpanel.h"
#include "polygonspanel.h"
#include "rasterview.h"
#include "scenepanel.h"
#include "shadingpanel.h"
#include "viewportpanel.h"
#include "windowexports.h"
#include "windowtest.h"

#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QImageReader>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QProgressDialog>
#include <QPushButton>
#include <QRegularExpression>
#include <QSemaphore>
#include <QSettings>
#include <QSignalSpy>
#include <QSpinBox>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTest>
#include <QThreadPool>
#include <QTimer>

using namespace pipestep;
using namespace pipestep::windowtest;

class TestWindowRuns : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    void init();
    void cleanup();
    void exportFromTheGui();
    void aFailedExportLeavesTheEarlierSnapshot();
    void exportThroughTheDialog();
    void anAnimationThroughItsDialog();
    void anAnimationCanBeCancelled();
    void badFileKeepsTheOldScene();
    void changingASettingKeepsTheStep();
    void aShinySurfaceFromTheScenePanel();
    void aMistakeFromTheScenePanel();
    void undoingASettingComesBackToTheStep();
    void everyEditCanBeUndone();
    void aDragWritesOverTheRunBefore();
    void aRunTooLargeIsRefusedAndTheOldOneStays();
    void aBigTraceShowsItsSizeInTheStatusBar();
    void bigRunsGoToAWorkerAndCanBeCancelled();
    void largeFilesAreReadOnAWorker();
    void recentFilesAreRemembered();
    void aReadersWarningIsInTheStatusBar();
    void aSceneIsOpenedOnlyOnceItsRunIsThere();

private:
    QTemporaryDir m_settings;
    MainWindow* m_window = nullptr;
};

void TestWindowRuns::initTestCase()
{
    const QString problem = prepareWindowTests(m_settings.path());
    QVERIFY2(problem.isEmpty(), qPrintable(problem));
}

void TestWindowRuns::init()
{
    m_window = openWindow();
    QVERIFY(m_window);
}

void TestWindowRuns::cleanup()
{
    delete m_window;
    m_window = nullptr;
}

void TestWindowRuns::exportFromTheGui()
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

void TestWindowRuns::aFailedExportLeavesTheEarlierSnapshot()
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

void TestWindowRuns::exportThroughTheDialog()
{
    QTemporaryDir folder;
    // The dialog blocks in its own loop: look for it until it is there, however slow.
    QTimer answer; // the folder dialog, answered as a user would
    answerFolderDialogs(answer, folder.path());
    QTest::keyClick(m_window, Qt::Key_E, Qt::ControlModifier);
    QTRY_VERIFY(QFileInfo::exists(folder.filePath("manifest.json")));
}

void TestWindowRuns::anAnimationThroughItsDialog()
{
    QTemporaryDir folder;
    const QString gif = folder.filePath("blocks.gif");
    StepController& c = m_window->controller();
    c.seek(static_cast<int>(Stage::Cull));
    const int visible = c.trace().statusCount(PolygonStatus::Visible);
    auto* action = m_window->findChild<QAction*>("actionExportAnimation");
    QVERIFY(action && action->isEnabled());
    // The dialog, then the file dialog, each in a loop of its own: answered as they come.
    QString from, summary;
    int frames = -1;
    bool chosen = false;
    QTimer answer;
    answer.setInterval(100);
    // Each dialog answered as it comes, however slowly it comes up: the file dialog again at
    // every tick until the GIF is there.
    connect(&answer, &QTimer::timeout, this, [&] {
        for (QWidget* w : QApplication::topLevelWidgets()) {
            if (!w->isVisible())
                continue;
            if (auto* dialog = qobject_cast<AnimationDialog*>(w); dialog && !chosen) {
                chosen = true;
                from = dialog->findChild<QLabel*>("fromLabel")->text();
                // A frame per scanline, typed; then back to one per polygon with the keyboard.
                auto* by = dialog->findChild<QComboBox*>("byCombo");
                by->setFocus();
                QTest::keyClick(by, Qt::Key_Down);
                QCOMPARE(by->currentText(), QString("scanline"));
                const int scanlines = dialog->frameCount();
                QTest::keyClick(by, Qt::Key_Up);
                QVERIFY(dialog->frameCount() < scanlines);
                frames = dialog->frameCount();
                summary = dialog->summary();
                QTest::mouseClick(
                    dialog->findChild<QDialogButtonBox*>("buttons")->button(QDialogButtonBox::Save),
                    Qt::LeftButton);
            } else if (auto* files = qobject_cast<QFileDialog*>(w)) {
                // Typed into its file name box, as a user does.
                auto* name = files->findChild<QLineEdit*>("fileNameEdit");
                QVERIFY(name);
                if (name->text() != gif) {
                    name->clear();
                    QTest::keyClicks(name, gif);
                }
                QMetaObject::invokeMethod(files, "accept", Qt::QueuedConnection);
            }
        }
    });
    answer.start();
    QTest::keyClick(m_window, Qt::Key_E, Qt::ControlModifier | Qt::ShiftModifier);
    QTRY_VERIFY(QFileInfo::exists(gif));
    answer.stop();
    QCOMPARE(from, QString("step 4 of %1: Cull").arg(c.stepCount()));
    // From the cull step, by polygon: it, each visible polygon drawn, the image.
    QCOMPARE(frames, 1 + visible + 1);
    QVERIFY2(summary.startsWith(QString("%1 frames of ").arg(frames)), qPrintable(summary));
    QImageReader reader(gif, "gif");
    QCOMPARE(reader.imageCount(), frames);
    QTRY_VERIFY(m_window->statusBar()->currentMessage().startsWith("Animation written to"));

    // In a lesson it would play past what the questions ask: not offered there.
    QVERIFY(m_window->openLesson(PIPESTEP_SOURCE_DIR "/lessons/05-hidden-polygons"));
    QVERIFY(!action->isEnabled());
    m_window->closeLesson();
    QVERIFY(action->isEnabled());
}

void TestWindowRuns::anAnimationCanBeCancelled()
{
    // A turntable of the monkey, 300 runs: long enough to be cancelled half way.
    QVERIFY(m_window->openScene(PIPESTEP_COURSE_SCENES "/comp261-a-monkey.txt"));
    QTemporaryDir folder;
    const QString gif = folder.filePath("turn.gif");
    AnimationOptions options;
    options.turntable = Turntable{0, 359, 300};
    QTimer cancel;
    cancel.setInterval(50);
    int seen = -1;
    connect(&cancel, &QTimer::timeout, this, [&] {
        auto* progress = m_window->findChild<QProgressDialog*>("animationProgress");
        if (!progress || !progress->isVisible() || progress->value() < 2)
            return;
        cancel.stop();
        seen = progress->value();
        QCOMPARE(progress->maximum(), 300);
        QTest::mouseClick(progress->findChild<QPushButton*>(), Qt::LeftButton);
    });
    cancel.start();
    QVERIFY(!m_window->exports()->exportAnimationTo(gif, options));
    QVERIFY2(seen >= 2 && seen < 300, qPrintable(QString::number(seen)));
    QVERIFY(!QFileInfo::exists(gif));
    QCOMPARE(QDir(folder.path()).entryList(QDir::AllEntries | QDir::Hidden | QDir::NoDotAndDotDot),
             QStringList());
    QCOMPARE(m_window->statusBar()->currentMessage(),
             QString("Animation cancelled: nothing written"));
}

void TestWindowRuns::badFileKeepsTheOldScene()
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

void TestWindowRuns::changingASettingKeepsTheStep()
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

void TestWindowRuns::aShinySurfaceFromTheScenePanel()
{
    // ks typed into the Scene panel: the run is shiny, the Shading panel works out each
    // light's r and its power, the ledger has a spec column a light with the run's numbers.
    StepController& c = m_window->controller();
    const int p = c.trace().visiblePolygons[0];
    c.goTo({Stage::Shade, p});
    ScenePanel* scene = m_window->scenePanel();
    scene->show();
    scene->raise();
    auto* strength = scene->findChild<QDoubleSpinBox*>("specularStrength");
    auto* exponent = scene->findChild<QDoubleSpinBox*>("specularExponent");
    QCOMPARE(strength->value(), 0.0); // matte, the lecture's, unless asked
    QVERIFY(!m_window->shadingPanel()->text().contains("r_"));
    strength->setFocus();
    strength->selectAll();
    QTest::keyClicks(strength, "0.6");
    QTest::keyClick(strength, Qt::Key_Return);
    exponent->setFocus();
    exponent->selectAll();
    QTest::keyClicks(exponent, "30");
    QTest::keyClick(exponent, Qt::Key_Return);
    QCOMPARE(c.trace().settings.specular, (Specular{0.6, 30}));
    QCOMPARE(c.step(), (Step{Stage::Shade, p}));
    const QString shading = m_window->shadingPanel()->text();
    QVERIFY2(shading.contains("r1 = 2 (n^ . d^1) n^ - d^1 = 2 \u00d7 ") &&
                 shading.contains("r1 . v = -rz = "),
             qPrintable(shading));
    QVERIFY(shading.contains("ks = 0.6, p = 30"));
    const PolygonTableModel& ledger = m_window->polygonsPanel()->model();
    const int spec = PolygonTableModel::FirstCosine + 1; // one light: cos, then spec
    QCOMPARE(ledger.headerData(spec, Qt::Horizontal).toString(), QString("spec"));
    QCOMPARE(ledger.index(p, spec).data(Qt::UserRole).toDouble(), c.trace().highlightPower(p, 0));
    QCOMPARE(ledger.index(p, ledger.colourColumn()).data(Qt::UserRole).toDouble(),
             c.trace().polygons[p].colour.r);
    // Back to matte: no spec column.
    strength->setValue(0);
    QVERIFY(!c.trace().shiny());
    QCOMPARE(ledger.headerData(spec, Qt::Horizontal).toString(), QString("R"));
}

void TestWindowRuns::aMistakeFromTheScenePanel()
{
    // What if...: a mistake ticked in the Scene panel runs the pipeline with it; the status bar
    // names it, and unticking it (or undoing) gives the lecture's run back, pixel for pixel.
    StepController& c = m_window->controller();
    const std::vector<int32_t> lecture = c.trace().finalBuffers.owner;
    ScenePanel* scene = m_window->scenePanel();
    scene->show();
    scene->raise();
    auto* cut = scene->findChild<QCheckBox*>("mistake-truncated-spans");
    QVERIFY(cut);
    QVERIFY(!cut->isChecked());
    QVERIFY(cut->toolTip().contains("ceil(xL)"));
    // The line under each box reads as code is written: cull-sign's "> 0", not "&gt; 0".
    bool greater = false;
    for (const QLabel* line : scene->findChildren<QLabel*>()) {
        QVERIFY2(!line->text().contains("&gt;") || line->textFormat() != Qt::PlainText,
                 qPrintable(line->text()));
        if (line->text().contains("a3 b1 - a1 b3 > 0")) {
            greater = true;
            QCOMPARE(line->textFormat(), Qt::PlainText);
        }
    }
    QVERIFY(greater);
    cut->click();
    QCOMPARE(c.trace().settings.mistakes, mistakeBit(Mistake::TruncatedSpans));
    QVERIFY(m_window->statusBar()->findChild<QLabel*>() != nullptr);
    bool named = false;
    for (const QLabel* label : m_window->statusBar()->findChildren<QLabel*>())
        named = named || label->text().contains("mistakes on purpose: truncated-spans");
    QVERIFY(named);
    // Cut spans draw fewer pixels, never more: at least one pixel of each row's end is lost.
    const std::vector<int32_t>& mistaken = c.trace().finalBuffers.owner;
    const auto drawn = [](const std::vector<int32_t>& owner) {
        return std::count_if(owner.begin(), owner.end(), [](int32_t o) { return o >= 0; });
    };
    QVERIFY(drawn(mistaken) < drawn(lecture));
    cut->click();
    QCOMPARE(c.trace().settings.mistakes, Mistakes{0});
    QVERIFY(c.trace().finalBuffers.owner == lecture);
    cut->click();
    QVERIFY(c.trace().settings.mistakes != 0);
    QTest::keySequence(m_window, QKeySequence::Undo);
    QCOMPARE(c.trace().settings.mistakes, Mistakes{0});
    QVERIFY(!cut->isChecked());
}

void TestWindowRuns::undoingASettingComesBackToTheStep()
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

void TestWindowRuns::everyEditCanBeUndone()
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
    scene->findChild<QDoubleSpinBox*>("specularStrength")->setValue(0.5);
    edited("highlight strength");
    scene->findChild<QDoubleSpinBox*>("specularExponent")->setValue(40);
    edited("highlight exponent");
    LightTableModel& lights = scene->lights();
    QVERIFY(lights.setData(lights.index(0, LightTableModel::X), 0.25));
    edited("light");
    m_window->matrixPanel()->model().addOperation(OperationKind::RotateY);
    edited("operation");
    QCOMPARE(m_window->findChild<QAction*>("actionUndo")->text(),
             QStringLiteral("&Undo add rotate-y 0"));
    // Three quick turns of the view with the keys are one edit.
    m_window->viewportPanel()->setView(ViewportView::Scene);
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

void TestWindowRuns::aDragWritesOverTheRunBefore()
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

void TestWindowRuns::aRunTooLargeIsRefusedAndTheOldOneStays()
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

void TestWindowRuns::aBigTraceShowsItsSizeInTheStatusBar()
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

void TestWindowRuns::bigRunsGoToAWorkerAndCanBeCancelled()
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

void TestWindowRuns::largeFilesAreReadOnAWorker()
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

void TestWindowRuns::recentFilesAreRemembered()
{
    const QStringList recent = QSettings().value("recentFiles").toStringList();
    QCOMPARE(recent.value(0), QFileInfo(courseScene()).absoluteFilePath());
}

void TestWindowRuns::aReadersWarningIsInTheStatusBar()
{
    // An OBJ whose material file is not there: opened, grey, and the status bar says why.
    QTemporaryDir dir;
    QFile obj(dir.filePath("painted.obj"));
    QVERIFY(obj.open(QIODevice::WriteOnly));
    obj.write("mtllib paint.mtl\nusemtl red\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    obj.close();
    QVERIFY(m_window->openScene(obj.fileName()));
    QTRY_VERIFY(m_window->controller().hasTrace() &&
                m_window->controller().trace().scene->sourcePath == obj.fileName().toStdString());
    QCOMPARE(m_window->statusBar()->currentMessage(),
             "Opened " + obj.fileName() +
                 ": 1 polygons. Warning: mtllib 'paint.mtl': cannot open the file: No such file "
                 "or directory; the faces it colours are grey (200 of 255)");
}

void TestWindowRuns::aSceneIsOpenedOnlyOnceItsRunIsThere()
{
    // A run on the worker: "Opening ..." while it runs (the scene before still shown), and
    // "Opened ..." once it is there.
    StepController& c = m_window->controller();
    c.setBackgroundWork(0); // every run goes to the worker
    const QString blocks = PIPESTEP_SOURCE_DIR "/lessons/08-z-buffer/blocks.txt";
    QVERIFY(m_window->openScene(blocks));
    QVERIFY(c.isRunning());
    QVERIFY2(m_window->statusBar()->currentMessage().startsWith(
                 "Opening " + blocks + ": 24 polygons read, running the pipeline"),
             qPrintable(m_window->statusBar()->currentMessage()));
    QTRY_VERIFY(!c.isRunning());
    QCOMPARE(m_window->statusBar()->currentMessage(), "Opened " + blocks + ": 24 polygons");
}

QTEST_MAIN(TestWindowRuns)
#include "tst_windowruns.moc"
