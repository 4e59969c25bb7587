#pragma once

#include "loaderror.h"
#include "scene.h"

#include <QString>

namespace pipestep {

// Reads a scene file of any supported format: COMP261 A or B, or Wavefront OBJ, told apart by
// the extension .obj or else by the text. On failure `scene` is left as it was and `error`
// says where and why.
bool loadScene(const QString& path, Scene& scene, LoadError& error);

// Limits that keep a wrong file from taking the machine down with it.
constexpr qint64 maxSceneFileBytes = qint64(1) << 30;
constexpr qsizetype maxLineLength = 1 << 20;

} // namespace pipestep
