#pragma once

#include "edgelistmodel.h"
#include "fittedcolumns.h"

#include <QDockWidget>

namespace Ui {
class EdgeListPanel;
}

namespace pipestep {

class StepController;

// The current polygon's edge list: y, xL, zL, xR, zR and the pixels covered, row by row,
// with the scanline the z-buffer has reached marked and the rows still to come greyed.
class EdgeListPanel : public QDockWidget {
    Q_OBJECT
public:
    explicit EdgeListPanel(StepController* controller, QWidget* parent = nullptr);
    ~EdgeListPanel() override;

    EdgeListModel& model() { return m_model; }
    QString heading() const;

private:
    void refresh();
    void scrollToCurrentRow();

    Ui::EdgeListPanel* m_ui;
    FittedColumns* m_columns = nullptr;
    StepController* m_controller;
    EdgeListModel m_model;
};

} // namespace pipestep
