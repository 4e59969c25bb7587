// SPDX-License-Identifier: MIT
#pragma once

#include "jsontree.h"
#include "readerror.h"
#include "settings.h"

#include <optional>
#include <string>
#include <string_view>

namespace pipestep {

// The one JSON form of Settings, as manifest.json writes it and lessons and
// `pipestep-cli render --settings` read it:
//   {"size": [W, H], "operations": [{"operation": "translate", "x": .., "y": .., "z": ..},
//                                   {"operation": "rotate-y", "degrees": ..}],
//    "view": {"rotate_x_degrees": .., "rotate_y_degrees": ..},
//    "lights": [{"direction": [x, y, z], "intensity": [r, g, b]}],
//    "ambient": [r, g, b], "fit": true, "shading": "flat", "specular": {...},
//    "convention": "comp261", "mistakes": [...]}
// Read over `settings`: each field given replaces the value, the others stay (a lesson step
// changes only what it names). The result is checked against core's limits; what is wrong
// names the field ("size", "operations[2]", "lights[1]") and its line, and leaves `settings`
// as it was.
std::optional<SettingsProblem> readSettingsJson(const JsonValue& object, Settings& settings);

// A settings file: a snapshot's manifest.json (its "settings") or a settings object of its
// own. `error` has the line and "field: what is wrong".
bool readSettingsText(std::string_view text, const std::string& file, Settings& settings,
                      ReadError& error);

} // namespace pipestep
