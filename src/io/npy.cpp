// SPDX-License-Identifier: MIT
#include "npy.h"

#include <QtEndian>

#include <cstring>

namespace pipestep {

namespace {

QByteArray npy(const char* descr, const void* values, size_t itemSize, int rows, int columns)
{
    // The header is a Python dict literal, padded with spaces so the data starts on a
    // 64-byte boundary, and ends with a newline.
    QByteArray header = QByteArray("{'descr': '") + descr +
                        "', 'fortran_order': False, 'shape': (" + QByteArray::number(rows) + ", " +
                        QByteArray::number(columns) + "), }";
    const int preamble = 10; // magic (6), version (2), header length (2)
    const int padded = (preamble + header.size() + 1 + 63) / 64 * 64;
    header += QByteArray(padded - preamble - header.size() - 1, ' ');
    header += '\n';

    QByteArray bytes("\x93NUMPY\x01\x00", 8);
    const quint16 length = qToLittleEndian(static_cast<quint16>(header.size()));
    bytes.append(reinterpret_cast<const char*>(&length), 2);
    bytes += header;
    const size_t dataSize = itemSize * static_cast<size_t>(rows) * static_cast<size_t>(columns);
    static_assert(Q_BYTE_ORDER == Q_LITTLE_ENDIAN, "the arrays are written as they lie in memory");
    bytes.append(static_cast<const char*>(values), static_cast<qsizetype>(dataSize));
    return bytes;
}

} // namespace

QByteArray npyFloat32(const float* values, int rows, int columns)
{
    return npy("<f4", values, sizeof(float), rows, columns);
}

QByteArray npyInt32(const int32_t* values, int rows, int columns)
{
    return npy("<i4", values, sizeof(int32_t), rows, columns);
}

} // namespace pipestep
