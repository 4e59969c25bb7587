// SPDX-License-Identifier: MIT
#include "mistakes.h"

#include "runrules.h"

#include <limits>

namespace pipestep {

// Each mistake in one row: its name, the line a student would have written, the advice, which
// of the lecture's decisions it takes over (two deciding the same thing cannot be made
// together) and the change it makes to the run's rules.
const std::vector<MistakeInfo>& mistakeTable()
{
    static const std::vector<MistakeInfo> table = {
        {Mistake::RoundedSpans, "rounded-spans",
         "for (x = round(xL); x <= round(xR); x++): both ends drawn, a shared edge's pixels twice",
         "Your spans draw both ends: go from the first pixel centre at or after xL up to, not "
         "including, the one at xR.",
         "where a span starts and ends", [](RunRules& r) { r.span = SpanRule::Rounded; }},
        {Mistake::TruncatedSpans, "truncated-spans",
         "for (x = ceil(xL); x < (int) xR; x++): both ends cut, a crack along a shared edge",
         "Your spans lose a pixel at each end, leaving cracks between polygons: draw the pixels "
         "whose centres x + 0.5 lie in [xL, xR).",
         "where a span starts and ends", [](RunRules& r) { r.span = SpanRule::Cut; }},
        {Mistake::SlideNz, "slide-nz",
         "cull if a3 b1 - a1 b3 > 0, the slide's 'nz', which is really n.y",
         "You cull on the wrong component of the normal: n.z is a_x b_y - a_y b_x.",
         "which polygons face away",
         [](RunRules& r) {
             r.facing = {1, 1, "slide-nz"};
         }},
        {Mistake::CullSign, "cull-sign", "cull if n.z < 0: the faces turned to the viewer go",
         "You draw the polygons facing away: check the sign of n.z in your cull test (cull when "
         "n.z > 0).",
         "which polygons face away",
         [](RunRules& r) {
             r.facing = {2, -1, "cull-sign"};
         }},
        {Mistake::NoCull, "no-cull", "no cull at all: the z-buffer alone hides the far side",
         "You draw the polygons facing away too: cull those with n.z > 0 before shading them.",
         "which polygons face away",
         [](RunRules& r) {
             r.facing = {2, 0, "no-cull"};
         }},
        {Mistake::LightNotRotated, "light-not-rotated",
         "rotate the polygons, not the light: the light stays where the file put it",
         "Your light stays put while the model turns: rotate the light's direction with the same "
         "view rotation as the polygons.",
         nullptr, [](RunRules& r) { r.light.turnsWithView = false; }},
        {Mistake::LightTranslated, "light-translated",
         "d = normalise(R d + t): the light moved by the fit's translation as if a point",
         "Your light moves with the fit: a direction has no position, so translate the polygons "
         "only, never the light.",
         nullptr, [](RunRules& r) { r.light.movesWithFit = true; }},
        {Mistake::LightNotNormalised, "light-not-normalised",
         "cos = n^ . d with d as long as the file wrote it, not d / |d|",
         "Your light is not unit length: divide d by |d| before taking cos = n^ . d^.", nullptr,
         [](RunRules& r) { r.light.unitLength = false; }},
        {Mistake::NormalNotNormalised, "normal-not-normalised",
         "cos = n . d^ with n = a x b as the cross product gave it, not n / |n|",
         "Your normal is not unit length: divide n by |n| before taking cos = n^ . d^.", nullptr,
         [](RunRules& r) { r.shade.unitNormal = false; }},
        {Mistake::ClampBeforeReflectance, "clamp-before-reflectance",
         "O = min(1, a + I cos) x R: the light clamped before the reflectance, not the colour",
         "You clamp the light before multiplying by the reflectance: clamp the colour, min(1, (a + "
         "I cos) R), at the end.",
         nullptr, [](RunRules& r) { r.shade.clampFirst = true; }},
        {Mistake::DepthReversed, "depth-reversed",
         "if (z > depth[x][y]) with depth starting at -inf: the farthest surface kept",
         "Your z-buffer keeps the farthest surface: write a pixel when z < depth, with depth "
         "starting at +infinity.",
         "what the z-buffer starts at and keeps",
         [](RunRules& r) {
             r.zBuffer.empty = -std::numeric_limits<float>::infinity();
             r.zBuffer.farthest = true;
         }},
        {Mistake::DepthStartsAtZero, "depth-starts-at-zero",
         "depth[x][y] = 0 to start, not +inf: only what is nearer than z = 0 is drawn",
         "Your z-buffer starts at 0, so only surfaces nearer than z = 0 are drawn: start every "
         "depth at +infinity.",
         "what the z-buffer starts at and keeps", [](RunRules& r) { r.zBuffer.empty = 0.0f; }},
        {Mistake::LastRowDrawn, "last-row-drawn",
         "for (y = ymin; y <= ymax; y++): the row at ymax drawn too, whiskers at the bottom",
         "You draw the row at ymax too: a polygon's rows are those whose centre y + 0.5 lies in "
         "[ymin, ymax).",
         nullptr, [](RunRules& r) { r.edgeList.lastRowDrawn = true; }},
        {Mistake::YUp, "y-up",
         "image[x][height - 1 - y]: rows counted from the bottom, the image upside down",
         "Your image is upside down: row 0 is the top of the image, so write scanline y to image "
         "row y.",
         nullptr, [](RunRules& r) { r.zBuffer.rowsFromBottom = true; }},
        {Mistake::LightReversed, "light-reversed",
         "cos = n^ . -d^: the direction taken from the light to the surface, not towards the light",
         "Your light shines from the other side: d points from the surface towards the light, so "
         "take cos = n^ . d^ with d as the file gives it, not its negative.",
         nullptr, [](RunRules& r) { r.light.towardsLight = false; }},
        {Mistake::NormalReversed, "normal-reversed",
         "n = b x a, the cross product the other way round: the cull and the shading both turned",
         "Your normal points the wrong way: take n = a x b with a = v2 - v1 and b = v3 - v2, in "
         "that order; b x a culls the faces turned to the viewer and shades the rest from behind.",
         nullptr, [](RunRules& r) { r.facing.reversed = true; }},
        {Mistake::ChannelsReversed, "channels-reversed",
         "new Color(b, g, r): the colour's channels written the other way round",
         "Your red and blue are swapped: write a colour's channels in the order red, green, "
         "blue.",
         nullptr, [](RunRules& r) { r.zBuffer.channelsReversed = true; }},
        {Mistake::NoClamp, "no-clamp",
         "(byte) (255 O) with O = (a + I cos) R and no min(1, O): a channel above 255 wraps round",
         "Your brightest colours come out dark or in odd colours: clamp each channel, min(1, O), "
         "before writing it in 8 bits, where 256 wraps round to 0.",
         nullptr,
         [](RunRules& r) {
             r.shade.clamped = false;
             r.zBuffer.wraps = true;
         }},
        {Mistake::AmbientTwice, "ambient-twice",
         "light = a; light += a + I cos: the ambient added before the lights and again with them",
         "Your colours are too bright everywhere, even on faces turned from the light: add the "
         "ambient a once, O = min(1, (a + I cos) R).",
         nullptr, [](RunRules& r) { r.shade.ambientTwice = true; }},
        {Mistake::FlatDepth, "flat-depth",
         "depth = v1.z for every pixel: one vertex's z for the whole polygon, not interpolated",
         "Your z-buffer hides the wrong parts where polygons meet or cross: interpolate z down "
         "each edge and across each span, as you do x, instead of one vertex's z.",
         nullptr, [](RunRules& r) { r.edgeList.flatDepth = true; }},
        {Mistake::LastColumnDrawn, "last-column-drawn",
         "for (x = ceil(xL); x <= xR; x++): the pixel at xR drawn too, a column more on the right",
         "Your spans draw one pixel too many on the right: stop before xR, x < xR (at pixel "
         "centres, x + 0.5 < xR).",
         "where a span starts and ends",
         [](RunRules& r) {
             r.span = r.span == SpanRule::Whole ? SpanRule::WholeThrough : SpanRule::CentresThrough;
         }},
    };
    return table;
}

std::optional<Mistake> mistakeNamed(std::string_view name)
{
    for (const MistakeInfo& info : mistakeTable())
        if (name == info.name)
            return info.mistake;
    return std::nullopt;
}

std::string mistakeName(Mistake m)
{
    for (const MistakeInfo& info : mistakeTable())
        if (info.mistake == m)
            return info.name;
    return "?";
}

namespace {
// One field of each mistake of a set, in the table's order, `separator` between them.
std::string joined(Mistakes set, const char* MistakeInfo::*field, const char* separator)
{
    std::string text;
    for (const MistakeInfo& info : mistakeTable())
        if (has(set, info.mistake)) {
            // (Appended in two, not separator + ...: GCC 12 warns, wrongly, about that.)
            if (!text.empty())
                text.append(separator);
            text.append(info.*field);
        }
    return text;
}
} // namespace

std::string mistakesAdvice(Mistakes set)
{
    return joined(set, &MistakeInfo::advice, " ");
}

std::string mistakesText(Mistakes set)
{
    return joined(set, &MistakeInfo::name, ", ");
}

} // namespace pipestep
