// SPDX-License-Identifier: MIT
#include "statusreport.h"

#include "numbertext.h"
#include "sceneopener.h"
#include "stepcontroller.h"

#include <QFileInfo>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QStatusBar>

namespace pipestep {

namespace {
constexpr uint64_t kBigTraceBytes = 100'000'000; // a trace this big is shown
}

StatusReport::StatusReport(QStatusBar* bar, StepController* controller, SceneOpener* opener)
    : QObject(bar), m_bar(bar), m_controller(controller), m_opener(opener)
{
    m_progress = new QProgressBar(bar);
    m_progress->setMaximumWidth(240);
    m_progress->hide();
    m_cancel = new QPushButton(tr("Cancel"), bar);
    m_cancel->setObjectName("cancelButton");
    m_cancel->hide();
    m_settings = new QLabel(bar);
    m_settings->setObjectName("settingsLabel");
    m_settings->setToolTip(tr("How the settings differ from those a scene opens with "
                              "(Scene > Reset to the defaults)"));
    m_traceSize = new QLabel(bar);
    m_traceSize->setObjectName("traceSizeLabel");
    m_traceSize->setToolTip(
        tr("The memory this run's trace holds: every z-buffer write, and copies of the "
           "z-buffer to step back quickly. A run whose trace would not fit the limit (a quarter "
           "of the machine's memory, or pipestep --trace-limit MB) is refused before it starts."));
    m_traceSize->hide();
    bar->addPermanentWidget(m_settings);
    bar->addPermanentWidget(m_traceSize);
    bar->addPermanentWidget(m_progress);
    bar->addPermanentWidget(m_cancel);

    connect(controller, &StepController::traceChanged, this, &StatusReport::showRun);
    connect(controller, &StepController::runStarted, this, [this] {
        showWork(static_cast<int>(m_controller->scene().polygons.size()),
                 tr("Running the pipeline..."));
    });
    connect(controller, &StepController::runProgress, m_progress, &QProgressBar::setValue);
    connect(controller, &StepController::runFinished, this, [this](bool cancelled) {
        hideWork();
        m_bar->showMessage(
            cancelled ? tr("Cancelled: the previous run is still shown.") : tr("Done."), 4000);
    });
    // Cancel acts the moment it is pressed: a run that ends before the button is let go is
    // still undone.
    connect(m_cancel, &QPushButton::pressed, this, [this] {
        if (m_opener->isOpening())
            m_opener->cancel();
        else
            m_controller->cancelRun();
    });
    connect(opener, &SceneOpener::started, this, [this](const QString& path) {
        showWork(1000, tr("Reading %1...").arg(QFileInfo(path).fileName()));
    });
    connect(opener, &SceneOpener::progress, m_progress, &QProgressBar::setValue);
    auto read = [this] {
        hideWork();
        m_bar->clearMessage();
    };
    connect(opener, &SceneOpener::opened, this, read);
    connect(opener, &SceneOpener::failed, this, read);
    connect(opener, &SceneOpener::cancelled, this, [this](const QString& path) {
        hideWork();
        m_bar->showMessage(tr("Opening %1 cancelled: the scene shown before stays.")
                               .arg(QFileInfo(path).fileName()),
                           6000);
    });
    showRun();
}

void StatusReport::showWork(int maximum, const QString& message)
{
    m_progress->setRange(0, maximum);
    m_progress->setValue(0);
    m_progress->show();
    m_cancel->show();
    m_bar->showMessage(message);
}

void StatusReport::hideWork()
{
    m_progress->hide();
    m_cancel->hide();
}

void StatusReport::setMistakesWithheld(bool withheld)
{
    if (withheld == m_mistakesWithheld)
        return;
    m_mistakesWithheld = withheld;
    showRun();
}

void StatusReport::showRun()
{
    const bool has = m_controller->hasTrace();
    Settings shown = has ? m_controller->settings() : Settings();
    if (m_mistakesWithheld)
        shown.mistakes = 0; // named once the question is answered
    const QString changed = has ? QString::fromStdString(settingsDifferences(shown)) : QString();
    m_settings->setText(changed.isEmpty() ? QString() : tr("Settings: %1").arg(changed));
    m_settings->setVisible(!changed.isEmpty());
    // Only a big run's size is worth the room: it tells why the next one may be refused.
    const uint64_t bytes = has ? m_controller->trace().bytes() : 0;
    m_traceSize->setVisible(bytes >= kBigTraceBytes);
    m_traceSize->setText(tr("Trace: %1 MB").arg(QString::fromStdString(fixedText(bytes / 1e6, 0))));
}

} // namespace pipestep
