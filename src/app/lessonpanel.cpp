#include "lessonpanel.h"

#include "quantity.h"
#include "stepcontroller.h"
#include "ui_lessonpanel.h"

namespace pipestep {

LessonPanel::LessonPanel(StepController* controller, QWidget* parent)
    : QDockWidget(tr("Lesson"), parent), m_ui(new Ui::LessonPanel), m_controller(controller)
{
    setObjectName("lessonPanel");
    auto* contents = new QWidget(this);
    m_ui->setupUi(contents);
    setWidget(contents);
    m_ui->promptBox->hide();
    m_ui->backButton->setEnabled(false);
    m_ui->nextButton->setEnabled(false);
    connect(m_ui->nextButton, &QPushButton::clicked, this, &LessonPanel::next);
    connect(m_ui->backButton, &QPushButton::clicked, this, &LessonPanel::back);
    connect(m_ui->checkButton, &QPushButton::clicked, this, &LessonPanel::check);
    connect(m_ui->answerEdit, &QLineEdit::returnPressed, this, &LessonPanel::check);
    connect(m_ui->revealButton, &QPushButton::clicked, this, &LessonPanel::reveal);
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

bool LessonPanel::openLesson(const QString& path, std::vector<LoadError>& errors)
{
    LessonRun run;
    if (!loadLesson(path, run, errors))
        return false;
    m_run = std::move(run);
    m_path = path;
    const Lesson& lesson = m_run->lesson;
    m_ui->titleLabel->setText(
        QStringLiteral("<b>%1</b>%2")
            .arg(QString::fromStdString(lesson.title).toHtmlEscaped(),
                 lesson.slide.empty()
                     ? QString()
                     : QStringLiteral("<br><i>%1</i>")
                           .arg(QString::fromStdString(lesson.slide).toHtmlEscaped())));
    emit lessonOpened(QString::fromStdString(lesson.title));
    m_step = -1;
    showStep(0);
    return true;
}

void LessonPanel::showStep(int index)
{
    if (!m_run || index < 0 || index >= stepCount())
        return;
    const bool sameRun = m_step >= 0 && m_run->traces[index] == m_run->traces[m_step] &&
                         m_controller->tracePointer() == m_run->traces[index];
    m_step = index;
    const LessonStep& step = m_run->lesson.steps[index];
    // The run this step needs, then its cursor: the debugger moves with the lesson.
    if (!sameRun)
        m_controller->showRun(m_run->scene, m_run->traces[index]);
    m_controller->seek(m_run->stepIndex[index]);
    if (step.polygon)
        m_controller->selectPolygon(*step.polygon);
    if (step.pixel)
        m_controller->selectPixel(QPoint(step.pixel->first, step.pixel->second));

    m_ui->narration->setMarkdown(QString::fromStdString(step.text));
    m_ui->lessonStepLabel->setText(tr("step %1 of %2").arg(index + 1).arg(stepCount()));
    m_ui->backButton->setEnabled(index > 0);
    m_ui->nextButton->setEnabled(true);
    m_ui->nextButton->setText(index + 1 < stepCount() ? tr("&Next >") : tr("&Next lesson >"));
    m_ui->promptBox->setVisible(step.prompt.has_value());
    m_ui->answerEdit->clear();
    m_ui->feedback->clear();
    m_ui->worked->clear();
    m_ui->worked->hide();
    if (step.prompt)
        m_ui->question->setText(QString::fromStdString(step.prompt->question));
    if (!step.panel.empty())
        emit panelWanted(QString::fromStdString(step.panel));
    if (!step.view.empty())
        emit viewWanted(QString::fromStdString(step.view));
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
    if (m_run && m_step > 0)
        showStep(m_step - 1);
}

void LessonPanel::check()
{
    if (!m_run || !m_run->lesson.steps[m_step].prompt)
        return;
    const Prompt& prompt = *m_run->lesson.steps[m_step].prompt;
    const std::vector<double> given = parseAnswer(m_ui->answerEdit->text().toStdString());
    if (given.empty()) {
        m_ui->feedback->setText(tr("Type a number, or a vector as x, y, z."));
        return;
    }
    // Checked against the run itself: what the Trace holds at this step.
    Cursor cursor(m_run->traces[m_step]);
    cursor.seek(m_run->stepIndex[m_step]);
    const QuantityValue value = evaluate(prompt.quantity, cursor);
    if (given.size() != value.values.size()) {
        m_ui->feedback->setText(
            tr("The answer has %n number(s).", "", static_cast<int>(value.values.size())));
        return;
    }
    if (answerMatches(value.values, given, prompt.tolerance))
        m_ui->feedback->setText(
            tr("Right: %1.").arg(QString::fromStdString(answerText(value.values))));
    else
        m_ui->feedback->setText(tr("Not quite (within %1 counts). Try again, or show the answer.")
                                    .arg(prompt.tolerance));
}

void LessonPanel::reveal()
{
    if (!m_run || !m_run->lesson.steps[m_step].prompt)
        return;
    Cursor cursor(m_run->traces[m_step]);
    cursor.seek(m_run->stepIndex[m_step]);
    const QuantityValue value = evaluate(m_run->lesson.steps[m_step].prompt->quantity, cursor);
    m_ui->feedback->setText(
        tr("The answer: %1").arg(QString::fromStdString(answerText(value.values))));
    m_ui->worked->setPlainText(QString::fromStdString(value.worked));
    m_ui->worked->show();
}

} // namespace pipestep
