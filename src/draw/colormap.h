// SPDX-License-Identifier: MIT
#pragma once

#include <QColor>
#include <QString>

#include <optional>

namespace pipestep {

// Colormaps for the depth heatmap. Viridis and cividis read correctly with colour-blindness
// and when printed in grey; plain grey is for photocopied worksheets.
enum class Colormap { Viridis, Cividis, Grey };

QString colormapName(Colormap colormap); // "viridis", "cividis", "grey"
std::optional<Colormap> colormapFromName(const QString& name);

// The colour at t in [0, 1], low to high.
QRgb colormapColour(Colormap colormap, float t);

} // namespace pipestep
