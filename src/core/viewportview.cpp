// SPDX-License-Identifier: MIT
#include "viewportview.h"

namespace pipestep {

const std::vector<ViewportViewInfo>& viewportViews()
{
    static const std::vector<ViewportViewInfo> views = {
        {ViewportView::Image, "image", "Image", true},
        {ViewportView::Depth, "depth", "Depth heatmap", true},
        {ViewportView::Scene, "scene", "Scene (wireframe)", true},
        {ViewportView::All, "all", "Side by side", true},
        {ViewportView::Difference, "difference", "Your image: the difference", false},
    };
    return views;
}

const ViewportViewInfo& viewportViewInfo(ViewportView view)
{
    return viewportViews()[static_cast<size_t>(view)];
}

std::optional<ViewportView> viewportViewNamed(std::string_view name)
{
    for (const ViewportViewInfo& info : viewportViews())
        if (info.everywhere && name == info.name)
            return info.view;
    return std::nullopt;
}

std::string viewportViewNames()
{
    std::vector<std::string> names;
    for (const ViewportViewInfo& info : viewportViews())
        if (info.everywhere)
            names.push_back(info.name);
    std::string text;
    for (size_t i = 0; i < names.size(); ++i)
        text += (i == 0 ? "" : i + 1 == names.size() ? " or " : ", ") + names[i];
    return text;
}

} // namespace pipestep
