// SPDX-License-Identifier: MIT
#include "cull.h"

namespace pipestep {

std::string statusName(PolygonStatus status)
{
    switch (status) {
    case PolygonStatus::Visible:
        return "visible";
    case PolygonStatus::Culled:
        return "culled";
    case PolygonStatus::Degenerate:
        return "degenerate";
    case PolygonStatus::Clipped:
        return "clipped";
    }
    return "?";
}

} // namespace pipestep
