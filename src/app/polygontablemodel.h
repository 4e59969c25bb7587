// SPDX-License-Identifier: MIT
#pragma once

#include "exporttables.h"
#include "ledgercompare.h"
#include "trace.h"

#include <QAbstractTableModel>

#include <memory>
#include <vector>

namespace pipestep {

// The polygon ledger: a row per polygon in file order, everything stage 3 and 4a decided for
// it and what it wrote, as known at the cursor's step: no status before Cull, a polygon's
// cosines and colour from its Shade step on, the pixels written and owned as of the step. The
// display rounds to 4 decimals; Qt::UserRole gives the exact value (for sorting and copying).
class PolygonTableModel : public QAbstractTableModel {
    Q_OBJECT
public:
    enum Column { Index, Status, Reason, Normal, Nx, Ny, Nz, FirstCosine };

    explicit PolygonTableModel(QObject* parent = nullptr);

    void setTrace(std::shared_ptr<const Trace> trace);
    // The step shown, and the pixels each polygon owns in the z-buffer there.
    void setStep(int64_t index, const std::vector<uint32_t>& owned);

    // What a lesson's unanswered questions ask for stays hidden ("?"), shown, sorted and
    // copied alike: a polygon and the parts of its row.
    enum Part : unsigned {
        NormalPart = CsvNormal, // the parts polygons.csv keeps back too
        CosinePart = CsvCosine,
        ColourPart = CsvColour,
        DrawnPart = CsvDrawn,
        KeptPart = CsvKept
    };
    void setWithheld(std::vector<std::pair<int, unsigned>> parts);

    // Compare mode: run A at its step beside this run (B), a column a quantity after the
    // others, A's value where it differs from B's (ledgercompare.h).
    void setOther(std::shared_ptr<const Trace> a, int64_t index,
                  const std::vector<uint32_t>& owned);
    void clearOther();
    bool hasOther() const { return m_other != nullptr; }
    int otherColumn() const { return keptColumn() + 1; }
    bool differsFromOther(int polygon) const;
    bool isWithheld(int polygon, int column) const;
    const std::vector<std::pair<int, unsigned>>& withheld() const { return m_withheld; }

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation,
                        int role = Qt::DisplayRole) const override;

    // Where the columns after the cosines (and on shiny surfaces the highlights) start.
    int reflectanceColumn() const { return FirstCosine + lightColumns(); }
    int colourColumn() const { return reflectanceColumn() + 3; }
    int swatchColumn() const { return colourColumn() + 3; }
    int drawnColumn() const { return swatchColumn() + 1; }
    int keptColumn() const { return drawnColumn() + 1; }

private:
    static QVariant withheldData(int role);                   // "?" until answered
    QVariant otherRunData(int p, int column, int role) const; // run A's, where it differs
    QVariant value(int p, int column, bool exact) const;      // shown rounded, or exactly (sorting)
    static int lightColumns(const Trace* trace);
    int lightColumns() const;
    int cosineColumns() const { return m_trace ? std::max(1, m_trace->lightCount()) : 1; }
    // Colours go to 8 bits truncated under the comp261 convention.
    bool truncates() const
    {
        return m_trace && m_trace->settings.convention == Convention::Comp261;
    }
    std::shared_ptr<const Trace> m_trace;
    int64_t m_index = 0;
    size_t m_logPosition = 0;
    std::vector<uint32_t> m_owned;
    std::vector<std::pair<int, unsigned>> m_withheld; // a lesson's few questions
    LedgerStep shown() const { return {m_trace.get(), m_index, m_logPosition, &m_owned}; }
    LedgerStep other() const { return {m_other.get(), m_otherIndex, m_otherLog, &m_otherOwned}; }
    std::shared_ptr<const Trace> m_other; // compare mode's run A
    int64_t m_otherIndex = 0;
    size_t m_otherLog = 0;
    std::vector<uint32_t> m_otherOwned;
};

} // namespace pipestep
