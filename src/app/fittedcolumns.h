// SPDX-License-Identifier: MIT
#pragma once

#include <QObject>

#include <functional>
#include <optional>

class QTableView;

namespace pipestep {

// Keeps a table's columns as wide as their headings and the cells in sight, so that no number
// is cut to "0.8…": fitted afresh when the font changes (presentation mode) and, growing only,
// as the steps fill cells in or the table scrolls to wider ones, so that it never jumps.
class FittedColumns : public QObject {
public:
    // `afterFit` widens what the rows in sight cannot tell (the ledger's index column).
    explicit FittedColumns(QTableView* table, std::function<void()> afterFit = {});

    // Soon: once the event loop turns, for every call made until then.
    void fit(bool growOnly);

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    void fitNow(bool growOnly);

    QTableView* m_table;
    std::function<void()> m_afterFit;
    bool m_pending = false;       // a fit asked for while hidden, made afresh when shown
    std::optional<bool> m_queued; // one waiting for the event loop
};

} // namespace pipestep
