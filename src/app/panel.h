// SPDX-License-Identifier: MIT
#pragma once

#include <QDockWidget>
#include <QImage>

#include <optional>

namespace pipestep {

class StepController;

// What every panel of the window is (qrenderdoc's panels share one viewer interface): a dock
// with an id, as lessons, the answer covers and the exports name it (panelids.h), a view of the
// controller's Trace and Cursor that follows the run, and the picture a snapshot keeps of it.
class Panel : public QDockWidget {
    Q_OBJECT
public:
    // What a panel follows besides the run and its step.
    enum Follows : unsigned { TheStep = 0, ThePolygon = 1, ThePixel = 2 };

    Panel(const QString& id, const QString& title, StepController* controller, QWidget* parent);

    const QString& id() const { return m_id; }

    // The panel as a clean document for a snapshot's panel-ID.png, drawn from what it shows
    // (no window chrome, whether or not its tab is in front); none when it has none at this step.
    // `at` says which step: "at step 12 of 40".
    virtual std::optional<QImage> snapshotPicture(const QString& at) const;

    // "edge-list" as an object name, "edgeListPanel": what the window's tests and saved
    // layouts know it by.
    static QString objectNameOf(const QString& id);

protected:
    // Sets `contents` (its .ui set up in it) as what the dock shows.
    void setContents(QWidget* contents);
    // Shows the step again whenever the run or its step changes, and the selected polygon or
    // pixel as `also` says.
    void follow(unsigned also);
    // What following calls: the panel shows the controller's step.
    virtual void showStep() {}

    StepController* m_controller;

private:
    QString m_id;
};

} // namespace pipestep
