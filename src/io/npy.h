// SPDX-License-Identifier: MIT
#pragma once

#include "writepieces.h"

#include <QByteArray>

#include <cstdint>

namespace pipestep {

// NumPy .npy version 1.0: a little-endian array of shape (rows, columns), row-major, so
// numpy.load gives a[y][x]. Written from where the values lie, which must outlive the writing.
WritePieces npyFloat32(const float* values, int rows, int columns);
WritePieces npyInt32(const int32_t* values, int rows, int columns);

} // namespace pipestep
