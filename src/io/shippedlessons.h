// SPDX-License-Identifier: MIT
#pragma once

#include <QString>
#include <QStringList>

namespace pipestep {

// Where the lessons that come with PipeStep are, found from where the program is, never from
// where it was built: PIPESTEP_LESSONS if set; else ../share/pipestep/lessons beside the
// program (installed under any prefix, and in the build folder, where CMake links it to the
// source tree's lessons/); else pipestep/lessons in the system's data folders
// (XDG_DATA_DIRS: /usr/local/share, /usr/share). Empty when there are none.
QString shippedLessonsFolder();

// Their folders in order ("01-homogeneous-coordinates", ...), each with its lesson.json.
QStringList shippedLessons();

// A lesson as the user names it: a folder, its lesson.json, or the folder name of a shipped
// one ("05-hidden-polygons"); `given` itself when it is none of them, for the reader to say why.
QString findLesson(const QString& given);

// Why `given` names no lesson when it is neither a path that exists nor a shipped lesson's
// name, with the names there are; empty when it names one or is a path (the reader says more).
QString lessonNotFound(const QString& given);

} // namespace pipestep
