// SPDX-License-Identifier: MIT
#pragma once

#include <string>

namespace pipestep {

// Why a file could not be read, where: printed as FILE:LINE: error: WHAT. Line 0 means the
// file as a whole (it is missing, unreadable, or not what it claims to be).
struct ReadError {
    std::string file;
    int line = 0;
    std::string what;

    std::string message() const { return file + ':' + std::to_string(line) + ": error: " + what; }
};

} // namespace pipestep
