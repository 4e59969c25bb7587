// SPDX-License-Identifier: MIT
#pragma once

#include <QString>

namespace pipestep {

// Why a file could not be read, where: printed as FILE:LINE: error: WHAT. Line 0 means the
// file as a whole (it is missing, unreadable, or not what it claims to be).
struct LoadError {
    QString file;
    int line = 0;
    QString what;

    QString message() const;
};

} // namespace pipestep
