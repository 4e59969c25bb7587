// SPDX-License-Identifier: MIT
#include "colormap.h"

#include "colormapdata.h"

#include <algorithm>
#include <cmath>

namespace pipestep {

QString colormapName(Colormap colormap)
{
    switch (colormap) {
    case Colormap::Viridis:
        return QStringLiteral("viridis");
    case Colormap::Cividis:
        return QStringLiteral("cividis");
    case Colormap::Grey:
        return QStringLiteral("grey");
    }
    return {};
}

std::optional<Colormap> colormapFromName(const QString& name)
{
    for (Colormap c : {Colormap::Viridis, Colormap::Cividis, Colormap::Grey})
        if (colormapName(c) == name)
            return c;
    return std::nullopt;
}

QRgb colormapColour(Colormap colormap, float t)
{
    const float clamped = t < 0.0f ? 0.0f : (t > 1.0f ? 1.0f : t);
    const int i = static_cast<int>(clamped * 255.0f + 0.5f); // round(255 t), for every pixel
    switch (colormap) {
    case Colormap::Viridis:
        return qRgb(viridisTable[i][0], viridisTable[i][1], viridisTable[i][2]);
    case Colormap::Cividis:
        return qRgb(cividisTable[i][0], cividisTable[i][1], cividisTable[i][2]);
    case Colormap::Grey:
        return qRgb(i, i, i);
    }
    return qRgb(0, 0, 0);
}

} // namespace pipestep
