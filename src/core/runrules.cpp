// SPDX-License-Identifier: MIT
#include "runrules.h"

namespace pipestep {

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
    for (const MistakeInfo& mistake : mistakeTable())
        if (has(mistakes, mistake.mistake))
            mistake.apply(rules);
    return rules;
}

Mistakes withMistakes(Mistakes base, Mistakes added)
{
    Mistakes kept = base;
    const std::vector<MistakeInfo>& table = mistakeTable();
    for (const MistakeInfo& old : table)
        for (const MistakeInfo& made : table)
            if (has(base, old.mistake) && has(added, made.mistake) && old.decides && made.decides &&
                std::string(old.decides) == made.decides)
                kept &= ~mistakeBit(old.mistake);
    return kept | added;
}

std::optional<std::string> mistakesConflict(Mistakes mistakes)
{
    const std::vector<MistakeInfo>& table = mistakeTable();
    for (const MistakeInfo& a : table)
        for (const MistakeInfo& b : table)
            if (&a < &b && a.decides && b.decides && std::string(a.decides) == b.decides &&
                has(mistakes, a.mistake) && has(mistakes, b.mistake))
                return mistakeName(a.mistake) + " and " + mistakeName(b.mistake) +
                       " cannot be made together: both decide " + a.decides;
    return std::nullopt;
}

} // namespace pipestep
