// SPDX-License-Identifier: MIT
#include "loaderror.h"

namespace pipestep {

QString LoadError::message() const
{
    return QStringLiteral("%1:%2: error: %3").arg(file).arg(line).arg(what);
}

} // namespace pipestep
