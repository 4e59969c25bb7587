// SPDX-License-Identifier: MIT
#pragma once

#include "animation.h"
#include "lessonrun.h"

#include <QString>
#include <QStringList>

namespace pipestep {

// The animation a lesson step names ("animate" in lesson.json): its run from the step's "at"
// to its "to", in the view it names (else the step's, else the image). False when the step
// names none.
bool lessonAnimationOptions(const LessonRun& run, size_t step, Colormap colormap,
                            AnimationOptions& options);
// The same from a step itself, in `trace`, from its step index `from` (as the lesson's check
// has them before the run is whole); `to` is -1 when its end is not in the run.
AnimationOptions stepAnimationOptions(const LessonStep& step, const Trace& trace, int64_t from,
                                      Colormap colormap, const RunLimits& limits);

// What a step's animation shows, for a caption: "from Cull to Image, a frame per polygon,
// 7 frames at 10 a second".
QString animationCaption(const LessonRun& run, size_t step, const Animation& animation);

// The animations of every step that names one, as step-03.gif, ..., into `update` under
// `prefix`; `written` gets their names. Each is written as it is made.
bool writeLessonAnimations(const LessonRun& run, FolderUpdate& update, Colormap colormap,
                           QStringList& written, QString& error);

} // namespace pipestep
