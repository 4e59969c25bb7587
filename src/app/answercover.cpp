// SPDX-License-Identifier: MIT
#include "answercover.h"

#include <QEvent>

namespace pipestep {

AnswerCover::AnswerCover(QWidget* panelContents) : QLabel(panelContents)
{
    setObjectName("answerCover");
    setLater(false);
    setWordWrap(true);
    setAlignment(Qt::AlignCenter);
    setMargin(12);
    setAutoFillBackground(true);
    QPalette sheet = palette();
    sheet.setColor(QPalette::Window, QColor(238, 242, 250));
    sheet.setColor(QPalette::WindowText, QColor(30, 40, 70));
    setPalette(sheet);
    panelContents->installEventFilter(this);
    setGeometry(panelContents->rect());
    hide();
}

void AnswerCover::setLater(bool later)
{
    setText(later ? tr("Later.\n\nWhat this panel shows now answers a question further on in "
                       "the lesson. It opens once that question is answered.")
                  : tr("Predict first.\n\nThis panel holds the answer to the lesson's question: "
                       "type yours in the Lesson panel and Check, or press Show the answer."));
}

bool AnswerCover::eventFilter(QObject* watched, QEvent* event)
{
    if (watched == parent() && event->type() == QEvent::Resize)
        setGeometry(parentWidget()->rect());
    return QLabel::eventFilter(watched, event);
}

} // namespace pipestep
