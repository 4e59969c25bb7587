// SPDX-License-Identifier: MIT
#pragma once

#include "colormap.h"
#include "lessonrun.h"

#include <QString>
#include <QStringList>

namespace pipestep {

struct LessonHandoutOptions {
    Colormap colormap = Colormap::Viridis;
    bool pdf = true;     // handout.pdf besides handout.html
    bool answers = true; // the answers worked out at the end; without them, a worksheet
    // The steps whose answers may be given (one a step; empty: all). The window's handout gives
    // only those answered there: the others' answers, and what would tell them (a step folder's
    // files, a picture's labels, the animations), are left out as on a worksheet.
    std::vector<bool> answered;
};

// What writing a handout did besides writing it.
struct LessonHandoutReport {
    QStringList written;   // handout.html, handout.pdf
    int stepFolders = 0;   // step-01, step-02, ...
    QStringList removed;   // what an earlier, longer run had left there
    QStringList keptStale; // step folders of an earlier run that hold other files
};

// A snapshot of every step of the lesson (the files of `render`, one folder a step) and the
// handout, into `folder` (made if missing). Everything is made in memory first, and each file
// is written whole or not at all; what an earlier run of a longer lesson (or one with a PDF)
// left in the folder goes once the new files are in place, except files it did not write.
bool writeLessonHandout(const LessonRun& run, const QString& folder,
                        const LessonHandoutOptions& options, LessonHandoutReport& report,
                        QString& error);

} // namespace pipestep
