// SPDX-License-Identifier: MIT
#pragma once

#include "studentfiles.h"
#include "trace.h"

#include <QString>

#include <cstdint>
#include <vector>

namespace pipestep {

// One stage of a student's numbers against the lecture's run: how many of its values were
// compared, how many differ, and the first that does, in the lecture's words.
struct StageFinding {
    QString stage; // "normal", "cull", "cosine", "colour", "edges", "depth"
    QString units; // what `checked` counts: "polygons", "rows", "pixels"
    int64_t checked = 0, differing = 0;
    // The first value that differs (in their file's order):
    QString where; // "polygons.csv:14", "depth.npy pixel (3, 7)"
    int polygon = -1;
    QString value;   // the column: "status", "nz", "xL", "r", "z"
    QString theirs;  // as they wrote it
    QString ours;    // the lecture's
    QString words;   // what differs, a sentence
    QString formula; // how the lecture works it out, with this polygon's numbers
};

// Each stage their files hold, in the pipeline's order: the normal, the cull, the cosine and
// the colour (polygons.csv), the edge lists (edges.csv), the z-buffer (depth.npy). A value
// they left empty is not compared.
struct StageReport {
    std::vector<StageFinding> stages;
    // The first stage where their numbers leave the lecture's, or null.
    const StageFinding* first() const;
};
StageReport compareStages(const Trace& lecture, const StudentFiles& theirs);

// "stage cull: 324 polygons compared, 141 differ" and, for the first that differs, what and
// where.
QString stageLine(const StageFinding& stage);
// "first_stage=cull polygon=0 value=status yours=visible lecture=culled", or
// "first_stage=none".
QString firstStageLine(const StageReport& report);

} // namespace pipestep
