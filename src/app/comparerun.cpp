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

void CompareRun::start()
{
    if (!m_controller->hasTrace())
        return;
    m_scene = m_controller->trace().scene;
    m_settings = m_controller->settings();
    m_cursor.emplace(m_controller->tracePointer());
    follow();
}

void CompareRun::startWith(std::shared_ptr<const Trace> a)
{
    if (!a)
        return;
    m_scene = a->scene;
    m_settings = a->settings;
    m_cursor.emplace(std::move(a));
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
    Cursor& bCursor = m_controller->cursor();
    m_imageA = colourImage(a(), m_cursor->buffers());
    m_imageB = colourImage(b, bCursor.buffers());
    m_kinds.clear();
    m_counts = {};
    m_difference = QImage();
    if (a().width() == b.width() && a().height() == b.height()) {
        comparePixels(m_cursor->buffers().owner.data(), m_imageA, bCursor.buffers().owner.data(),
                      m_imageB, m_kinds, m_counts);
        m_difference = differencePicture(m_imageA, m_kinds);
    }
    emit changed();
}

} // namespace pipestep
