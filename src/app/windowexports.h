#pragma once

#include "panels.h"

#include <QObject>
#include <QString>

class QWidget;

namespace pipestep {

class StepController;

// What the window writes: a snapshot of the step (the files of pipestep-cli render, and each
// panel as a clean document for slides) and the open lesson's handout or worksheet. Each
// asks for a folder, starting where the last one went.
class WindowExports : public QObject {
    Q_OBJECT
public:
    WindowExports(QWidget* window, StepController* controller, const Panels& panels);

    void exportSnapshot();
    bool exportSnapshotTo(const QString& folder);
    void writeHandout(bool answers);
    bool writeHandoutTo(const QString& folder, bool answers);

    QString lastFolder() const { return m_lastFolder; }
    void setLastFolder(const QString& folder) { m_lastFolder = folder; }

signals:
    void failed(const QString& title, const QString& why);
    void written(const QString& message);

private:
    QString askForFolder(const QString& title);

    QWidget* m_window;
    StepController* m_controller;
    Panels m_panels;
    QString m_lastFolder;
};

} // namespace pipestep
