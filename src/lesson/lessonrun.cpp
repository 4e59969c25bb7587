// SPDX-License-Identifier: MIT
#include "lessonrun.h"

#include "lessonreader.h"
#include "pipeline.h"
#include "quantity.h"
#include "runlimits.h"
#include "runrules.h"
#include "sceneloader.h"
#include "stepcheck.h"

#include <QDir>
#include <QFileInfo>

#include <algorithm>

namespace pipestep {

const Settings& LessonRun::settingsOf(size_t step) const
{
    const LessonStep& s = lesson.steps[step];
    return s.ownSettings ? s.settings : lesson.settings;
}

std::shared_ptr<const Trace> LessonRun::runOf(const Settings& settings,
                                              std::shared_ptr<const Trace>& kept) const
{
    if (kept && kept->settings == settings)
        return kept;
    kept.reset(); // the one before goes first: one trace at a time
    RunLimits room = limits;
    keepRoomForPictures(room, static_cast<uint64_t>(settings.width) * settings.height);
    RunOutcome outcome;
    kept = run(scene, settings, outcome, nullptr, room);
    m_refusal = outcome.refusal;
    return kept;
}

std::shared_ptr<const Trace> LessonRun::trace(size_t step) const
{
    return runOf(settingsOf(step), m_trace);
}

std::shared_ptr<const Trace> LessonRun::compareTrace(size_t step) const
{
    const std::optional<Settings>& a = lesson.steps[step].compare;
    return a ? runOf(*a, m_compareTrace) : nullptr;
}

Cursor LessonRun::cursorAt(size_t step) const
{
    Cursor cursor(trace(step));
    cursor.seek(stepIndex[step]);
    return cursor;
}

Cursor LessonRun::answerCursorAt(size_t step) const
{
    Cursor cursor(trace(step));
    cursor.seek(step < answerIndex.size() ? answerIndex[step] : stepIndex[step]);
    return cursor;
}

const std::vector<Quantity>& LessonRun::alike(size_t step) const
{
    if (m_alike.size() != lesson.steps.size())
        m_alike.assign(lesson.steps.size(), std::nullopt);
    if (m_alike[step])
        return *m_alike[step];
    const Prompt& prompt = *lesson.steps[step].prompt;
    std::vector<Quantity> same{prompt.quantity};
    const unsigned polygonCells = ShowsLedgerNormal | ShowsLedgerCosine | ShowsLedgerColour;
    // (Looked for in a lesson's small scenes; a very large one's few alike are left.)
    constexpr int mostPolygons = 5000;
    if (prompt.quantity.polygon >= 0 && (quantityInfo(prompt.quantity.kind).shows & polygonCells) &&
        static_cast<int>(scene->polygons.size()) <= mostPolygons) {
        Cursor cursor = answerCursorAt(step);
        const std::vector<double> value = evaluate(prompt.quantity, cursor).values;
        for (int p = 0; p < cursor.trace().polygonCount(); ++p) {
            Quantity other = prompt.quantity;
            other.polygon = p;
            if (p == prompt.quantity.polygon)
                continue;
            const QuantityValue v = evaluate(other, cursor);
            if (v.ok() && answerMatches(value, v.values, prompt.tolerance))
                same.push_back(other);
        }
    }
    m_alike[step] = same;
    return *m_alike[step];
}

std::vector<Quantity> LessonRun::unansweredAfter(size_t step, const std::vector<bool>& answered,
                                                 const std::vector<Settings>& shown) const
{
    std::vector<Quantity> open;
    for (size_t i = step + 1; i < lesson.steps.size(); ++i) {
        if (!lesson.steps[i].prompt || (i < answered.size() && answered[i]))
            continue;
        if (std::find(shown.begin(), shown.end(), settingsOf(i)) == shown.end())
            continue;
        for (const Quantity& q : alike(i))
            open.push_back(q);
    }
    return open;
}

AnswerGuard LessonRun::guardAt(size_t step, const std::vector<bool>& answered,
                               AnswerGuard::Shown shown) const
{
    const LessonStep& s = lesson.steps[step];
    const bool open = s.prompt && !(step < answered.size() && answered[step]);
    std::vector<Settings> runs{settingsOf(step)};
    if (const std::shared_ptr<const Trace> a = compareTrace(step))
        runs.push_back(a->settings);
    return AnswerGuard(open ? std::optional(s.prompt->quantity) : std::nullopt,
                       unansweredAfter(step, answered, runs), shown);
}

bool loadLesson(const QString& path, LessonRun& run, std::vector<LoadError>& errors,
                const RunLimits& limits, Mistakes mistakes)
{
    LoadError error;
    Lesson lesson;
    if (!readLesson(path, lesson, error)) {
        errors.push_back(error);
        return false;
    }
    if (mistakes) {
        lesson.title += " (made with the mistake on purpose " + mistakesText(mistakes) + ")";
        lesson.settings.mistakes = withMistakes(lesson.settings.mistakes, mistakes);
        for (LessonStep& step : lesson.steps) {
            step.settings.mistakes = withMistakes(step.settings.mistakes, mistakes);
            if (step.compare)
                step.compare->mistakes = withMistakes(step.compare->mistakes, mistakes);
        }
    }
    const QString file = lessonFile(path);
    auto scene = std::make_shared<Scene>();
    // Named as the lesson was, so that a message about the scene reads like one about the
    // lesson: relative when the lesson's path was.
    const QString sceneFile =
        QDir::cleanPath(QFileInfo(file).path() + '/' + QString::fromStdString(lesson.scene));
    if (!loadScene(sceneFile, *scene, error)) {
        errors.push_back(error);
        return false;
    }
    LessonRun checked;
    checked.lesson = std::move(lesson);
    checked.scene = scene;
    checked.limits = limits;
    std::vector<int64_t> indices, answers;
    const size_t before = errors.size();
    for (size_t i = 0; i < checked.lesson.steps.size(); ++i) {
        StepCheck check(checked, i, file, errors);
        int64_t index = 0, answer = 0;
        const bool placed = check.place(index, answer);
        indices.push_back(index);
        if (!check.hasRun())
            continue; // refused: the step has no answer's place either
        if (placed) {
            check.selection();
            check.animation(index);
            check.given(index);
            check.prompt(index, answer, mistakes != 0);
        }
        answers.push_back(answer);
    }
    if (errors.size() != before)
        return false;
    checked.stepIndex = std::move(indices);
    checked.answerIndex = std::move(answers);
    run = std::move(checked);
    return true;
}

} // namespace pipestep
