// SPDX-License-Identifier: MIT
#pragma once

#include "edgelistmodel.h"
#include "fittedcolumns.h"
#include "lazyrefresh.h"
#include "panel.h"

namespace Ui {
class EdgeListPanel;
}

namespace pipestep {

class StepController;

// The current polygon's edge list: y, xL, zL, xR, zR and the pixels covered, row by row,
// with the scanline the z-buffer has reached marked and the rows still to come greyed.
class EdgeListPanel : public Panel {
    Q_OBJECT
public:
    std::optional<QImage> snapshotPicture(const QString& at) const override;
    explicit EdgeListPanel(StepController* controller, QWidget* parent = nullptr);
    ~EdgeListPanel() override;

    EdgeListModel& model()
    {
        m_refresh->current();
        return m_model;
    }
    QString heading() const;

private:
    void showStep() override { refresh(); }
    void refresh();
    void refreshNow();
    int rowBeingDrawn() const; // the scanline worked out under the table, or -1
    void scrollToCurrentRow();

    Ui::EdgeListPanel* m_ui;
    FittedColumns* m_columns = nullptr;
    EdgeListModel m_model;
    LazyRefresh* m_refresh;
};

} // namespace pipestep
