// SPDX-License-Identifier: MIT
#include "lessonanimations.h"

namespace pipestep {

bool lessonAnimationOptions(const LessonRun& run, size_t step, Colormap colormap,
                            AnimationOptions& options)
{
    const LessonStep& s = run.lesson.steps[step];
    const std::shared_ptr<const Trace> trace = run.trace(step);
    if (!s.animate || !trace)
        return false;
    options = stepAnimationOptions(s, *trace, run.stepIndex[step], colormap, run.limits);
    return true;
}

AnimationOptions stepAnimationOptions(const LessonStep& step, const Trace& trace, int64_t from,
                                      Colormap colormap, const RunLimits& limits)
{
    AnimationOptions options;
    options.from = from;
    options.to = Cursor::indexOf(trace, step.animate->to);
    options.by = step.animate->by;
    options.fps = step.animate->fps;
    const std::string& view = !step.animate->view.empty() ? step.animate->view : step.view;
    options.view = viewportViewNamed(view).value_or(ViewportView::Image);
    options.colormap = colormap;
    options.limits = limits;
    return options;
}

QString animationCaption(const LessonRun& run, size_t step, const Animation& animation)
{
    const LessonStep& s = run.lesson.steps[step];
    return QStringLiteral("from %1 to %2, a frame per %3, %4 frames at %5 a second")
        .arg(QString::fromStdString(stepTitle(s.at)),
             QString::fromStdString(stepTitle(s.animate->to)),
             QString::fromStdString(granularityName(s.animate->by)))
        .arg(animation.frameCount())
        .arg(s.animate->fps);
}

bool writeLessonAnimations(const LessonRun& run, FolderUpdate& update, Colormap colormap,
                           QStringList& written, QString& error)
{
    for (size_t i = 0; i < run.lesson.steps.size(); ++i) {
        AnimationOptions options;
        if (!lessonAnimationOptions(run, i, colormap, options))
            continue;
        Animation animation(run.trace(i), options);
        const QString name = QStringLiteral("step-%1.gif").arg(i + 1, 2, 10, QChar('0'));
        AnimationReport report;
        QString why;
        const bool done =
            animation.check(why) &&
            update.write(
                name,
                [&](const WriteSink& sink) { return animation.writeGif(sink, {}, report, why); },
                error);
        if (!done) {
            // The folder's own reason names the file and the system's reason (a full disk);
            // else it is the animation's.
            error = QStringLiteral("step %1's animation: %2")
                        .arg(i + 1)
                        .arg(error.isEmpty() ? why : error);
            return false;
        }
        written << name;
    }
    return true;
}

} // namespace pipestep
