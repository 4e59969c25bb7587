#pragma once

#include "cursor.h"
#include "lesson.h"
#include "loaderror.h"

#include <QString>

#include <memory>
#include <vector>

namespace pipestep {

// A lesson ready to teach: read, its scene loaded, the pipeline run with its settings, and
// every step's cursor found in the run.
struct LessonRun {
    Lesson lesson;
    std::shared_ptr<const Scene> scene;
    std::vector<std::shared_ptr<const Trace>> traces; // one per step, shared where the
                                                      // settings are the same
    std::vector<int64_t> stepIndex;                   // one per step
};

// Reads, loads and runs a lesson and checks what only a run can tell: each step's cursor is in
// the run, its polygon and pixel exist, and every prompt's answer is what the Trace holds at
// its step, within the tolerance. Every problem found goes into `errors`; true when none.
bool loadLesson(const QString& path, LessonRun& run, std::vector<LoadError>& errors);

} // namespace pipestep
