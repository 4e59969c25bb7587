// SPDX-License-Identifier: MIT
#pragma once

namespace pipestep {

// 256 entries of 8-bit RGB from low to high, see tools/make-colormaps.py.
extern const unsigned char viridisTable[256][3];
extern const unsigned char cividisTable[256][3];

} // namespace pipestep
