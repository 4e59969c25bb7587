// SPDX-License-Identifier: MIT
#pragma once

#include "pathkind.h"
#include "writepieces.h"

#include <QString>

#include <vector>

namespace pipestep {

// Writes one file whole: beside its place first (".NAME.pipestep-new", locked against a second
// writer of the same file), then moved there in one step, so that the place holds the earlier
// file or the new one, never part of one. A link, a folder, a device, a pipe or a socket at the
// place is refused, never replaced nor followed, and so is one of the command's `inputs`. A stop
// signal removes what was staged. The folders on the way are made if missing.
bool writeWholeFile(const QString& path, const WritePieces& pieces, QString& error,
                    const std::vector<FileIdentity>& inputs = {});

} // namespace pipestep
