// SPDX-License-Identifier: MIT
#include "appicon.h"

namespace pipestep {

QIcon applicationIcon()
{
    QIcon icon;
    for (int size : {16, 24, 32, 48, 64, 128, 256})
        icon.addFile(QStringLiteral(":/icons/pipestep-%1.png").arg(size), QSize(size, size));
    return icon;
}

} // namespace pipestep
