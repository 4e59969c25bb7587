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

QString CompareRun::whatDiffers() const
{
    if (!active() || !m_controller->hasTrace())
        return {};
    if (m_controller->trace().scene.get() != m_scene.get())
        return tr("another scene");
    const Settings& a = m_settings;
    const Settings& b = m_controller->settings();
    QStringList parts;
    if (a.width != b.width || a.height != b.height)
        parts << tr("the window");
    if (!(a.operations == b.operations))
        parts << tr("the operations");
    if (a.viewPitchDegrees != b.viewPitchDegrees || a.viewYawDegrees != b.viewYawDegrees)
        parts << tr("the view");
    if (!(a.lights == b.lights))
        parts << tr("the lights");
    if (a.ambient != b.ambient)
        parts << tr("the ambient light");
    if (a.fit != b.fit)
        parts << tr("the fit");
    if (a.shading != b.shading)
        parts << tr("%1 shading, not %2")
                     .arg(QString::fromStdString(shadingName(b.shading)),
                          QString::fromStdString(shadingName(a.shading)));
    if (!(a.specular == b.specular))
        parts << tr("the highlight");
    return parts.isEmpty() ? tr("nothing yet: change B's settings in the panels")
                           : parts.join(", ");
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
