// SPDX-License-Identifier: MIT
#pragma once

#include "loadcontrol.h"
#include "loaderror.h"
#include "scene.h"
#include "scenereader.h"

#include <QString>

namespace pipestep {

// Reads a scene file of any supported format (scenereader.h): COMP261 A or B, or Wavefront
// OBJ, told apart by the extension .obj or else by the text; an OBJ's material files are read
// from beside it. Only regular files are read, each within its size limit. On failure `scene`
// is left as it was and `error` says where and why.
// With a control, another thread can follow it and cancel it ("cancelled", line 0).
bool loadScene(const QString& path, Scene& scene, LoadError& error, LoadControl* control = nullptr);

} // namespace pipestep
