// SPDX-License-Identifier: MIT
#include "lessonrun.h"

#include "animation.h"
#include "lessonanimations.h"
#include "lessonreader.h"
#include "pipeline.h"
#include "quantity.h"
#include "runlimits.h"
#include "runrules.h"
#include "sceneloader.h"

#include <QDir>
#include <QFileInfo>

#include <algorithm>

namespace pipestep {

namespace {

QString stepText(const Step& s)
{
    QString text = QString::fromStdString(stageName(s.stage));
    if (s.polygon >= 0)
        text += QStringLiteral(" of polygon %1").arg(s.polygon);
    if (s.scanline >= 0)
        text += QStringLiteral(", scanline %1").arg(s.scanline);
    return text;
}

} // namespace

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
    auto made = std::make_shared<Trace>();
    RunLimits room = limits;
    keepRoomForPictures(room, static_cast<uint64_t>(settings.width) * settings.height);
    const RunOutcome outcome = run(scene, settings, *made, nullptr, room);
    m_refusal = outcome.refusal;
    if (outcome.done())
        kept = std::move(made);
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
    const Lesson& read = checked.lesson;
    std::vector<int64_t> indices, answers;
    const size_t before = errors.size();
    for (size_t i = 0; i < read.steps.size(); ++i) {
        const LessonStep& step = read.steps[i];
        auto problem = [&](int line, const QString& what) {
            errors.push_back({file, line, QStringLiteral("step %1: %2").arg(i + 1).arg(what)});
        };
        // A step with settings of its own runs the pipeline again; the next steps without
        // settings go back to the lesson's. Run here one at a time, each let go for the next.
        const std::shared_ptr<const Trace> trace = checked.trace(i);
        if (!trace) {
            problem(step.ownSettings ? step.settingsLine : read.settingsLine,
                    QString::fromStdString(checked.refusal()));
            indices.push_back(0);
            continue;
        }
        if (step.compare && !checked.compareTrace(i))
            problem(step.compareLine, QStringLiteral("run A of \"compare\": %1")
                                          .arg(QString::fromStdString(checked.refusal())));
        Cursor cursor(trace);
        // Why a step of the run is not in it.
        auto notInRun = [&](const Step& at, int line) {
            const int p = at.polygon;
            if (p < 0 || p >= trace->polygonCount())
                problem(line, QStringLiteral("polygon %1 does not exist: the scene has %2")
                                  .arg(p)
                                  .arg(trace->polygonCount()));
            else if (trace->polygons[p].status != PolygonStatus::Visible)
                problem(line,
                        QStringLiteral("polygon %1 is %2 in this run, so it has no %3 step")
                            .arg(p)
                            .arg(QString::fromStdString(statusName(trace->polygons[p].status)),
                                 stepText({at.stage})));
            else
                problem(line,
                        QStringLiteral("scanline %1 is not one of polygon %2's rows (%3 to %4)")
                            .arg(at.scanline)
                            .arg(p)
                            .arg(trace->polygons[p].firstRow)
                            .arg(trace->polygons[p].firstRow + trace->polygons[p].rowCount - 1));
        };
        const int64_t index = Cursor::indexOf(*trace, step.at);
        indices.push_back(std::max<int64_t>(0, index));
        answers.push_back(indices.back());
        if (index < 0) {
            notInRun(step.at, step.atLine);
            continue;
        }
        if (step.polygon && (*step.polygon < 0 || *step.polygon >= trace->polygonCount()))
            problem(
                step.polygonLine,
                QStringLiteral("it selects polygon %1, which does not exist").arg(*step.polygon));
        if (step.pixel &&
            (step.pixel->first < 0 || step.pixel->second < 0 ||
             step.pixel->first >= trace->width() || step.pixel->second >= trace->height()))
            problem(step.pixelLine, QStringLiteral("pixel (%1, %2) is outside the %3 x %4 window")
                                        .arg(step.pixel->first)
                                        .arg(step.pixel->second)
                                        .arg(trace->width())
                                        .arg(trace->height()));
        if (step.animate) {
            // It runs forwards from the step, within what a slide can play, in its own view.
            const AnimationOptions options =
                stepAnimationOptions(step, *trace, index, Colormap::Viridis, limits);
            const int64_t to = options.to;
            QString why;
            if (step.prompt)
                problem(step.animate->line,
                        QStringLiteral("it asks a question and names an animation, which plays on "
                                       "past the step and would show the answer: animate a step "
                                       "without a prompt"));
            else if (to < 0)
                notInRun(step.animate->to, step.animate->line);
            else if (to < index)
                problem(step.animate->line,
                        QStringLiteral("its animation ends at %1, before the step itself: an "
                                       "animation runs forwards from \"at\"")
                            .arg(stepText(step.animate->to)));
            else if (Animation animation(trace, options); !animation.check(why))
                problem(step.animate->line, QStringLiteral("its animation: %1").arg(why));
        }
        for (const Quantity& given : step.given) {
            cursor.seek(index);
            const QuantityValue value = evaluate(given, cursor);
            if (!value.ok())
                problem(step.givenLine, QStringLiteral("it gives %1, but %2")
                                            .arg(QString(quantityInfo(given.kind).name),
                                                 QString::fromStdString(value.error)));
        }
        if (!step.prompt)
            continue;
        if (const std::optional<Step>& reveal = step.prompt->reveal) {
            const int64_t at = Cursor::indexOf(*trace, *reveal);
            if (at < 0) {
                notInRun(*reveal, step.revealLine);
                continue;
            }
            if (at <= index) {
                problem(step.revealLine,
                        QStringLiteral("its prompt reveals at %1, which is not after the step "
                                       "itself: a prediction is of what comes next")
                            .arg(stepText(*reveal)));
                continue;
            }
            answers.back() = at;
        }
        cursor.seek(answers.back());
        const QuantityValue value = evaluate(step.prompt->quantity, cursor);
        if (!value.ok()) {
            problem(step.quantityLine,
                    QStringLiteral("its prompt asks for %1, but %2")
                        .arg(QString(quantityInfo(step.prompt->quantity.kind).name),
                             QString::fromStdString(value.error)));
        } else if (mistakes) {
            // A mistaken run's answers are its own.
            checked.lesson.steps[i].prompt->answer = value.values;
        } else if (!answerMatches(step.prompt->answer, value.values, step.prompt->tolerance)) {
            problem(step.answerLine,
                    QStringLiteral("the prompt's answer %1 is not the run's %2 (tolerance %3)")
                        .arg(QString::fromStdString(answerText(step.prompt->answer)),
                             QString::fromStdString(answerText(value.values)))
                        .arg(step.prompt->tolerance));
        }
    }
    if (errors.size() != before)
        return false;
    checked.stepIndex = std::move(indices);
    checked.answerIndex = std::move(answers);
    run = std::move(checked);
    return true;
}

} // namespace pipestep
