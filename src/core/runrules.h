// SPDX-License-Identifier: MIT
#pragma once

#include "convention.h"
#include "cull.h"
#include "edgelist.h"
#include "framebuffer.h"
#include "mistakes.h"
#include "shading.h"

#include <optional>
#include <string>

namespace pipestep {

// Stage 1's light: the lecture's turns with the view only, is never moved, and is unit length.
struct LightRule {
    bool turnsWithView = true; // false: light-not-rotated
    bool movesWithFit = false; // light-translated
    bool unitLength = true;    // false: light-not-normalised
    bool towardsLight = true;  // false: light-reversed

    bool operator==(const LightRule&) const = default;
};

// The rules each stage of a run takes, made once from its mistakes on purpose and its
// convention: the stages see only these, never a mistake's flag. Which mistake changes which
// rule is written once, in runrules.cpp's table.
struct RunRules {
    LightRule light;
    FacingTest facing;
    ShadeRule shade;
    EdgeListRule edgeList;
    SpanRule span = SpanRule::Centres;
    ZBufferRule zBuffer;

    bool operator==(const RunRules&) const = default;
};
RunRules runRules(Mistakes mistakes, Convention convention = Convention::PixelCentres);

// `base` with `added` made too: those of `base` that decide what one of `added` decides go (a
// lesson made with rounded-spans loses its own truncated-spans).
Mistakes withMistakes(Mistakes base, Mistakes added);

// Why a set of mistakes cannot be made together, if it cannot: two that decide the same rule
// ("cull-sign and no-cull both decide which polygons face away").
std::optional<std::string> mistakesConflict(Mistakes mistakes);

} // namespace pipestep
