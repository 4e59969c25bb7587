// SPDX-License-Identifier: MIT
#pragma once

#include "lessonrun.h"
#include "loaderror.h"

#include <QString>

#include <vector>

namespace pipestep {

// The checks of one step of a lesson against its run: that what it steps at, selects, gives,
// animates and asks is in the run, and that its prompt's answer is the run's. Each problem is
// added to `errors` with the step's number and the line it is on.
class StepCheck {
public:
    StepCheck(LessonRun& run, size_t step, const QString& file, std::vector<LoadError>& errors);

    // Where the step is in its run (0 when it is not), and where its answer is taken: its
    // reveal, or the step itself. False when the step has no run, or is not in it.
    bool place(int64_t& index, int64_t& answer);
    bool hasRun() const { return m_trace != nullptr; } // after place()
    void selection();
    void animation(int64_t index);
    void given(int64_t index);
    // The prompt's reveal and answer; `answer` moves to its reveal. With mistakes on purpose
    // the answer is the run's own (written into the lesson).
    void prompt(int64_t index, int64_t& answer, bool mistaken);

private:
    void problem(int line, const QString& what);
    void notInRun(const Step& at, int line); // why a step of the run is not in it

    LessonRun& m_run;
    size_t m_index;
    const LessonStep& m_step;
    QString m_file;
    std::vector<LoadError>& m_errors;
    std::shared_ptr<const Trace> m_trace;
};

} // namespace pipestep
