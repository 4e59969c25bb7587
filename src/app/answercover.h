// SPDX-License-Identifier: MIT
#pragma once

#include <QLabel>

namespace pipestep {

// A sheet over a panel that would show the answer to the lesson's open question: the panel
// comes forward with the step, its numbers once the student has answered or asked for the
// answer. It follows its panel's size.
class AnswerCover : public QLabel {
    Q_OBJECT
public:
    explicit AnswerCover(QWidget* panelContents);
    // The open question's answer, or a later question's.
    void setLater(bool later);

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;
};

} // namespace pipestep
