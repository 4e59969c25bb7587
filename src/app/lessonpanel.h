// SPDX-License-Identifier: MIT
#pragma once

#include "lessonrun.h"
#include "panel.h"

#include <optional>

namespace Ui {
class LessonPanel;
}

namespace pipestep {

class CompareRun;
class StepController;

// A guided lesson: its narration, step n of m, back and next (the debugger moves with them),
// and a prompt to answer before the worked answer is shown with the run's own numbers.
class LessonPanel : public Panel {
    Q_OBJECT
public:
    explicit LessonPanel(StepController* controller, QWidget* parent = nullptr);
    ~LessonPanel() override;

    // Opens a lesson at its first step; on failure `errors` says why and nothing changes.
    bool openLesson(const QString& path, std::vector<LoadError>& errors);
    // Leaves the lesson; the debugger stays where it is.
    void closeLesson();
    bool hasLesson() const { return m_run.has_value(); }
    const LessonRun& run() const { return *m_run; }
    QString path() const { return m_path; }
    int stepIndex() const { return m_step; }
    // Whether Next on the last step has a lesson to go on to, and Back on the first one.
    void setNeighbours(bool previous, bool next);
    // Compare mode, which a step with "compare" starts and every other step ends.
    void setCompare(CompareRun* compare) { m_compare = compare; }
    int stepCount() const;
    QString narration() const;
    QString feedback() const;
    QString worked() const;
    // The questions further on, not yet answered (nor their answers shown), of the steps that
    // run on the trace the debugger shows: what stays hidden besides the open question's.
    std::vector<Quantity> unansweredOnThisRun() const;
    // Which steps' questions are answered (or their answers shown), one a step.
    const std::vector<bool>& answered() const { return m_settled; }
    // The question of the step shown, while it is not answered (nor its answer shown).
    std::optional<Quantity> openQuestion() const;
    // Whether the debugger shows the run of lesson step `step`.
    bool showsRunOf(size_t step) const;
    // Laid out for a wide, short place (presentation mode) or a narrow column.
    void setCompact(bool compact);
    // The height that shows the whole narration and the prompt without scrolling.
    int wantedHeight() const;

public slots:
    void showStep(int index);
    void next();
    void back();
    void check();
    void reveal();

signals:
    void panelWanted(const QString& name); // "shading", "pixel", ...
    void viewWanted(const QString& view);  // "image", "depth", "scene", "all"
    void pastTheEnd();                     // next() on the last step
    void beforeTheStart();                 // back() on the first step
    void lessonOpened(const QString& title);
    void lessonClosed();
    void contentsChanged(); // a new step, or the answer shown: wantedHeight() may differ
    // The panels that would give the open question's answer away ("shading", "polygons",
    // ...), to be covered until it is answered; empty when there is nothing to withhold.
    // The open question, or what later ones ask, changed: the views hide what they must.
    void questionsChanged();

protected:
    void resizeEvent(QResizeEvent* event) override;

private:
    void showNarration(const std::string& text);      // a step's words, headings one size up
    void showPrompt(int index, const Prompt& prompt); // its question, what to type, the focus
    void keepQuestionWhole();
    // Stepping stops where an unanswered question of the run shown is asked.
    void holdAtTheQuestions();
    // Moves the run on to where the prompt's answer is taken, if that is a later step; what to
    // add to the feedback about it.
    QString moveToTheReveal();
    void showTitle();

    Ui::LessonPanel* m_ui;
    CompareRun* m_compare = nullptr;
    std::optional<LessonRun> m_run;
    QString m_path;
    int m_step = 0;
    bool m_hasPrevious = false;
    bool m_hasNext = false;
    bool m_compact = false;
    std::vector<bool> m_settled; // each step's question answered right or shown
};

} // namespace pipestep
