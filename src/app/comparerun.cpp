// SPDX-License-Identifier: MIT
#include "comparerun.h"

#include "colourimage.h"
#include "stepcontroller.h"

namespace pipestep {

CompareRun::CompareRun(StepController* controller, QObject* parent)
    : QObject(parent), m_controller(controller)
{
    connect(controller, &StepController::traceChanged, this, &CompareRun::follow);
    connect(controller, &StepController::cursorChanged, this, &CompareRun::follow);
}

namespace {
// The rows the writes between two log positions are on, y0 .. y1 - 1: every row of each
// polygon that made one (empty when the positions are the same).
std::pair<int, int> rowsWritten(const Trace& trace, size_t from, size_t to)
{
    if (from == to)
        return {0, 0};
    const size_t lo = std::min(from, to), hi = std::max(from, to);
    int y0 = trace.height(), y1 = 0;
    for (int p = trace.log.polygonOf(lo), last = trace.log.polygonOf(hi - 1); p <= last; ++p) {
        const PolygonRecord& polygon = trace.polygons[p];
        if (polygon.rowCount <= 0)
            continue;
        y0 = std::min(y0, polygon.firstRow);
        y1 = std::max(y1, polygon.firstRow + polygon.rowCount);
    }
    return {y0, y1};
}
} // namespace

void CompareRun::start()
{
    if (m_controller->hasTrace()) {
        m_settings = m_controller->settings();
        begin(m_controller->tracePointer());
    }
}

void CompareRun::startWith(std::shared_ptr<const Trace> a)
{
    if (a) {
        m_settings = a->settings;
        begin(std::move(a));
    }
}

void CompareRun::begin(std::shared_ptr<const Trace> a)
{
    m_scene = a->scene;
    m_paletteA = ownerPalette(*a);
    m_cursor.emplace(std::move(a));
    m_madeB.reset();
    follow();
}

void CompareRun::stop()
{
    if (!active())
        return;
    const Step step = m_controller->step();
    const std::shared_ptr<const Scene> scene = m_scene;
    const Settings settings = m_settings;
    forget();
    // Back to A alone, at the step: the same scene takes A's settings back as an edit (so
    // Undo returns to B), another scene is A's again.
    if (scene.get() == m_controller->trace().scene.get()) {
        if (!(settings == m_controller->settings()))
            m_controller->editSettings(settings, tr("back to run A"));
    } else {
        m_controller->setScene(scene, settings);
    }
    m_controller->goTo(step);
    emit changed();
}

void CompareRun::abandon()
{
    if (!active())
        return;
    forget();
    emit changed();
}

void CompareRun::forget()
{
    m_cursor.reset();
    m_kinds.clear();
    m_imageA = m_imageB = m_difference = QImage();
    m_paletteA.clear();
    m_paletteB.clear();
    m_madeB.reset();
}

QString CompareRun::whatAHas() const
{
    if (!active() || !m_controller->hasTrace())
        return {};
    const std::string change = m_controller->trace().scene.get() == m_scene.get()
                                   ? settingsChange(m_controller->settings(), m_settings)
                                   : std::string();
    return change.empty() ? tr("as it was") : QString::fromStdString(change);
}

QString CompareRun::whatDiffers() const
{
    if (!active() || !m_controller->hasTrace())
        return {};
    if (m_controller->trace().scene.get() != m_scene.get())
        return tr("another scene");
    const std::string change = settingsChange(m_settings, m_controller->settings());
    return change.empty() ? tr("nothing yet: change B's settings in the panels")
                          : QString::fromStdString(change);
}

void CompareRun::follow()
{
    if (!active() || !m_controller->hasTrace())
        return;
    if (m_controller->trace().polygonCount() != a().polygonCount()) {
        abandon(); // another scene opened as usual, not as B: it is shown alone
        return;
    }
    // A at B's step where it has it, else at the nearest one (a polygon culled in A only).
    const Step step = m_controller->step();
    const int64_t index = Cursor::indexOf(a(), step);
    m_sameStep = index >= 0;
    m_cursor->seek(m_sameStep ? index : Cursor::nearestIndex(a(), step));
    const Trace& b = m_controller->trace();
    const Cursor& bCursor = m_controller->cursor();
    const FrameBuffer& bufferA = m_cursor->buffers();
    const FrameBuffer& bufferB = bCursor.buffers();
    if (a().width() != b.width() || a().height() != b.height()) {
        // Nothing compares pixel by pixel: each run's image alone.
        m_imageA = colourImage(a(), bufferA, m_paletteA);
        m_imageB = colourImage(b, bufferB);
        m_kinds.clear();
        m_counts = {};
        m_difference = QImage();
        m_madeB.reset();
        emit changed();
        return;
    }
    // Made again where either run wrote since the last move; all of it for another B.
    const size_t at[2] = {m_cursor->logPosition(), bCursor.logPosition()};
    std::pair<int, int> rows{0, b.height()};
    if (m_madeB.get() != &b) {
        m_madeB = m_controller->tracePointer();
        m_paletteB = ownerPalette(b);
        m_kinds.clear(); // every row
    } else {
        const auto [a0, a1] = rowsWritten(a(), m_madeAt[0], at[0]);
        const auto [b0, b1] = rowsWritten(b, m_madeAt[1], at[1]);
        rows = a0 >= a1   ? std::pair(b0, b1)
               : b0 >= b1 ? std::pair(a0, a1)
                          : std::pair(std::min(a0, b0), std::max(a1, b1));
    }
    m_madeAt[0] = at[0];
    m_madeAt[1] = at[1];
    if (rows.first < rows.second || m_kinds.empty())
        compareRows(bufferA, m_paletteA, bufferB, m_paletteB, rows.first, rows.second, m_imageA,
                    m_imageB, m_difference, m_kinds, m_counts);
    emit changed();
}

} // namespace pipestep
