// SPDX-License-Identifier: MIT
#pragma once

#include "imagecomparison.h"
#include "mistakes.h"
#include "scene.h"
#include "settings.h"

#include <QImage>
#include <QString>

#include <cstdint>
#include <vector>

namespace pipestep {

// Diagnosis: the reference re-run with each mistake on purpose and each pair of them, ranked by
// how many of the differing pixels it draws as they did, less the pixels it makes wrong that
// the reference had right.
struct Candidate {
    Mistakes mistakes = 0;
    int64_t explained = 0;   // differing pixels it draws as they did
    int64_t broken = 0;      // pixels the reference had right that it draws otherwise
    int64_t differing = 0;   // the pixels that differ from the reference
    double explains() const; // explained / differing
};
std::vector<Candidate> diagnose(const Scene& scene, const Settings& settings,
                                const ImageComparison& comparison, const QImage& theirs);

// "best=cull-sign explains=99.7%", or why there is none.
QString diagnosisLine(const std::vector<Candidate>& diagnosis);

} // namespace pipestep
