// SPDX-License-Identifier: MIT
#include "scenereader.h"

#include "comp261reader.h"
#include "objreader.h"

#include <algorithm>
#include <cstring>

namespace pipestep {

namespace {

// Nothing but white space, found without copying a file of many megabytes.
bool isBlankText(std::string_view bytes)
{
    return std::all_of(bytes.begin(), bytes.end(),
                       [](char c) { return isBlank(c) || c == '\r' || c == '\n'; });
}

} // namespace

bool lineIsText(const TextLine& line, std::string_view all, const std::string& file,
                ReadError& error)
{
    const size_t nul = line.text.find('\0');
    if (nul != std::string_view::npos) {
        error = {file, line.number,
                 "binary data (a NUL byte at offset " +
                     std::to_string(line.text.data() + nul - all.data()) +
                     "), not a text scene file"};
        return false;
    }
    if (line.text.size() > maxLineLength) {
        error = {file, line.number,
                 "the line is " + std::to_string(line.text.size()) +
                     " characters long, more than a scene file line can be (" +
                     std::to_string(maxLineLength) + ")"};
        return false;
    }
    return true;
}

bool readSceneText(std::string_view bytes, const std::string& file, bool obj,
                   const MaterialSource& materials, Scene& scene, ReadError& error,
                   LoadControl* control)
{
    // Editors on some systems start a UTF-8 file with a byte order mark: not part of the text.
    if (bytes.substr(0, 3) == "\xEF\xBB\xBF")
        bytes.remove_prefix(3);
    if (isBlankText(bytes)) {
        error = {file, 1, "the file is empty"};
        return false;
    }
    // A NUL byte anywhere: binary data, said before anything a reader would make of it.
    if (const void* nul = std::memchr(bytes.data(), '\0', bytes.size())) {
        const size_t at = static_cast<size_t>(static_cast<const char*>(nul) - bytes.data());
        bool found = false;
        forEachLine(bytes, [&](const TextLine& line) {
            if (line.text.data() + line.text.size() < bytes.data() + at)
                return true;
            found = !lineIsText(line, bytes, file, error);
            return false;
        });
        if (found)
            return false;
    }
    return obj || (!looksLikeComp261(bytes) && looksLikeObj(bytes))
               ? readObj(bytes, file, materials, scene, error, control)
               : readComp261(bytes, file, scene, error, control);
}

} // namespace pipestep
