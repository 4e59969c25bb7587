// SPDX-License-Identifier: MIT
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
    RoundedSpans,           // rounds xL and xR and draws both ends
    TruncatedSpans,         // starts at the first whole x after xL and stops at the last before xR
    SlideNz,                // culls on the slide's shifted 'nz', which is really n.y
    CullSign,               // culls n.z < 0 instead of n.z > 0
    NoCull,                 // culls nothing, leaving the hiding to the z-buffer
    LightNotRotated,        // leaves the light as the file gave it while the polygons turn
    LightTranslated,        // moves the light by the fit's translation too
    LightNotNormalised,     // takes cos = n^ . d with d as long as the file wrote it
    NormalNotNormalised,    // takes cos = n . d^ with the cross product's own n
    ClampBeforeReflectance, // O = min(1, a + I cos) R
    DepthReversed,          // keeps the farthest surface
    DepthStartsAtZero,      // starts the z-buffer at 0 instead of +inf
    LastRowDrawn,           // draws the row at ymax too
    YUp,                    // counts rows from the bottom
    LightReversed,          // takes the light's direction from the light, not towards it
    NormalReversed,         // n = b x a: the cull and the shading both turned round
    ChannelsReversed,       // writes a colour's channels as (b, g, r)
    NoClamp,                // leaves out min(1, ...): a channel above 255 wraps round in 8 bits
    AmbientTwice,           // adds the ambient twice: (2a + I cos) R
    FlatDepth,              // takes the first vertex's z for the whole polygon
    LastColumnDrawn,        // draws the pixel at xR too: x <= xR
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

struct RunRules;

// A mistake's row of the one table (mistakes.cpp): all that is known of it but the stage code
// its rule changes.
struct MistakeInfo {
    Mistake mistake;
    const char* name;    // as settings, lessons and the CLI write it: "rounded-spans"
    const char* wrote;   // what a student would have written, in one line
    const char* advice;  // what to check when a renderer's image looks like it, in a sentence
    const char* decides; // the decision it takes over, or null when it shares none
    void (*apply)(struct RunRules& rules); // what it changes in the rules the stages take
};
const std::vector<MistakeInfo>& mistakeTable();
std::optional<Mistake> mistakeNamed(std::string_view name);
std::string mistakeName(Mistake m);
// The names of a set, in the table's order, with ", " between: "rounded-spans, slide-nz".
std::string mistakesText(Mistakes set);
// The advice of each mistake of a set, in the table's order, a sentence each.
std::string mistakesAdvice(Mistakes set);

} // namespace pipestep
