// SPDX-License-Identifier: MIT
#pragma once

#include "imagecomparison.h"
#include "mistakes.h"
#include "scene.h"
#include "settings.h"

#include <QImage>
#include <QString>

#include <cstdint>
#include <memory>
#include <optional>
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

// A best is named only when it draws at least half of the differing pixels as theirs did:
// "most of the difference". Below that, re-running with it leaves more unexplained than it
// explains, and naming it would send a student after the wrong line.
constexpr double kNamedShare = 0.5;
bool namesABest(const std::vector<Candidate>& diagnosis);

// "best=cull-sign explains=99.7%", or "best=none" and why.
QString diagnosisLine(const std::vector<Candidate>& diagnosis);

// A student's image against the lecture's run, decided once, for the window and for `diff`
// alike: the settings given (the window's without the mistakes turned on), then their fit where
// their drawing covers another box in the same proportions and that fit puts their pixels where the
// lecture's are (never for pixels merely missing), then the other convention where it covers their
// pixels better (decided on which pixels are covered, not on exact colours), the pixel classes
// under what was taken, and, when asked, the mistakes ranked.
struct ImageDiagnosis {
    bool nothingDrawn = false; // one colour all over: nothing assumed, nothing ranked
    Settings lecture;          // the run compared against, with what was taken
    ReferenceImage reference;
    ImageComparison comparison;
    std::optional<FitEstimate> fitAssumed;
    int64_t differingBeforeFit = 0; // under the lecture's fit
    std::optional<Convention> conventionAssumed;
    // The pixels covered otherwise than theirs (holes and extra) under the convention the
    // settings give and under the other one.
    int64_t coverageOwn = 0, coverageOther = 0;
    bool ranks = false; // the mistakes were ranked
    std::vector<Candidate> ranked;
};
// False, with why in `error`, when the lecture's run is refused for these settings.
bool diagnoseImage(const std::shared_ptr<const Scene>& scene, const Settings& settings,
                   const QImage& theirs, bool rankMistakes, ImageDiagnosis& out, QString& error);

// What the diagnosis found, in sentences a student reads, each with the key `diff` prints it
// under ("fit", "convention", "coverage", "best", "polygons"): the same words in the window.
struct DiagnosisSentence {
    const char* key;
    QString text;
};
std::vector<DiagnosisSentence> diagnosisSentences(const ImageDiagnosis& diagnosis);
// "Compared under: the comp261 convention, their fit (scale 0.8)": what diff.png prints.
QString assumedText(const ImageDiagnosis& diagnosis);

} // namespace pipestep
