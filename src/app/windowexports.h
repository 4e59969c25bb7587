// SPDX-License-Identifier: MIT
#pragma once

#include "animation.h"
#include "panelregistry.h"
#include "panels.h"

#include <QObject>
#include <QString>

class QWidget;

namespace pipestep {

class AnswerCovering;
class StepController;

// What the window writes: a snapshot of the step (the files of pipestep-cli render, and each
// panel as a clean document for slides) and the open lesson's handout or worksheet. Each
// asks for a folder, starting where the last one went. While a lesson's question is open, each
// holds only what the screen shows.
class WindowExports : public QObject {
    Q_OBJECT
public:
    WindowExports(QWidget* window, StepController* controller, const Panels& panels,
                  const PanelRegistry* registry);

    void exportSnapshot();
    bool exportSnapshotTo(const QString& folder);
    void writeHandout(bool answers);
    // File > Export animation...: the dialog, then a GIF, with a progress bar and Cancel.
    void exportAnimation();
    // The GIF of `options` at `path`, made in the background while a progress dialog shows how
    // far it is and can cancel it (nothing is written then); false if it was not written.
    bool exportAnimationTo(const QString& path, const AnimationOptions& options);
    bool writeHandoutTo(const QString& folder, bool answers);

    // What a lesson's unanswered questions keep back: no file holds it (set before any export).
    void setCovering(const AnswerCovering* covering) { m_covering = covering; }

    QString lastFolder() const { return m_lastFolder; }
    void setLastFolder(const QString& folder) { m_lastFolder = folder; }

signals:
    void failed(const QString& title, const QString& why);
    void written(const QString& message);

private:
    bool exportSnapshotToFolder(const QString& folder);
    QString askForFolder(const QString& title);

    QWidget* m_window;
    StepController* m_controller;
    Panels m_panels;
    const PanelRegistry* m_registry;
    const AnswerCovering* m_covering = nullptr;
    QString m_lastFolder;
    QString m_lastAnimation;
};

} // namespace pipestep
