// SPDX-License-Identifier: MIT
#pragma once

#include "diagnosis.h"
#include "imagecomparison.h"

#include <QByteArray>
#include <QString>

#include <optional>
#include <vector>

namespace pipestep {

// diff's diff.csv (a row per polygon) and summary.json (the counts, the fit and convention
// assumed, the diagnosis).
QByteArray comparisonCsv(const ImageComparison& comparison);
QByteArray comparisonSummary(const QString& reference, const QString& image,
                             const ImageComparison& comparison,
                             const std::optional<FitEstimate>& fit,
                             const std::vector<Candidate>* diagnosis,
                             std::optional<Convention> conventionAssumed = std::nullopt);
} // namespace pipestep
