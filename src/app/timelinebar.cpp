// SPDX-License-Identifier: MIT
#include "timelinebar.h"

#include "stepcontroller.h"

#include <QEvent>
#include <QLabel>
#include <QSlider>

#include <limits>

namespace pipestep {

TimelineBar::TimelineBar(StepController* controller, QWidget* parent)
    : QToolBar(tr("Timeline"), parent), m_controller(controller)
{
    setObjectName("timelineToolBar");
    m_label = new QLabel(tr("no scene"), this);
    m_label->setObjectName("stepLabel");
    m_label->setContentsMargins(4, 0, 8, 0);
    m_label->installEventFilter(this);
    addWidget(m_label);
    m_timeline = new QSlider(Qt::Horizontal, this);
    m_timeline->setObjectName("timeline");
    m_timeline->setToolTip(tr("Every step of the run: drag to scrub"));
    m_timeline->setAccessibleName(tr("Timeline: every step of the run"));
    m_timeline->setEnabled(false);
    m_timeline->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
    addWidget(m_timeline);
    // Both change at every step; painting their own background spares the toolbar's beneath
    // them (its lines, the width of the window, were a millisecond of each step).
    m_label->setAutoFillBackground(true);
    m_timeline->setAutoFillBackground(true);
    connect(m_timeline, &QSlider::valueChanged, controller, &StepController::seek);
    connect(controller, &StepController::traceChanged, this, &TimelineBar::update);
    connect(controller, &StepController::cursorChanged, this, &TimelineBar::update);
    update();
}

bool TimelineBar::eventFilter(QObject* watched, QEvent* event)
{
    if (watched == m_label && event->type() == QEvent::FontChange)
        fitLabel();
    return QToolBar::eventFilter(watched, event);
}

void TimelineBar::update()
{
    const bool has = m_controller->hasTrace();
    m_timeline->setEnabled(has);
    if (!has) {
        m_label->setText(tr("no scene: File > Open"));
        return;
    }
    const QSignalBlocker block(m_timeline);
    m_timeline->setRange(0, static_cast<int>(std::min<int64_t>(m_controller->stepCount() - 1,
                                                               std::numeric_limits<int>::max())));
    // A click on the track jumps a fiftieth of the run, the arrow keys one step.
    m_timeline->setPageStep(std::max(1, m_timeline->maximum() / 50));
    m_timeline->setValue(static_cast<int>(m_controller->index()));
    const Step step = m_controller->step();
    m_label->setText(tr("step %1 of %2: %3")
                         .arg(m_controller->index() + 1)
                         .arg(m_controller->stepCount())
                         .arg(QString::fromStdString(stepTitle(step))));
    fitLabel();
}

void TimelineBar::fitLabel()
{
    if (!m_controller->hasTrace())
        return;
    // As wide as the longest this run can write in the label's font, so the slider stays put
    // as the text changes.
    const QString digits(QString::number(m_controller->stepCount()).size(), '8');
    const QString polygonDigits(QString::number(m_controller->trace().polygonCount()).size(), '8');
    const QString widest =
        tr("step %1 of %1: %2, polygon %3, scanline %4")
            .arg(digits, QString::fromStdString(longestStageTitle()), polygonDigits,
                 QString(QString::number(m_controller->trace().height()).size(), '8'));
    m_label->setFixedWidth(m_label->fontMetrics().horizontalAdvance(widest) +
                           m_label->contentsMargins().left() + m_label->contentsMargins().right() +
                           4);
}

} // namespace pipestep
