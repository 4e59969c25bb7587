// SPDX-License-Identifier: MIT
#pragma once

#include "answerguard.h"
#include "cursor.h"
#include "lesson.h"
#include "loaderror.h"
#include "pipeline.h"

#include <QString>

#include <memory>
#include <optional>
#include <vector>

namespace pipestep {

// A lesson ready to teach: read, its scene loaded, every step's cursor found in its run.
// The runs themselves are made when a step asks for one and only the latest is kept, so a
// lesson of many steps, each with a large window of its own, holds one trace at a time.
class LessonRun {
public:
    Lesson lesson;
    std::shared_ptr<const Scene> scene;
    std::vector<int64_t> stepIndex;   // one per step
    std::vector<int64_t> answerIndex; // where each step's answer is taken: its reveal, or itself
    RunLimits limits;

    // The settings step `step` runs with: its own, or the lesson's.
    const Settings& settingsOf(size_t step) const;
    // Whether two steps show the same run.
    bool sameRun(size_t a, size_t b) const { return settingsOf(a) == settingsOf(b); }
    // Step `step`'s run (null only if it is refused, which loadLesson has ruled out).
    std::shared_ptr<const Trace> trace(size_t step) const;
    // Run A of a step that compares (null for one that does not, or if it is refused).
    std::shared_ptr<const Trace> compareTrace(size_t step) const;
    // A cursor at step `step`.
    Cursor cursorAt(size_t step) const;
    // A cursor where step `step`'s answer is taken: its prompt's reveal, or the step itself.
    Cursor answerCursorAt(size_t step) const;
    // Why the latest run asked for was refused, if it was.
    const std::string& refusal() const { return m_refusal; }

    // Step `step`'s question with every polygon that has the same value (a square's two
    // triangles share a normal, a cosine and a colour): a question still to come hides them all.
    const std::vector<Quantity>& alike(size_t step) const;
    // The questions after step `step` not yet answered (`answered`, one a step; empty: none
    // is), of the steps whose run one of `shown` is: what a view of those runs keeps back
    // besides the open question.
    std::vector<Quantity> unansweredAfter(size_t step, const std::vector<bool>& answered,
                                          const std::vector<Settings>& shown) const;
    // What a view of step `step`'s own run keeps back while the questions not `answered` are
    // open: its question (unless answered) and those after it on the same run.
    AnswerGuard guardAt(size_t step, const std::vector<bool>& answered,
                        AnswerGuard::Shown shown = {}) const;

private:
    // The run of `settings`: `kept` when it is that run, else made anew and kept there.
    std::shared_ptr<const Trace> runOf(const Settings& settings,
                                       std::shared_ptr<const Trace>& kept) const;
    mutable std::shared_ptr<const Trace> m_trace;        // the latest run, for the steps like it
    mutable std::shared_ptr<const Trace> m_compareTrace; // the latest run A
    mutable std::string m_refusal;
    mutable std::vector<std::optional<std::vector<Quantity>>> m_alike;
};

// Reads, loads and runs a lesson and checks what only a run can tell: each step's run can be
// made, its cursor is in the run, its polygon and pixel exist, a prompt's reveal comes after
// its step, every given quantity has a value, and every prompt's answer is what the Trace
// holds where it is taken, within the tolerance. Every problem found goes into
// `errors`; true when none.
// `mistakes`, when any, are made in every run of the lesson (pipestep-cli lesson --mistake):
// its title says so, and its prompts' answers are what those runs give.
bool loadLesson(const QString& path, LessonRun& run, std::vector<LoadError>& errors,
                const RunLimits& limits = {}, Mistakes mistakes = 0);

} // namespace pipestep
