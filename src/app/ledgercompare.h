// SPDX-License-Identifier: MIT
#pragma once

#include "trace.h"

#include <QString>

#include <memory>
#include <vector>

namespace pipestep {

// Compare mode in the ledger: what it shows of run A beside B's row. One column a quantity
// (status, the unit normal, cos and the highlight's max(0, r . v)^p of light 1, colour, pixels
// written, pixels owned), A's value written only where it differs from B's, exactly.
enum class LedgerQuantity { Status, Normal, Cosine, Highlight, Colour, Drawn, Kept };
constexpr int kLedgerQuantities = 7;

// A run at a step, as the ledger reads it.
struct LedgerStep {
    const Trace* trace = nullptr;
    int64_t index = 0;
    size_t logPosition = 0;
    const std::vector<uint32_t>* owned = nullptr; // pixels each polygon owns there
};

// A quantity of a polygon as known at the step: none where the step does not know it yet, or it
// has none (a culled polygon's cosine); else its numbers (a status as its enum's value),
// compared exactly.
struct LedgerNumbers {
    int count = 0;
    double values[3] = {};
    bool operator==(const LedgerNumbers&) const = default;
};
LedgerNumbers ledgerNumbers(const LedgerStep& run, int polygon, LedgerQuantity quantity);
// Written out: exact (every digit) or rounded to 4 decimals (for reading); empty for none.
QString ledgerText(const LedgerNumbers& numbers, LedgerQuantity quantity, bool exact);
QString ledgerHeading(LedgerQuantity quantity); // "status in A", ...

} // namespace pipestep
