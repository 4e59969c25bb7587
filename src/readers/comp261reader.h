// SPDX-License-Identifier: MIT
#pragma once

#include "loadcontrol.h"
#include "readerror.h"
#include "scene.h"

#include <string>
#include <string_view>

namespace pipestep {

// The COMP261 "3D Renderer" scene formats, told apart by their first line:
//  A: "x y z" (the light), then one polygon a line: x1 y1 z1 x2 y2 z2 x3 y3 z3 r g b.
//  B: "N" (the polygon count), N lines r,g,b,x1,y1,z1,...; the last line the light x,y,z.
// Polygons of more than three vertices (3 numbers more per vertex) are read too. Read a line at
// a time: the first problem is said as soon as its line is read. On failure `scene` is left as
// it was.
bool readComp261(std::string_view bytes, const std::string& file, Scene& scene, ReadError& error,
                 LoadControl* control = nullptr);

// Whether the text looks like a COMP261 file rather than another format.
bool looksLikeComp261(std::string_view bytes);

} // namespace pipestep
