#include "mistakes.h"

namespace pipestep {

const std::vector<MistakeInfo>& mistakeTable()
{
    static const std::vector<MistakeInfo> table = {
        {Mistake::RoundedSpans, "rounded-spans",
         "for (x = round(xL); x <= round(xR); x++): both ends drawn, a shared edge's pixels twice"},
        {Mistake::TruncatedSpans, "truncated-spans",
         "for (x = ceil(xL); x < (int) xR; x++): both ends cut, a crack along a shared edge"},
        {Mistake::SlideNz, "slide-nz",
         "cull if a3 b1 - a1 b3 > 0, the slide's 'nz', which is really n.y"},
        {Mistake::CullSign, "cull-sign", "cull if n.z < 0: the faces turned to the viewer go"},
        {Mistake::NoCull, "no-cull", "no cull at all: the z-buffer alone hides the far side"},
        {Mistake::LightNotRotated, "light-not-rotated",
         "rotate the polygons, not the light: the light stays where the file put it"},
        {Mistake::LightTranslated, "light-translated",
         "d = normalise(R d + t): the light moved by the fit's translation as if a point"},
        {Mistake::LightNotNormalised, "light-not-normalised",
         "cos = n^ . d with d as long as the file wrote it, not d / |d|"},
        {Mistake::NormalNotNormalised, "normal-not-normalised",
         "cos = n . d^ with n = a x b as the cross product gave it, not n / |n|"},
        {Mistake::ClampBeforeReflectance, "clamp-before-reflectance",
         "O = min(1, a + I cos) x R: the light clamped before the reflectance, not the colour"},
        {Mistake::DepthReversed, "depth-reversed",
         "if (z > depth[x][y]) with depth starting at -inf: the farthest surface kept"},
        {Mistake::DepthStartsAtZero, "depth-starts-at-zero",
         "depth[x][y] = 0 to start, not +inf: only what is nearer than z = 0 is drawn"},
        {Mistake::LastRowDrawn, "last-row-drawn",
         "for (y = ymin; y <= ymax; y++): the row at ymax drawn too, whiskers at the bottom"},
        {Mistake::YUp, "y-up",
         "image[x][height - 1 - y]: rows counted from the bottom, the image upside down"},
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

std::string mistakesText(Mistakes set)
{
    std::string text;
    for (const MistakeInfo& info : mistakeTable())
        if (has(set, info.mistake))
            text += (text.empty() ? "" : ", ") + std::string(info.name);
    return text;
}

} // namespace pipestep
