// SPDX-License-Identifier: MIT
#pragma once

#include "settings.h"

#include <QJsonObject>
#include <QString>

#include <optional>

namespace pipestep {

// The one JSON form of Settings (settingsreader.h reads it), written by manifest.json:
//   {"size": [W, H], "operations": [{"operation": "translate", "x": .., "y": .., "z": ..},
//                                   {"operation": "rotate-y", "degrees": ..}],
//    "view": {"rotate_x_degrees": .., "rotate_y_degrees": ..},
//    "lights": [{"direction": [x, y, z], "intensity": [r, g, b]}],
//    "ambient": [r, g, b], "fit": true, "shading": "flat"}
// "lights" is there only when the settings replace the scene's lights.
QJsonObject settingsJson(const Settings& settings);

// A settings file (settingsreader.h): a snapshot's manifest.json (its "settings") or a settings
// object of its own. `error` says "FILE:LINE: what is wrong" when it cannot be read.
bool readSettingsFile(const QString& path, Settings& settings, QString& error);

} // namespace pipestep
