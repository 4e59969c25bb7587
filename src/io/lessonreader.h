// SPDX-License-Identifier: MIT
#pragma once

#include "lesson.h"
#include "loaderror.h"

#include <QString>

namespace pipestep {

// Reads a lesson: `path` is its folder or the lesson.json in it. Checks the file's shape
// (readers' lessonreader.h) and that the scene is a file of the lesson's own folder, links
// followed; what needs a run is checked by loadLesson. On failure `lesson` is left as it was.
bool readLesson(const QString& path, Lesson& lesson, LoadError& error);

// The lesson.json of a folder, or the path itself when it names a file.
QString lessonFile(const QString& path);

// Whether a path names a lesson rather than a scene.
bool isLessonPath(const QString& path);

} // namespace pipestep
