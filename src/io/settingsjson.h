// SPDX-License-Identifier: MIT
#pragma once

#include "settings.h"

#include <QJsonObject>
#include <QString>

#include <optional>

namespace pipestep {

// The one JSON form of Settings, written by manifest.json and read by lesson files and
// `pipestep-cli render --settings`:
//   {"size": [W, H], "operations": [{"operation": "translate", "x": .., "y": .., "z": ..},
//                                   {"operation": "rotate-y", "degrees": ..}],
//    "view": {"rotate_x_degrees": .., "rotate_y_degrees": ..},
//    "lights": [{"direction": [x, y, z], "intensity": [r, g, b]}],
//    "ambient": [r, g, b], "fit": true, "shading": "flat"}
// "lights" is there only when the settings replace the scene's lights.
QJsonObject settingsJson(const Settings& settings);

// Reads that form over `settings`: each field given replaces the value, the others stay (a
// lesson step changes only what it names). The result is checked against core's limits; what
// is wrong names the field ("size", "operations[2]", "lights[1]") and leaves `settings` as it
// was.
std::optional<SettingsProblem> readSettingsJson(const QJsonObject& object, Settings& settings);

// A settings file: a snapshot's manifest.json (its "settings") or a settings object of its
// own. `error` says "FILE: what is wrong" when it cannot be read.
bool readSettingsFile(const QString& path, Settings& settings, QString& error);

} // namespace pipestep
