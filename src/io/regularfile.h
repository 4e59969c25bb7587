// SPDX-License-Identifier: MIT
#pragma once

#include "loadcontrol.h"

#include <QByteArray>
#include <QString>

namespace pipestep {

// Reads a whole file, if it is a regular file (not a folder, device, pipe or socket: /dev/zero
// never ends, a pipe may never open) of at most `maxBytes`, counted as it is read, so a file
// that grows or lies about its size cannot take the memory. `error` says why not, after the
// file's name: "is a folder, not a file", "cannot open the file: Permission denied".
// With a control, its progress runs from 0 to `upTo` per mille as the file is read, and a
// cancel stops it ("cancelled").
bool readRegularFile(const QString& path, qint64 maxBytes, QByteArray& bytes, QString& error,
                     LoadControl* control = nullptr, int upTo = 0);

// The system's reason for the last failed call (errno), as it says it: "No space left on
// device".
QString systemReason(int error);

} // namespace pipestep
