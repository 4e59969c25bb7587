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
