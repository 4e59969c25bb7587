// SPDX-License-Identifier: MIT
#include "stepcheck.h"

#include "animation.h"
#include "lessonanimations.h"
#include "quantity.h"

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

StepCheck::StepCheck(LessonRun& run, size_t step, const QString& file,
                     std::vector<LoadError>& errors)
    : m_run(run), m_index(step), m_step(run.lesson.steps[step]), m_file(file), m_errors(errors)
{
}

void StepCheck::problem(int line, const QString& what)
{
    m_errors.push_back({m_file, line, QStringLiteral("step %1: %2").arg(m_index + 1).arg(what)});
}

void StepCheck::notInRun(const Step& at, int line)
{
    const int p = at.polygon;
    const Trace& trace = *m_trace;
    if (p < 0 || p >= trace.polygonCount())
        problem(line, QStringLiteral("polygon %1 does not exist: the scene has %2")
                          .arg(p)
                          .arg(trace.polygonCount()));
    else if (trace.polygons[p].status != PolygonStatus::Visible)
        problem(line, QStringLiteral("polygon %1 is %2 in this run, so it has no %3 step")
                          .arg(p)
                          .arg(QString::fromStdString(statusName(trace.polygons[p].status)),
                               stepText({at.stage})));
    else
        problem(line, QStringLiteral("scanline %1 is not one of polygon %2's rows (%3 to %4)")
                          .arg(at.scanline)
                          .arg(p)
                          .arg(trace.polygons[p].firstRow)
                          .arg(trace.polygons[p].firstRow + trace.polygons[p].rowCount - 1));
}

bool StepCheck::place(int64_t& index, int64_t& answer)
{
    // A step with settings of its own runs the pipeline again; the next steps without settings
    // go back to the lesson's. Run here one at a time, each let go for the next.
    m_trace = m_run.trace(m_index);
    index = answer = 0;
    if (!m_trace) {
        problem(m_step.ownSettings ? m_step.settingsLine : m_run.lesson.settingsLine,
                QString::fromStdString(m_run.refusal()));
        return false;
    }
    if (m_step.compare && !m_run.compareTrace(m_index))
        problem(m_step.compareLine, QStringLiteral("run A of \"compare\": %1")
                                        .arg(QString::fromStdString(m_run.refusal())));
    const int64_t at = Cursor::indexOf(*m_trace, m_step.at);
    index = answer = std::max<int64_t>(0, at);
    if (at < 0) {
        notInRun(m_step.at, m_step.atLine);
        return false;
    }
    return true;
}

void StepCheck::selection()
{
    const Trace& trace = *m_trace;
    if (m_step.polygon && (*m_step.polygon < 0 || *m_step.polygon >= trace.polygonCount()))
        problem(m_step.polygonLine,
                QStringLiteral("it selects polygon %1, which does not exist").arg(*m_step.polygon));
    if (const auto& pixel = m_step.pixel;
        pixel && (pixel->first < 0 || pixel->second < 0 || pixel->first >= trace.width() ||
                  pixel->second >= trace.height()))
        problem(m_step.pixelLine, QStringLiteral("pixel (%1, %2) is outside the %3 x %4 window")
                                      .arg(pixel->first)
                                      .arg(pixel->second)
                                      .arg(trace.width())
                                      .arg(trace.height()));
}

void StepCheck::animation(int64_t index)
{
    if (!m_step.animate)
        return;
    // It runs forwards from the step, within what a slide can play, in its own view.
    const AnimationOptions options =
        stepAnimationOptions(m_step, *m_trace, index, Colormap::Viridis, m_run.limits);
    const int64_t to = options.to;
    QString why;
    if (m_step.prompt)
        problem(m_step.animate->line,
                QStringLiteral("it asks a question and names an animation, which plays on "
                               "past the step and would show the answer: animate a step "
                               "without a prompt"));
    else if (to < 0)
        notInRun(m_step.animate->to, m_step.animate->line);
    else if (to < index)
        problem(m_step.animate->line,
                QStringLiteral("its animation ends at %1, before the step itself: an "
                               "animation runs forwards from \"at\"")
                    .arg(stepText(m_step.animate->to)));
    else if (Animation animation(m_trace, options); !animation.check(why))
        problem(m_step.animate->line, QStringLiteral("its animation: %1").arg(why));
}

void StepCheck::given(int64_t index)
{
    Cursor cursor(m_trace);
    for (const Quantity& given : m_step.given) {
        cursor.seek(index);
        const QuantityValue value = evaluate(given, cursor);
        if (!value.ok())
            problem(m_step.givenLine, QStringLiteral("it gives %1, but %2")
                                          .arg(QString(quantityInfo(given.kind).name),
                                               QString::fromStdString(value.error)));
    }
}

void StepCheck::prompt(int64_t index, int64_t& answer, bool mistaken)
{
    if (!m_step.prompt)
        return;
    const Prompt& prompt = *m_step.prompt;
    if (const std::optional<Step>& reveal = prompt.reveal) {
        const int64_t at = Cursor::indexOf(*m_trace, *reveal);
        if (at < 0) {
            notInRun(*reveal, m_step.revealLine);
            return;
        }
        if (at <= index) {
            problem(m_step.revealLine,
                    QStringLiteral("its prompt reveals at %1, which is not after the step "
                                   "itself: a prediction is of what comes next")
                        .arg(stepText(*reveal)));
            return;
        }
        answer = at;
    }
    Cursor cursor(m_trace);
    cursor.seek(answer);
    const QuantityValue value = evaluate(prompt.quantity, cursor);
    if (!value.ok()) {
        problem(m_step.quantityLine, QStringLiteral("its prompt asks for %1, but %2")
                                         .arg(QString(quantityInfo(prompt.quantity.kind).name),
                                              QString::fromStdString(value.error)));
    } else if (mistaken) {
        // A mistaken run's answers are its own.
        m_run.lesson.steps[m_index].prompt->answer = value.values;
    } else if (!answerMatches(prompt.answer, value.values, prompt.tolerance)) {
        problem(m_step.answerLine,
                QStringLiteral("the prompt's answer %1 is not the run's %2 (tolerance %3)")
                    .arg(QString::fromStdString(answerText(prompt.answer)),
                         QString::fromStdString(answerText(value.values)))
                    .arg(prompt.tolerance));
    }
}

} // namespace pipestep
