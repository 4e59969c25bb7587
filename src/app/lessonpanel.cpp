// SPDX-License-Identifier: MIT
#include "lessonpanel.h"

#include "comparerun.h"
#include "numbertext.h"
#include "quantity.h"
#include "stepcontroller.h"
#include "ui_lessonpanel.h"

#include <QResizeEvent>
#include <QScrollBar>
#include <QTextBlock>
#include <QTextCursor>
#include <QTextDocument>

#include <cmath>
#include <memory>

namespace pipestep {

LessonPanel::LessonPanel(StepController* controller, QWidget* parent)
    : Panel(QStringLiteral("lesson"), tr("Lesson"), controller, parent), m_ui(new Ui::LessonPanel)
{
    auto* contents = new QWidget(this);
    m_ui->setupUi(contents);
    setWidget(contents);
    m_ui->promptBox->hide();
    // Labels wrap instead of widening the window, as tall as their lines at the width they get;
    // the feedback line keeps its room.
    for (QLabel* label : {m_ui->titleLabel, m_ui->question, m_ui->feedback}) {
        QSizePolicy policy(QSizePolicy::Ignored, QSizePolicy::Preferred);
        policy.setHeightForWidth(true);
        label->setSizePolicy(policy);
    }
    m_ui->feedback->setMinimumHeight(m_ui->feedback->fontMetrics().height());
    m_ui->backButton->setEnabled(false);
    m_ui->nextButton->setEnabled(false);
    connect(m_ui->nextButton, &QPushButton::clicked, this, &LessonPanel::next);
    connect(m_ui->backButton, &QPushButton::clicked, this, &LessonPanel::back);
    connect(m_ui->checkButton, &QPushButton::clicked, this, &LessonPanel::check);
    connect(m_ui->answerEdit, &QLineEdit::returnPressed, this, &LessonPanel::check);
    connect(m_ui->revealButton, &QPushButton::clicked, this, &LessonPanel::reveal);
    // A run of the user's own (settings changed) holds no question of the lesson's.
    connect(controller, &StepController::traceChanged, this, &LessonPanel::holdAtTheQuestions);
    // Said where the student looks, beside the question (the status bar may be out of sight).
    connect(controller, &StepController::held, m_ui->feedback, &QLabel::setText);
    // The words as the fonts at hand really lay them out: once they need scrolling (a font
    // wider than the one the layout was made with, a late relayout), the panel asks again for
    // the height they need.
    connect(m_ui->narration->verticalScrollBar(), &QScrollBar::rangeChanged, this,
            [this](int, int maximum) {
                if (maximum > 0)
                    emit contentsChanged();
            });
}

LessonPanel::~LessonPanel()
{
    delete m_ui;
}

int LessonPanel::stepCount() const
{
    return m_run ? static_cast<int>(m_run->lesson.steps.size()) : 0;
}

QString LessonPanel::narration() const
{
    return m_ui->narration->toPlainText();
}

QString LessonPanel::feedback() const
{
    return m_ui->feedback->text();
}

QString LessonPanel::worked() const
{
    return m_ui->worked->toPlainText();
}

void LessonPanel::showTitle()
{
    if (!m_run)
        return;
    const Lesson& lesson = m_run->lesson;
    const bool slide = !lesson.slide.empty() && !m_compact;
    m_ui->titleLabel->setText(
        QStringLiteral("<b>%1</b>%2")
            .arg(QString::fromStdString(lesson.title).toHtmlEscaped(),
                 slide ? QStringLiteral("<br><i>%1</i>")
                             .arg(QString::fromStdString(lesson.slide).toHtmlEscaped())
                       : QString()));
}

void LessonPanel::setCompact(bool compact)
{
    // Wide and short, as on a projector: the answer on one row with its buttons, no slide
    // line and no box title, so that the narration keeps the height.
    if (compact == m_compact)
        return;
    m_compact = compact;
    if (compact) {
        m_ui->promptLayout->removeWidget(m_ui->answerEdit);
        m_ui->answerRow->insertWidget(0, m_ui->answerEdit, 1);
    } else {
        m_ui->answerRow->removeWidget(m_ui->answerEdit);
        m_ui->promptLayout->insertWidget(1, m_ui->answerEdit);
    }
    // On one row the field takes the width the spacer keeps on two.
    m_ui->answerSpacer->changeSize(0, 0, compact ? QSizePolicy::Fixed : QSizePolicy::Expanding,
                                   QSizePolicy::Minimum);
    m_ui->answerRow->invalidate();
    m_ui->promptBox->setTitle(compact ? QString() : tr("Predict the value"));
    showTitle();
}

void LessonPanel::resizeEvent(QResizeEvent* event)
{
    QDockWidget::resizeEvent(event);
    // Narrower or wider, the words wrap anew and want another height (a change of height
    // alone is the user's, or the window's, to make).
    if (event->size().width() != event->oldSize().width()) {
        keepQuestionWhole();
        emit contentsChanged();
    }
}

void LessonPanel::keepQuestionWhole()
{
    // A panel in a dock is given a height, not asked for one at its width: the question (its
    // choices one a line) is held to the height its lines take at the width it has, so the
    // narration gives way rather than the last choice being cut.
    QLabel* question = m_ui->question;
    const QMargins margins = m_ui->promptLayout->contentsMargins();
    const int width = m_ui->promptBox->contentsRect().width() - margins.left() - margins.right();
    question->setMinimumHeight(width > 0 ? std::max(0, question->heightForWidth(width)) : 0);
}

bool LessonPanel::showsRunOf(size_t step) const
{
    if (!m_run || !m_controller->hasTrace())
        return false;
    const Trace& shown = m_controller->trace();
    return shown.scene == m_run->scene && shown.settings == m_run->settingsOf(step);
}

std::optional<Quantity> LessonPanel::openQuestion() const
{
    if (!m_run || m_step < 0 || m_step >= stepCount() || m_settled[m_step])
        return std::nullopt;
    const LessonStep& step = m_run->lesson.steps[m_step];
    return step.prompt ? std::optional(step.prompt->quantity) : std::nullopt;
}

std::vector<Quantity> LessonPanel::unansweredOnThisRun() const
{
    if (!m_run || !m_controller->hasTrace())
        return {};
    const Trace& shown = m_controller->trace();
    if (shown.scene != m_run->scene)
        return {};
    // Run A of a comparison shows its numbers too.
    std::vector<Settings> runs{shown.settings};
    if (m_compare && m_compare->active() && m_compare->a().scene == m_run->scene)
        runs.push_back(m_compare->a().settings);
    return m_run->unansweredAfter(static_cast<size_t>(m_step), m_settled, runs);
}

void LessonPanel::holdAtTheQuestions()
{
    // The step each unanswered question of this run is asked at, from the one shown on: past
    // it the run shows what the question asks. (A question further on that is asked at an
    // earlier step of the run is passed already.)
    if (!m_run || m_step < 0 || m_step >= stepCount() || !m_controller->hasTrace() ||
        m_controller->trace().scene != m_run->scene) {
        m_controller->setStepLimit(std::nullopt);
        return;
    }
    const Settings& shown = m_controller->trace().settings;
    const int64_t here = m_run->stepIndex[m_step];
    std::optional<int64_t> limit;
    size_t asking = 0;
    for (size_t i = static_cast<size_t>(m_step); i < m_run->lesson.steps.size(); ++i) {
        const int64_t at = m_run->stepIndex[i];
        if (!m_run->lesson.steps[i].prompt || m_settled[i] || m_run->settingsOf(i) != shown ||
            at < here || (limit && at >= *limit))
            continue;
        limit = at;
        asking = i;
    }
    if (!limit) {
        m_controller->setStepLimit(std::nullopt);
        return;
    }
    const QString why =
        asking == static_cast<size_t>(m_step)
            ? tr("Held here: the next steps of the run show the answer to the lesson's question. "
                 "Answer it, or press Show the answer.")
            : tr("Held here: lesson step %1 asks what the run shows from here on. Go on with "
                 "the lesson's Next.")
                  .arg(asking + 1);
    m_controller->setStepLimit(limit, why);
}

int LessonPanel::wantedHeight() const
{
    // What the panel is now, with the narration's box as tall as its text laid out across the
    // whole box, as it is once no scroll bar takes its side: the same answer whether one shows
    // now or not, so that fitting to it settles.
    const QTextBrowser* narration = m_ui->narration;
    const std::unique_ptr<QTextDocument> text(narration->document()->clone());
    const int frame = 2 * narration->frameWidth();
    text->setTextWidth(narration->width() - frame);
    return height() - narration->height() + static_cast<int>(std::ceil(text->size().height())) +
           frame + 4;
}

bool LessonPanel::openLesson(const QString& path, std::vector<LoadError>& errors)
{
    LessonRun run;
    if (!loadLesson(path, run, errors, m_controller->limits()))
        return false;
    m_run = std::move(run);
    m_path = path;
    m_settled.assign(m_run->lesson.steps.size(), false);
    const Lesson& lesson = m_run->lesson;
    showTitle();
    emit lessonOpened(QString::fromStdString(lesson.title));
    m_step = -1;
    showStep(0);
    return true;
}

void LessonPanel::closeLesson()
{
    if (!m_run)
        return;
    if (m_compare)
        m_compare->abandon(); // the step's comparison ends with the lesson
    m_run.reset();
    m_path.clear();
    m_step = 0;
    m_ui->titleLabel->setText(tr("No lesson open: Lessons menu."));
    m_ui->narration->clear();
    m_ui->lessonStepLabel->clear();
    m_ui->promptBox->hide();
    m_ui->backButton->setText(tr("< &Back"));
    m_ui->nextButton->setText(tr("&Next >"));
    m_ui->backButton->setEnabled(false);
    m_ui->nextButton->setEnabled(false);
    m_controller->setStepLimit(std::nullopt);
    emit questionsChanged();
    emit lessonClosed();
}

void LessonPanel::showStep(int index)
{
    if (!m_run || index < 0 || index >= stepCount())
        return;
    m_step = index;
    const LessonStep& step = m_run->lesson.steps[index];
    // A comparison is the step's own: the next step starts its own or none.
    if (m_compare)
        m_compare->abandon();
    // The run this step needs, then its cursor: the debugger moves with the lesson, past any
    // question of the step before.
    m_controller->setStepLimit(std::nullopt);
    if (!showsRunOf(index))
        m_controller->showRun(m_run->scene, m_run->trace(index));
    m_controller->seek(m_run->stepIndex[index]);
    // Only what this step selects stays selected: nothing carries over from the last step.
    m_controller->selectPolygon(step.polygon ? *step.polygon : m_controller->step().polygon);
    if (step.pixel)
        m_controller->selectPixel(QPoint(step.pixel->first, step.pixel->second));
    else
        m_controller->clearPixel();
    if (step.compare && m_compare)
        m_compare->startWith(m_run->compareTrace(index));

    showNarration(step.text);
    m_ui->lessonStepLabel->setText(tr("step %1 of %2").arg(index + 1).arg(stepCount()));
    const bool last = index + 1 == stepCount();
    m_ui->backButton->setEnabled(index > 0 || m_hasPrevious);
    m_ui->backButton->setText(index > 0 ? tr("< &Back") : tr("< &Previous lesson"));
    m_ui->nextButton->setEnabled(!last || m_hasNext);
    m_ui->nextButton->setText(!last       ? tr("&Next >")
                              : m_hasNext ? tr("&Next lesson >")
                                          : tr("The last lesson"));
    m_ui->promptBox->setVisible(step.prompt.has_value());
    m_ui->answerEdit->clear();
    m_ui->feedback->setText(" ");
    m_ui->worked->clear();
    m_ui->worked->hide();
    if (step.prompt)
        showPrompt(index, *step.prompt);
    // Until it is answered, what would give the answer away is covered, and the run stops
    // before it shows it.
    holdAtTheQuestions();
    emit questionsChanged();
    // The panel the narration talks about comes forward; the question stays in sight beside
    // it (the lesson has its own place in the window).
    if (!step.panel.empty())
        emit panelWanted(QString::fromStdString(step.panel));
    else if (step.prompt)
        emit panelWanted(QStringLiteral("lesson"));
    // Before the z-buffer the image is still empty: the scene is the picture.
    if (!step.view.empty())
        emit viewWanted(QString::fromStdString(step.view));
    else
        emit viewWanted(step.at.stage >= Stage::ZBuffer ? QStringLiteral("image")
                                                        : QStringLiteral("scene"));
    emit contentsChanged();
}

void LessonPanel::showNarration(const std::string& text)
{
    m_ui->narration->setMarkdown(QString::fromStdString(text));
    // A step's heading one size up, not three: on a projector the words need the room.
    for (QTextBlock block = m_ui->narration->document()->begin(); block.isValid();
         block = block.next()) {
        if (block.blockFormat().headingLevel() == 0)
            continue;
        QTextCursor cursor(block);
        cursor.select(QTextCursor::BlockUnderCursor);
        QTextCharFormat heading;
        heading.setProperty(QTextFormat::FontSizeAdjustment, 1);
        cursor.mergeCharFormat(heading);
    }
}

void LessonPanel::showPrompt(int index, const Prompt& prompt)
{
    m_ui->question->setText(QString::fromStdString(prompt.question));
    keepQuestionWhole();
    // What to type, and how near is near enough.
    Cursor cursor = m_run->answerCursorAt(index);
    const size_t parts = evaluate(prompt.quantity, cursor).values.size();
    // One number may have a decimal comma; in a vector the commas part the numbers.
    QStringList names;
    for (const std::string& name : partNames(prompt.quantity, parts))
        names << QString::fromStdString(name);
    // A choice is its number, of no tolerance worth saying.
    const size_t choices = prompt.quantity.choices.size();
    m_ui->answerEdit->setPlaceholderText(
        choices > 0  ? tr("its number, 1 to %1").arg(choices)
        : parts == 1 ? tr("a number: 0.83, or 0,83")
                     : tr("%1 numbers, %2, with a comma between").arg(parts).arg(names.join(", ")));
    m_ui->tolerance->setVisible(choices == 0);
    m_ui->tolerance->setText(
        tr("to within %1").arg(QString::fromStdString(numberText(prompt.tolerance))));
    // Wide enough for what it asks to be typed, whatever the font (presentation's is larger).
    const QFontMetrics metrics(m_ui->answerEdit->font());
    m_ui->answerEdit->setMinimumWidth(
        std::min(metrics.horizontalAdvance(m_ui->answerEdit->placeholderText()) +
                     metrics.averageCharWidth() * 3,
                 metrics.averageCharWidth() * 40));
    // The answer is typed at once, the first step too (before the window is shown, Qt
    // gives it the focus when it is); the window's keys still step.
    m_ui->answerEdit->setFocus(Qt::OtherFocusReason);
}

void LessonPanel::next()
{
    if (!m_run)
        return;
    if (m_step + 1 < stepCount())
        showStep(m_step + 1);
    else
        emit pastTheEnd();
}

void LessonPanel::back()
{
    if (!m_run)
        return;
    if (m_step > 0)
        showStep(m_step - 1);
    else
        emit beforeTheStart();
}

void LessonPanel::setNeighbours(bool previous, bool next)
{
    m_hasPrevious = previous;
    m_hasNext = next;
    showStep(m_step); // the buttons say where they go
}

void LessonPanel::check()
{
    if (!m_run || !m_run->lesson.steps[m_step].prompt)
        return;
    const Prompt& prompt = *m_run->lesson.steps[m_step].prompt;
    // Checked against the run itself: what the Trace holds where the answer is taken.
    Cursor cursor = m_run->answerCursorAt(m_step);
    const QuantityValue value = evaluate(prompt.quantity, cursor);
    const std::vector<double> given =
        parseAnswer(m_ui->answerEdit->text().toStdString(), value.values.size());
    if (given.empty()) {
        m_ui->feedback->setText(tr("Type a number, or a vector as x, y, z."));
        return;
    }
    if (given.size() != value.values.size()) {
        m_ui->feedback->setText(
            tr("The answer has %n number(s).", "", static_cast<int>(value.values.size())));
        return;
    }
    if (answerMatches(value.values, given, prompt.tolerance)) {
        m_settled[m_step] = true;
        holdAtTheQuestions();
        m_ui->feedback->setText(
            tr("Right: %1.").arg(QString::fromStdString(answerText(value.values))) +
            moveToTheReveal());
        emit questionsChanged(); // now the panels may show how it is worked out
        return;
    }
    // Which parts are off, so a slip in one does not hide the others being right.
    QStringList off;
    const std::vector<std::string> names = partNames(prompt.quantity, given.size());
    for (size_t i = 0; i < given.size(); ++i)
        if (!(std::abs(given[i] - value.values[i]) <= prompt.tolerance))
            off << QString::fromStdString(names[i]);
    const QString which =
        off.size() == 1 ? off[0] : off.mid(0, off.size() - 1).join(", ") + tr(" and ") + off.last();
    m_ui->feedback->setText(
        given.size() == 1 ? tr("Not quite: it must be within %1. Try again, or show the answer.")
                                .arg(QString::fromStdString(numberText(prompt.tolerance)))
                          : tr("Not quite: %1 %2 not within %3. Try again, or show the answer.")
                                .arg(which, off.size() == 1 ? tr("is") : tr("are"))
                                .arg(QString::fromStdString(numberText(prompt.tolerance))));
}

QString LessonPanel::moveToTheReveal()
{
    const std::optional<Step>& reveal = m_run->lesson.steps[m_step].prompt->reveal;
    if (!reveal)
        return {};
    // A prediction is of what comes next: the run goes on to show it, whatever a question
    // further on holds back (the lesson's own move).
    m_controller->setStepLimit(std::nullopt);
    m_controller->seek(m_run->answerIndex[m_step]);
    holdAtTheQuestions();
    return tr(" The run is now at %1.").arg(QString::fromStdString(stepTitle(*reveal)));
}

void LessonPanel::reveal()
{
    if (!m_run || !m_run->lesson.steps[m_step].prompt)
        return;
    Cursor cursor = m_run->answerCursorAt(m_step);
    const QuantityValue value = evaluate(m_run->lesson.steps[m_step].prompt->quantity, cursor);
    m_settled[m_step] = true;
    holdAtTheQuestions();
    m_ui->feedback->setText(
        tr("The answer: %1.").arg(QString::fromStdString(answerText(value.values))) +
        moveToTheReveal());
    m_ui->worked->setPlainText(QString::fromStdString(value.worked));
    m_ui->worked->show();
    emit questionsChanged();
    // The numbers of the working are in the step's panel.
    const LessonStep& step = m_run->lesson.steps[m_step];
    if (!step.panel.empty())
        emit panelWanted(QString::fromStdString(step.panel));
    emit contentsChanged();
}

} // namespace pipestep
