#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace pipestep {

// The classic mistakes of a student's renderer, to run the lecture's pipeline with on purpose
// and see what each does. Off by default; a run with one on is named so wherever it is shown.
enum class Mistake : uint8_t {
    RoundedSpans,   // rounds xL and xR and draws both ends
    TruncatedSpans, // starts at the first whole x after xL and stops at the last before xR
    SlideNz,        // culls on the slide's shifted 'nz', which is really n.y
    CullSign,       // culls n.z < 0 instead of n.z > 0
    NoCull,         // culls nothing, leaving the hiding to the z-buffer
};

// A set of mistakes, one bit each.
using Mistakes = uint32_t;
constexpr Mistakes mistakeBit(Mistake m)
{
    return Mistakes{1} << static_cast<unsigned>(m);
}
constexpr bool has(Mistakes set, Mistake m)
{
    return (set & mistakeBit(m)) != 0;
}

struct MistakeInfo {
    Mistake mistake;
    const char* name;  // as settings, lessons and the CLI write it: "rounded-spans"
    const char* wrote; // what a student would have written, in one line
};
const std::vector<MistakeInfo>& mistakeTable();
std::optional<Mistake> mistakeNamed(std::string_view name);
std::string mistakeName(Mistake m);
// The names of a set, in the table's order, with ", " between: "rounded-spans, slide-nz".
std::string mistakesText(Mistakes set);

} // namespace pipestep
