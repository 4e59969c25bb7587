// SPDX-License-Identifier: MIT
#pragma once

#include "cursor.h"
#include "pipeline.h"
#include "scene.h"
#include "settings.h"

#include <QFutureWatcher>
#include <QObject>
#include <QPoint>
#include <QThreadPool>
#include <QTimer>
#include <QUndoStack>

#include <memory>
#include <optional>

namespace pipestep {

// Owns the scene, its settings, the Trace of their run and the one Cursor every panel follows.
// Changing a setting re-runs the pipeline (on a worker thread when the scene is big) and keeps
// the cursor at the same logical step.
class StepController : public QObject {
    Q_OBJECT
public:
    explicit StepController(QObject* parent = nullptr);
    ~StepController() override;

    bool hasTrace() const { return m_cursor.has_value(); }
    const Trace& trace() const { return m_cursor->trace(); }
    std::shared_ptr<const Trace> tracePointer() const
    {
        return m_cursor ? m_cursor->tracePointer() : nullptr;
    }
    const Scene& scene() const { return *m_scene; }
    const Settings& settings() const { return m_settings; }
    const Cursor& cursor() const { return *m_cursor; }
    Step step() const { return m_cursor->step(); }
    int64_t index() const { return m_cursor->index(); }
    int64_t stepCount() const { return m_cursor->stepCount(); }
    Granularity granularity() const { return m_granularity; }
    int selectedPolygon() const { return m_selectedPolygon; }
    std::optional<QPoint> selectedPixel() const { return m_selectedPixel; }
    // A run is on a worker and its result not yet taken (the worker may be done already).
    bool isRunning() const { return m_running; }

    // The thread runs go to: one of the controller's own, so a run never waits behind the
    // painting Qt does on its shared pool, nor holds it up.
    QThreadPool* workers() { return &m_workers; }
    // Runs at or above this many polygons x pixels go to a worker thread.
    void setBackgroundWork(double polygonPixels) { m_backgroundWork = polygonPixels; }
    // What a run may cost; a larger one is refused and the run before it stays.
    void setLimits(const RunLimits& limits) { m_limits = limits; }
    const RunLimits& limits() const { return m_limits; }
    // The user's edits of the settings of this scene, for Edit > Undo and Redo; a new scene or
    // a lesson's run starts it afresh.
    QUndoStack* edits() { return &m_edits; }
    // The user changed the settings: they run, and the change can be undone. `what` names it
    // for the Edit menu ("Undo ambient"); a view change merges with the one just before.
    void editSettings(const Settings& settings, const QString& what, bool viewChange = false);
    // No move forward goes past step `limit` (a lesson's question asked there is open, and
    // what follows would show its answer); `why` says so when a move is held there. Moves
    // back, and every move without a limit, are the user's.
    void setStepLimit(std::optional<int64_t> limit, const QString& why = QString());
    std::optional<int64_t> stepLimit() const { return m_stepLimit; }

public slots:
    void setScene(std::shared_ptr<const Scene> scene, const Settings& settings);
    void setSettings(const Settings& settings);
    // A run made elsewhere (a lesson runs its steps ahead): shown as it is, at its start.
    void showRun(std::shared_ptr<const Scene> scene, std::shared_ptr<const Trace> trace);
    void cancelRun();

    void stepForward();
    void stepBack();
    void runToEnd();
    void reset();
    void nextStage();
    void previousStage();
    void seek(qint64 index);
    void goTo(const Step& step);
    void setGranularity(Granularity granularity);
    void selectPolygon(int polygon);
    void selectPixel(QPoint pixel);
    void clearPixel();

signals:
    void traceChanged();  // a new run: scene, settings or both changed
    void cursorChanged(); // another step of the same run
    void polygonSelected(int polygon);
    void pixelSelected(QPoint pixel);
    void granularityChanged(Granularity granularity);
    void runStarted();
    void runProgress(int polygonsDone, int polygonCount);
    void runFinished(bool cancelled);
    // A run could not be made (too large, or out of what the arithmetic holds): the scene and
    // settings of the run shown before are back.
    void runRefused(const QString& why);
    // A move forward stopped at the step limit: `why` is the lesson's reason.
    void held(const QString& why);

private:
    // What a worker hands back.
    struct Result {
        std::shared_ptr<Trace> trace; // null unless done
        RunOutcome outcome;
    };
    // Fills `reuse` when given (a Trace nobody shows any more), else a new Trace.
    static Result makeRun(std::shared_ptr<const Scene> scene, const Settings& settings,
                          RunControl* control, const RunLimits& limits,
                          std::shared_ptr<Trace> reuse);
    void refuse(const std::string& why);
    void startRun();
    void adopt(std::shared_ptr<const Trace> trace, std::shared_ptr<Trace> own = nullptr);
    void step(bool forward, Granularity granularity);
    void moved(int64_t before);
    int64_t heldAt(int64_t target, int64_t before);
    void pollProgress();

    std::shared_ptr<const Scene> m_scene;
    Settings m_settings;
    std::optional<Cursor> m_cursor;
    // The Trace shown, when this controller made it, and the one shown before it, kept a
    // moment for the next run to write over: a drag of the view re-runs many times a second,
    // and fresh memory costs more than the run (a 1080p z-buffer's first touch, ~38 ms).
    std::shared_ptr<Trace> m_shownOwn;
    std::shared_ptr<Trace> m_spare;
    QTimer* m_dropSpare = nullptr;
    Granularity m_granularity = Granularity::Polygon;
    int m_selectedPolygon = -1;
    std::optional<QPoint> m_selectedPixel;
    Step m_keep; // the step to come back to after a re-run
    std::optional<int64_t> m_stepLimit;
    QString m_limitWhy;

    double m_backgroundWork = 2e9;
    RunLimits m_limits;
    QThreadPool m_workers;
    QFutureWatcher<Result> m_watcher;
    std::shared_ptr<RunControl> m_control;
    bool m_rerunWanted = false;
    bool m_running = false;
    QTimer* m_progressTimer = nullptr;
    QUndoStack m_edits;
};

} // namespace pipestep
