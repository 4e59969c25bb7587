// SPDX-License-Identifier: MIT
#include "npy.h"

#include <QtEndian>

#include <algorithm>
#include <cstring>

namespace pipestep {

namespace {

QByteArray npyHeader(const char* descr, int rows, int columns)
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
    return bytes;
}

// The array as it lies in memory, a few megabytes at a time, after its header: never a copy of
// the whole (a 8192 x 8192 window's is 256 MB).
WritePieces npyPieces(const char* descr, const void* values, size_t itemSize, int rows, int columns)
{
    static_assert(Q_BYTE_ORDER == Q_LITTLE_ENDIAN, "the arrays are written as they lie in memory");
    const size_t dataSize = itemSize * static_cast<size_t>(rows) * static_cast<size_t>(columns);
    return [header = npyHeader(descr, rows, columns), values, dataSize](const WriteSink& sink) {
        if (!sink(header.constData(), static_cast<size_t>(header.size())))
            return false;
        const char* data = static_cast<const char*>(values);
        for (size_t done = 0; done < dataSize;) {
            const size_t piece = std::min<size_t>(dataSize - done, 4 << 20);
            if (!sink(data + done, piece))
                return false;
            done += piece;
        }
        return true;
    };
}

} // namespace

WritePieces npyFloat32(const float* values, int rows, int columns)
{
    return npyPieces("<f4", values, sizeof(float), rows, columns);
}

WritePieces npyInt32(const int32_t* values, int rows, int columns)
{
    return npyPieces("<i4", values, sizeof(int32_t), rows, columns);
}

} // namespace pipestep
