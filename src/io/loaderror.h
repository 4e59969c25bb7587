// SPDX-License-Identifier: MIT
#pragma once

#include "readerror.h"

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

// A reader's error as the Qt side keeps it.
inline LoadError loadErrorOf(const ReadError& error)
{
    return {QString::fromStdString(error.file), error.line, QString::fromStdString(error.what)};
}

} // namespace pipestep
