// SPDX-License-Identifier: MIT
#pragma once

#include "loadcontrol.h"
#include "loaderror.h"
#include "scene.h"

#include <QByteArray>
#include <QString>

namespace pipestep {

// Wavefront OBJ through tinyobjloader: faces triangulated, reflectance from the material's Kd
// (grey 200 when there is none), one light towards the viewer since OBJ files carry none.
// OBJ is y-up with z towards the viewer; PipeStep's screen is y-down with z away, so every
// vertex turns 180 degrees about x: (x, y, z) -> (x, -y, -z). A rotation keeps the winding,
// so faces that faced the camera still do. `bytes` is the file's text, already read.
bool readObj(const QByteArray& bytes, const QString& file, Scene& scene, LoadError& error,
             LoadControl* control = nullptr);

// Whether the text reads like an OBJ file (its first statement is an OBJ keyword).
bool looksLikeObj(const QByteArray& bytes);

} // namespace pipestep
