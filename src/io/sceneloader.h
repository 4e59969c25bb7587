// SPDX-License-Identifier: MIT
#pragma once

#include "loadcontrol.h"
#include "loaderror.h"
#include "scene.h"

#include <QByteArray>
#include <QString>

namespace pipestep {

// Reads a scene file of any supported format: COMP261 A or B, or Wavefront OBJ, told apart by
// the extension .obj or else by the text. Only a regular file is read. On failure `scene` is
// left as it was and `error` says where and why.
// With a control, another thread can follow it and cancel it ("cancelled", line 0).
bool loadScene(const QString& path, Scene& scene, LoadError& error, LoadControl* control = nullptr);

// The same from the file's bytes; `path` names it in messages, says whether it is .obj and
// where an OBJ's material files are.
bool readSceneBytes(QByteArray bytes, const QString& path, Scene& scene, LoadError& error,
                    LoadControl* control = nullptr);

// Limits that keep a wrong file from taking the machine down with it.
constexpr qint64 maxSceneFileBytes = qint64(1) << 30;
constexpr qsizetype maxLineLength = 1 << 20;
constexpr size_t maxScenePolygons = 10'000'000;
constexpr size_t maxSceneVertices = 3 * maxScenePolygons;

} // namespace pipestep
