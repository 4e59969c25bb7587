// SPDX-License-Identifier: MIT
#pragma once

#include <QIcon>

namespace pipestep {

// PipeStep's icon (data/icons, drawn by tools/make-icons.py) in every size the window and
// the desktop ask for: the one the installed desktop entry names too.
QIcon applicationIcon();

} // namespace pipestep
