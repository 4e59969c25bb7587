// SPDX-License-Identifier: MIT
#pragma once

#include "panelregistry.h"
#include "panels.h"
#include "sceneopening.h"
#include "stepcontroller.h"

#include <QMainWindow>

namespace Ui {
class MainWindow;
}

namespace pipestep {

class ImageCompare;
class StatusReport;
class ImageComparePanel;

class LessonCatalogue;
class RecentFiles;
class PresentationMode;
class WindowExports;
class CompareRun;
class CompareActions;
class AnswerCovering;
class WindowTidy;
class LessonSession;

// The debugger: menus, the stepping toolbar with its timeline, and the panels, every one
// following the one StepController.
class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit MainWindow(QWidget* parent = nullptr);
    ~MainWindow() override;

    StepController& controller() { return m_controller; }
    SceneOpener& opener() { return m_scenes->opener(); }
    // Files this large or larger are read on a worker thread.
    void setBackgroundOpening(qint64 bytes) { m_scenes->setBackgroundOpening(bytes); }
    ViewportPanel* viewportPanel() const { return m_viewport; }
    CompareRun* compareRun() const { return m_compare; }
    CompareActions* compareActions() const { return m_compareActions; }
    PipelinePanel* pipelinePanel() const { return m_pipeline; }
    PolygonsPanel* polygonsPanel() const { return m_polygons; }
    MatrixPanel* matrixPanel() const { return m_matrix; }
    ShadingPanel* shadingPanel() const { return m_shading; }
    EdgeListPanel* edgeListPanel() const { return m_edgeList; }
    PixelPanel* pixelPanel() const { return m_pixel; }
    ImageComparePanel* imageComparePanel() const { return m_imageComparePanel; }
    ImageCompare* imageCompare() const { return m_imageCompare; }
    // File > Compare with an image...: false, and why in a message, when it cannot.
    bool compareWithImage(const QString& path);
    ScenePanel* scenePanel() const { return m_scene; }
    LessonPanel* lessonPanel() const { return m_lesson; }
    QList<QDockWidget*> panels() const;

public slots:
    // Opens a scene file; on failure says why in a dialog and keeps the scene that was open.
    // A large file is read on a worker (true: it is being read), with progress and Cancel.
    bool openScene(const QString& path);
    void openSceneDialog();
    bool exportSnapshotTo(const QString& folder);
    WindowExports* exports() const { return m_exports; }
    void copyViewport();
    void setPresentation(bool on);
    void resetLayout();
    void showShortcuts();
    // Opens a lesson (its folder); on failure a dialog lists what is wrong.
    bool openLesson(const QString& path);
    void closeLesson();
    // The open lesson's handout (or, without answers, a worksheet) as pipestep-cli lesson
    // writes it.
    bool writeHandoutTo(const QString& folder, bool answers);
    // The first time the window opens, with nothing asked for, lesson 1 is opened.
    void openFirstLessonOnFirstStart();

protected:
    bool event(QEvent* event) override;
    void closeEvent(QCloseEvent* event) override;
    void dragEnterEvent(QDragEnterEvent* event) override;
    void dropEvent(QDropEvent* event) override;

private:
    QDockWidget* panelNamed(const QString& name) const;
    PanelRegistry m_registry;
    void createPanels();
    Panels namedPanels() const; // the panels a lesson step or an export names
    void arrangePanels();
    void createToolBars();
    void createEditActions();
    void createFileActions();
    void connectHelpAndView();
    void connectRuns();
    void connectLessons();
    void updateActions(); // every action's enable rule but stepping's and comparing's
    void showError(const QString& title, const QString& text);
    void showPanel(const QString& name);
    void loadSettings();
    void saveSettings();

    Ui::MainWindow* m_ui;
    StepController m_controller;
    CompareRun* m_compare = nullptr;
    CompareActions* m_compareActions = nullptr;
    ViewportPanel* m_viewport;
    PipelinePanel* m_pipeline;
    PolygonsPanel* m_polygons;
    MatrixPanel* m_matrix;
    ShadingPanel* m_shading;
    EdgeListPanel* m_edgeList;
    PixelPanel* m_pixel;
    ImageCompare* m_imageCompare = nullptr;
    StatusReport* m_statusReport = nullptr;
    ImageComparePanel* m_imageComparePanel = nullptr;
    QAction* m_differenceAction = nullptr; // View > Difference
    QString m_animationTip;                // the form's, while the animation can be made
    ScenePanel* m_scene;
    LessonPanel* m_lesson;
    LessonCatalogue* m_catalogue;
    SceneOpening* m_scenes = nullptr;
    PresentationMode* m_presentation;
    WindowExports* m_exports;
    AnswerCovering* m_covering;
    WindowTidy* m_tidy = nullptr;
    QByteArray m_defaultState;
    LessonSession* m_lessons = nullptr;
    QString m_lessonPanel; // the panel the lesson's step brought forward last
};

} // namespace pipestep
