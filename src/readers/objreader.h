// SPDX-License-Identifier: MIT
#pragma once

#include "loadcontrol.h"
#include "readerror.h"
#include "scene.h"
#include "scenereader.h"

#include <string>
#include <string_view>

namespace pipestep {

// Wavefront OBJ: its vertices (v) and faces (f), each face checked as a COMP261 polygon is
// (convex, turning once round) and drawn as triangles in file order: a quad split along its
// shorter diagonal, a larger face as a fan from its first corner. Kd of the materials its
// mtllib files give (newmtl, usemtl) is the reflectance; a face without one is grey 200, and a
// material file that cannot be had is a warning in the scene's readWarnings, which says so.
// OBJ is y-up with z towards the viewer: vertices turn 180 degrees about x.
bool readObj(std::string_view bytes, const std::string& file, const MaterialSource& materials,
             Scene& scene, ReadError& error, LoadControl* control = nullptr);

// Whether the first statement of the text is one of OBJ's.
bool looksLikeObj(std::string_view bytes);

} // namespace pipestep
