// SPDX-License-Identifier: MIT
#pragma once

#include "loadcontrol.h"
#include "readerror.h"
#include "scene.h"
#include "textlines.h"

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>

namespace pipestep {

// Limits that keep a wrong file from taking the machine down with it.
constexpr int64_t maxSceneFileBytes = int64_t(1) << 30;
constexpr size_t maxLineLength = 1 << 20;
constexpr size_t maxScenePolygons = 10'000'000;
constexpr size_t maxSceneVertices = 3 * maxScenePolygons;
constexpr int64_t maxMaterialFileBytes = 64 << 20;

// A file an OBJ names beside it (its mtllib), as the caller found it: the path it is known by
// in messages and its bytes; nothing, with `why`, when it cannot be had.
struct NamedFile {
    std::string path;
    std::string bytes;
};
using MaterialSource =
    std::function<std::optional<NamedFile>(const std::string& name, std::string& why)>;

// Reads a scene of any supported format from its bytes: COMP261 A or B, or Wavefront OBJ, told
// apart by `obj` (the file is named .obj) or else by the text. `file` names it in messages. On
// failure `scene` is left as it was and `error` says where and why; what the reader noticed
// but read anyway (a material file missing) is in the scene's readWarnings.
// With a control, another thread can follow it and cancel it ("cancelled", line 0).
bool readSceneText(std::string_view bytes, const std::string& file, bool obj,
                   const MaterialSource& materials, Scene& scene, ReadError& error,
                   LoadControl* control = nullptr);

// What every reader checks of each line, in order, so that the first problem in the file is
// the one said: a NUL byte means binary data, and one enormous line means the file is not what
// it claims to be.
bool lineIsText(const TextLine& line, std::string_view all, const std::string& file,
                ReadError& error);

} // namespace pipestep
