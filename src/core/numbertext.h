#pragma once

#include <string>

namespace pipestep {

// The shortest text that reads back as the same float: what tables and exports print, so a
// value a student copies from a panel is exactly the value the pipeline used.
std::string numberText(float value);

// A float rounded for reading aloud, e.g. fixedText(0.30901, 2) == "0.31".
std::string fixedText(float value, int decimals);

// A float to a few significant digits, for sentences: significantText(0.30901f) == "0.309".
std::string significantText(float value, int digits = 3);

} // namespace pipestep
