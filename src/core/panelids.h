// SPDX-License-Identifier: MIT
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace pipestep {

// The window's panels as lessons name them ("panel": "shading"), as the answer covers and the
// exports name them (panel-shading.png): the one list, in the order a message lists them.
const std::vector<std::string>& panelIds();
bool isPanelId(std::string_view id);

} // namespace pipestep
