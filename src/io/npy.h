// SPDX-License-Identifier: MIT
#pragma once

#include <QByteArray>

#include <cstdint>

namespace pipestep {

// NumPy .npy version 1.0: a little-endian array of shape (rows, columns), row-major, so
// numpy.load gives a[y][x].
QByteArray npyFloat32(const float* values, int rows, int columns);
QByteArray npyInt32(const int32_t* values, int rows, int columns);

} // namespace pipestep
