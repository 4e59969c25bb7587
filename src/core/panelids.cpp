// SPDX-License-Identifier: MIT
#include "panelids.h"

#include <algorithm>

namespace pipestep {

const std::vector<std::string>& panelIds()
{
    static const std::vector<std::string> ids = {"pipeline", "viewport",  "matrix", "polygons",
                                                 "shading",  "edge-list", "pixel",  "scene"};
    return ids;
}

bool isPanelId(std::string_view id)
{
    const std::vector<std::string>& ids = panelIds();
    return std::find(ids.begin(), ids.end(), id) != ids.end();
}

} // namespace pipestep
