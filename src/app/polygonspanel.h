// SPDX-License-Identifier: MIT
#pragma once

#include "fittedcolumns.h"
#include "panel.h"
#include "polygonsortmodel.h"
#include "polygontablemodel.h"

namespace Ui {
class PolygonsPanel;
}

namespace pipestep {

class CompareRun;

class StepController;

// The ledger: a row per polygon with its status and why, unit normal, cosines, reflectance,
// colour and pixels. Sortable, filterable by status, copyable as CSV; selecting a row selects
// the polygon everywhere.
class PolygonsPanel : public Panel {
    Q_OBJECT
public:
    std::optional<QImage> snapshotPicture(const QString& at) const override;
    explicit PolygonsPanel(StepController* controller, QWidget* parent = nullptr);
    ~PolygonsPanel() override;

    PolygonTableModel& model() { return m_model; }
    QSortFilterProxyModel& proxy() { return m_proxy; }
    // Compare mode: run A's columns beside B's, and a filter for the rows that differ.
    void setCompare(CompareRun* compare);

public slots:
    void copyAsCsv();

private:
    static constexpr int kDiffering = 5; // the "Show" choice after the four statuses
    void traceChanged();
    void cursorChanged();
    void showSelected(int polygon);
    void filter(int choice);
    void updateCount();

    Ui::PolygonsPanel* m_ui;
    FittedColumns* m_columns = nullptr;
    PolygonTableModel m_model;
    PolygonSortModel m_proxy;
    bool m_selecting = false;
    int m_culled = -1; // whether the step the proxy was sorted and filtered at knew statuses
};

} // namespace pipestep
