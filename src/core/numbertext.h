// SPDX-License-Identifier: MIT
#pragma once

#include <string>
#include <string_view>

namespace pipestep {

// Every number a person reads or a file holds is written and read here, with '.' as the
// decimal point whatever the user's locale, as the lecture writes numbers. Built on {fmt} and
// fast_float, which never look at the locale (and, unlike std::to_chars for floating point,
// compile for WebAssembly too).

// The shortest text that reads back as the same double, or the same float: what files and
// exact copies hold, so a number a student copies is the one the pipeline used.
std::string numberText(double value);
std::string numberText(float value);
// The same text written at `out`, which has room for numberTextRoom characters, returning its
// end: for files of millions of numbers, with no string made for each. And a whole number.
constexpr int numberTextRoom = 32;
char* writeNumberText(char* out, double value);
char* writeWholeText(char* out, long long value);

// Rounded for reading, e.g. fixedText(0.30901, 2) == "0.31". Never "-0.00".
std::string fixedText(double value, int decimals);

// A few significant digits, for sentences: significantText(0.30901) == "0.309".
std::string significantText(double value, int digits = 3);

// At least `digits` significant digits without an exponent, for a table: 57600 is "57600",
// 0.00031215 "0.0003122", -1.5 "-1.500"; only the very small or large get one ("1.2e-12").
std::string readableText(double value, int digits = 4);

// Why a text is not a number.
enum class NumberProblem {
    None,
    Empty,
    NotANumber, // "ten", "1,5" where one number belongs, "+-5"
    NotFinite,  // "inf", "nan"
    TooLarge,   // "1e400", a whole number past 64 bits
};

// A whole token as a finite number: "1", "-2.5", "+3e2", ".5". One sign at most; no spaces.
NumberProblem readNumber(std::string_view text, double& value);

// A whole token as a whole number: "12", "-3", "+4". No fraction, no exponent.
NumberProblem readWholeNumber(std::string_view text, long long& value);

} // namespace pipestep
