// SPDX-License-Identifier: MIT
#pragma once

#include "lazyrefresh.h"
#include "operationtablemodel.h"
#include "panel.h"

namespace Ui {
class MatrixPanel;
}

namespace pipestep {

class CompareRun;

class StepController;

// Stage 1 and 2 as matrices: the model operations in order, each editable, with its 4x4; the
// view and fit matrices; the combined matrix; and one vertex multiplied out, (x, y, z, 1) to
// its screen position, as the lecture's pseudocode does it.
class MatrixPanel : public Panel {
    Q_OBJECT
public:
    std::optional<QImage> snapshotPicture(const QString& at) const override;
    explicit MatrixPanel(StepController* controller, QWidget* parent = nullptr);
    ~MatrixPanel() override;

    OperationTableModel& model() { return m_model; }
    // Compare mode: the combined matrices of A and B, the entries that differ marked.
    void setCompare(CompareRun* compare);
    QString text() const; // what it shows, as plain text
    QString html() const; // and as the document it is

protected:
    void resizeEvent(QResizeEvent* event) override;

private:
    void showHtml(const QString& html);
    void traceChanged();
    void showMatrices();
    void showMatricesNow();
    void editOperations(const std::vector<Operation>& operations);

    Ui::MatrixPanel* m_ui;
    OperationTableModel m_model;
    bool m_splitByHand = false; // the user dragged the handle: keep their split
    QString m_html;             // what the matrices show now
    LazyRefresh* m_refresh;
    CompareRun* m_compare = nullptr;
};

} // namespace pipestep
