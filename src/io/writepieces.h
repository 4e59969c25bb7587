// SPDX-License-Identifier: MIT
#pragma once

#include <QByteArray>

#include <cstddef>
#include <functional>

namespace pipestep {

// Where a file's bytes go as it is written, a piece at a time; false when they could not be
// written (the caller stops).
using WriteSink = std::function<bool(const char* data, size_t size)>;
// What writes a file in pieces into a sink; false when the sink said no.
using WritePieces = std::function<bool(const WriteSink& sink)>;

// The pieces made into one array, for a file wanted whole (the clipboard, a test).
inline QByteArray collectPieces(const WritePieces& pieces)
{
    QByteArray bytes;
    pieces([&bytes](const char* data, size_t size) {
        bytes.append(data, static_cast<qsizetype>(size));
        return true;
    });
    return bytes;
}

// Writes the pieces to an open file descriptor, then to the disk; when it fails, `why` is the
// system's reason, or 0 when the pieces failed for a reason of their own.
bool writePiecesTo(int fd, const WritePieces& pieces, int& why);

} // namespace pipestep
