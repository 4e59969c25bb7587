// SPDX-License-Identifier: MIT
#include "stepcontroller.h"

#include "runlimits.h"
#include "settingsedit.h"

#include <QTimer>
#include <QtConcurrent/QtConcurrentRun>

#include <algorithm>

namespace pipestep {

StepController::StepController(QObject* parent) : QObject(parent), m_limits(defaultRunLimits())
{
    m_workers.setMaxThreadCount(1); // one run at a time: a cancelled one stops first
    m_dropSpare = new QTimer(this);
    m_dropSpare->setSingleShot(true);
    m_dropSpare->setInterval(2000); // no re-run for a while: its memory goes back
    connect(m_dropSpare, &QTimer::timeout, this, [this] { m_spare.reset(); });
    m_progressTimer = new QTimer(this);
    m_progressTimer->setInterval(50);
    connect(m_progressTimer, &QTimer::timeout, this, &StepController::pollProgress);
    connect(&m_watcher, &QFutureWatcher<Result>::finished, this, [this] {
        m_progressTimer->stop();
        m_running = false;
        const Result result = m_watcher.result();
        const bool cancelled =
            m_control->cancelled || result.outcome.status == RunStatus::Cancelled;
        emit runFinished(cancelled);
        if (!cancelled && result.trace) {
            adopt(result.trace, result.trace);
        } else if (!cancelled && !m_rerunWanted) {
            refuse(result.outcome.refusal);
        } else if (!m_rerunWanted && m_cursor) {
            // Cancelled: the settings go back to those of the run that is still shown.
            m_scene = m_cursor->trace().scene;
            m_settings = m_cursor->trace().settings;
            emit traceChanged();
        }
        if (m_rerunWanted) {
            m_rerunWanted = false;
            startRun();
        }
    });
}

StepController::~StepController()
{
    if (m_control)
        m_control->cancelled = true;
    m_watcher.waitForFinished();
}

void StepController::setScene(std::shared_ptr<const Scene> scene, const Settings& settings)
{
    m_edits.clear(); // the edits were of another scene
    m_scene = std::move(scene);
    m_settings = settings;
    m_keep = Step{Stage::Input};
    m_selectedPolygon = -1;
    m_selectedPixel.reset();
    startRun();
}

void StepController::showRun(std::shared_ptr<const Scene> scene, std::shared_ptr<const Trace> trace)
{
    cancelRun();
    m_edits.clear();
    m_scene = std::move(scene);
    m_settings = trace->settings;
    m_keep = Step{Stage::Input};
    adopt(std::move(trace));
}

void StepController::setSettings(const Settings& settings)
{
    // m_keep stays the step last asked for: undoing a change that had to move the cursor (a
    // scanline the polygon no longer has) brings it back.
    m_settings = settings;
    startRun();
}

void StepController::editSettings(const Settings& settings, const QString& what, bool viewChange)
{
    if (!m_scene || settings == m_settings)
        return;
    // Settings out of core's limits are refused by the run, saying why; nothing to undo.
    if (validate(settings)) {
        setSettings(settings);
        return;
    }
    m_edits.push(new SettingsEdit(this, m_settings, settings, what,
                                  viewChange ? SettingsEdit::View : SettingsEdit::Other));
}

void StepController::cancelRun()
{
    if (m_control)
        m_control->cancelled = true;
    m_rerunWanted = false;
}

StepController::Result StepController::makeRun(std::shared_ptr<const Scene> scene,
                                               const Settings& settings, RunControl* control,
                                               const RunLimits& limits,
                                               std::shared_ptr<Trace> reuse)
{
    Result result;
    std::shared_ptr<Trace> trace = reuse ? std::move(reuse) : std::make_shared<Trace>();
    try {
        result.outcome = run(std::move(scene), settings, *trace, control, limits);
    } catch (const std::bad_alloc&) {
        // The system gave less than it said it had: refused like a run too large, the run
        // shown before kept.
        result.outcome = {RunStatus::Refused, notEnoughMemory};
        trace.reset();
    }
    if (result.outcome.done())
        result.trace = std::move(trace);
    return result;
}

void StepController::refuse(const std::string& why)
{
    // The run that was shown stays, and so do its scene and settings.
    m_scene = m_cursor ? m_cursor->trace().scene : nullptr;
    if (m_cursor)
        m_settings = m_cursor->trace().settings;
    emit traceChanged();
    emit runRefused(QString::fromStdString(why));
}

void StepController::startRun()
{
    if (!m_scene)
        return;
    if (m_running) {
        // The latest settings win: stop this run and start again when it has stopped.
        m_control->cancelled = true;
        m_rerunWanted = true;
        return;
    }
    const double work =
        static_cast<double>(m_scene->polygons.size()) * m_settings.width * m_settings.height;
    // Room is kept for what the window draws and exports of it.
    RunLimits limits = m_limits;
    keepRoomForPictures(limits, static_cast<uint64_t>(m_settings.width) * m_settings.height);
    if (work < m_backgroundWork) {
        const Result result = makeRun(m_scene, m_settings, nullptr, limits, std::move(m_spare));
        if (result.trace)
            adopt(result.trace, result.trace);
        else
            refuse(result.outcome.refusal);
        return;
    }
    m_control = std::make_shared<RunControl>();
    m_running = true;
    emit runStarted();
    m_progressTimer->start();
    auto runIt = [scene = m_scene, settings = m_settings, control = m_control, limits,
                  reuse = std::move(m_spare)]() mutable {
        return makeRun(scene, settings, control.get(), limits, std::move(reuse));
    };
    m_watcher.setFuture(QtConcurrent::run(&m_workers, std::move(runIt)));
}

void StepController::pollProgress()
{
    if (m_control && m_scene)
        emit runProgress(m_control->polygonsDone, static_cast<int>(m_scene->polygons.size()));
}

void StepController::adopt(std::shared_ptr<const Trace> trace, std::shared_ptr<Trace> own)
{
    std::shared_ptr<Trace> before = std::move(m_shownOwn);
    m_shownOwn = std::move(own);
    m_cursor.emplace(trace);
    m_cursor->seek(Cursor::nearestIndex(*trace, m_keep));
    if (m_selectedPolygon >= trace->polygonCount())
        m_selectedPolygon = -1;
    if (m_selectedPixel &&
        (m_selectedPixel->x() >= trace->width() || m_selectedPixel->y() >= trace->height()))
        m_selectedPixel.reset();
    const Step now = m_cursor->step();
    if (now.polygon >= 0)
        m_selectedPolygon = now.polygon;
    emit traceChanged();
    // Every panel has let go of the run before: when nothing else holds it (a lesson's, an
    // export's), the next run writes over it.
    if (before && before.use_count() == 1) {
        m_spare = std::move(before);
        m_dropSpare->start();
    }
}

void StepController::moved(int64_t before)
{
    if (m_cursor->index() == before)
        return;
    m_keep = m_cursor->step();
    // The selection follows the cursor into each polygon it reaches.
    if (m_keep.polygon >= 0 && m_keep.polygon != m_selectedPolygon) {
        m_selectedPolygon = m_keep.polygon;
        emit polygonSelected(m_selectedPolygon);
    }
    emit cursorChanged();
}

void StepController::setStepLimit(std::optional<int64_t> limit, const QString& why)
{
    m_stepLimit = limit;
    m_limitWhy = why;
}

int64_t StepController::heldAt(int64_t target, int64_t before)
{
    if (!m_stepLimit || target <= *m_stepLimit || target <= before)
        return target;
    emit held(m_limitWhy);
    return std::max(before, *m_stepLimit);
}

void StepController::step(bool forward, Granularity granularity)
{
    if (!m_cursor)
        return;
    const int64_t before = m_cursor->index();
    if (forward)
        m_cursor->stepForward(granularity);
    else
        m_cursor->stepBack(granularity);
    if (const int64_t at = heldAt(m_cursor->index(), before); at != m_cursor->index())
        m_cursor->seek(at);
    moved(before);
}

void StepController::stepForward()
{
    step(true, m_granularity);
}

void StepController::stepBack()
{
    step(false, m_granularity);
}

void StepController::runToEnd()
{
    if (m_cursor)
        seek(m_cursor->stepCount() - 1);
}

void StepController::reset()
{
    seek(0);
}

void StepController::nextStage()
{
    step(true, Granularity::Stage);
}

void StepController::previousStage()
{
    step(false, Granularity::Stage);
}

void StepController::seek(qint64 index)
{
    if (!m_cursor)
        return;
    const int64_t before = m_cursor->index();
    m_cursor->seek(heldAt(index, before));
    moved(before);
}

void StepController::goTo(const Step& step)
{
    if (!m_cursor)
        return;
    const int64_t index = Cursor::indexOf(m_cursor->trace(), step);
    seek(index >= 0 ? index : Cursor::nearestIndex(m_cursor->trace(), step));
}

void StepController::setGranularity(Granularity granularity)
{
    if (granularity == m_granularity)
        return;
    m_granularity = granularity;
    emit granularityChanged(granularity);
}

void StepController::selectPolygon(int polygon)
{
    if (!m_cursor || polygon == m_selectedPolygon || polygon >= m_cursor->trace().polygonCount())
        return;
    m_selectedPolygon = polygon;
    emit polygonSelected(polygon);
}

void StepController::clearPixel()
{
    if (!m_selectedPixel)
        return;
    m_selectedPixel.reset();
    emit pixelSelected(QPoint(-1, -1));
}

void StepController::selectPixel(QPoint pixel)
{
    if (!m_cursor || pixel.x() < 0 || pixel.y() < 0 || pixel.x() >= m_cursor->trace().width() ||
        pixel.y() >= m_cursor->trace().height())
        return;
    m_selectedPixel = pixel;
    emit pixelSelected(pixel);
}

} // namespace pipestep
