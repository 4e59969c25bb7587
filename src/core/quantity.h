#pragma once

#include "cursor.h"
#include "lesson.h"

#include <string>
#include <vector>

namespace pipestep {

// A quantity's value in a run at the cursor's step, and how the lecture works it out with the
// run's own numbers. `error` says why when there is no such value (a culled polygon has no
// cosine; polygon 99 does not exist).
struct QuantityValue {
    std::vector<double> values;
    std::string worked; // plain text, one line per step of the working
    std::string error;

    bool ok() const { return error.empty(); }
};

QuantityValue evaluate(const Quantity& quantity, Cursor& cursor);

// What each of a quantity's `count` numbers is called, for a student's feedback: x, y, z of a
// vector, r, g, b of a colour, xL, zL, xR, zR of an edge row; "part k" otherwise.
std::vector<std::string> partNames(const Quantity& quantity, size_t count);

} // namespace pipestep
