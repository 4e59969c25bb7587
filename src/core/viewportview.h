// SPDX-License-Identifier: MIT
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace pipestep {

// The viewport's views: the image, the depth heatmap, the scene's wireframe, the three side by
// side, and (in the window, while an image of a student's renderer is open) the difference.
enum class ViewportView { Image, Depth, Scene, All, Difference };

struct ViewportViewInfo {
    ViewportView view;
    const char* name;  // as lessons, animations and the saved layout write it: "depth"
    const char* title; // as the viewport's list and the View menu show it
    bool everywhere;   // lessons and animations may ask for it (not the window's difference)
};
// In ViewportView's order, its index the view's.
const std::vector<ViewportViewInfo>& viewportViews();
const ViewportViewInfo& viewportViewInfo(ViewportView view);
// A view by name, of those lessons and animations may name; none for another name.
std::optional<ViewportView> viewportViewNamed(std::string_view name);
// "image, depth, scene or all", for a message.
std::string viewportViewNames();

} // namespace pipestep
