// SPDX-License-Identifier: MIT
#include "runrules.h"

#include <limits>

namespace pipestep {

namespace {

// What each mistake on purpose changes, and which of the lecture's decisions it takes over:
// two mistakes deciding the same thing cannot be made together.
struct MistakeRule {
    Mistake mistake;
    const char* decides; // the decision it takes over, or null when it shares none
    void (*apply)(RunRules& rules);
};

const MistakeRule mistakeRules[] = {
    {Mistake::RoundedSpans, "where a span starts and ends",
     [](RunRules& r) { r.span = SpanRule::Rounded; }},
    {Mistake::TruncatedSpans, "where a span starts and ends",
     [](RunRules& r) { r.span = SpanRule::Cut; }},
    {Mistake::SlideNz, "which polygons face away",
     [](RunRules& r) {
         r.facing = {1, 1, "slide-nz"};
     }},
    {Mistake::CullSign, "which polygons face away",
     [](RunRules& r) {
         r.facing = {2, -1, "cull-sign"};
     }},
    {Mistake::NoCull, "which polygons face away",
     [](RunRules& r) {
         r.facing = {2, 0, "no-cull"};
     }},
    {Mistake::LightNotRotated, nullptr, [](RunRules& r) { r.light.turnsWithView = false; }},
    {Mistake::LightTranslated, nullptr, [](RunRules& r) { r.light.movesWithFit = true; }},
    {Mistake::LightNotNormalised, nullptr, [](RunRules& r) { r.light.unitLength = false; }},
    {Mistake::NormalNotNormalised, nullptr, [](RunRules& r) { r.shade.unitNormal = false; }},
    {Mistake::ClampBeforeReflectance, nullptr, [](RunRules& r) { r.shade.clampFirst = true; }},
    {Mistake::DepthReversed, "what the z-buffer starts at and keeps",
     [](RunRules& r) {
         r.zBuffer.empty = -std::numeric_limits<float>::infinity();
         r.zBuffer.farthest = true;
     }},
    {Mistake::DepthStartsAtZero, "what the z-buffer starts at and keeps",
     [](RunRules& r) { r.zBuffer.empty = 0.0f; }},
    {Mistake::LastRowDrawn, nullptr, [](RunRules& r) { r.edgeList.lastRowDrawn = true; }},
    {Mistake::YUp, nullptr, [](RunRules& r) { r.zBuffer.rowsFromBottom = true; }},
};

} // namespace

RunRules runRules(Mistakes mistakes, Convention convention)
{
    // The convention first (where rows and pixels are sampled, how colours go to 8 bits), then
    // each mistake's change over it.
    RunRules rules;
    if (convention == Convention::Comp261) {
        rules.edgeList.wholeNumbers = true;
        rules.span = SpanRule::Whole;
        rules.zBuffer.wholeNumbers = true;
    }
    for (const MistakeRule& rule : mistakeRules)
        if (has(mistakes, rule.mistake))
            rule.apply(rules);
    return rules;
}

Mistakes withMistakes(Mistakes base, Mistakes added)
{
    Mistakes kept = base;
    for (const MistakeRule& old : mistakeRules)
        for (const MistakeRule& made : mistakeRules)
            if (has(base, old.mistake) && has(added, made.mistake) && old.decides && made.decides &&
                std::string(old.decides) == made.decides)
                kept &= ~mistakeBit(old.mistake);
    return kept | added;
}

std::optional<std::string> mistakesConflict(Mistakes mistakes)
{
    for (const MistakeRule& a : mistakeRules)
        for (const MistakeRule& b : mistakeRules)
            if (&a < &b && a.decides && b.decides && std::string(a.decides) == b.decides &&
                has(mistakes, a.mistake) && has(mistakes, b.mistake))
                return mistakeName(a.mistake) + " and " + mistakeName(b.mistake) +
                       " cannot be made together: both decide " + a.decides;
    return std::nullopt;
}

} // namespace pipestep
