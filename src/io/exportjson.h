// SPDX-License-Identifier: MIT
#pragma once

#include "answerguard.h"
#include "depthheatmap.h"
#include "step.h"
#include "trace.h"

#include <QByteArray>
#include <QJsonArray>
#include <QStringList>

#include <glm/mat4x4.hpp>

#include <optional>

namespace pipestep {

// A matrix as people read it: 4 rows of 4, translation in the last column.
QJsonArray matrixRows(const glm::dmat4& m);

// A number for a JSON file: Qt writes a double as the shortest text that reads back the same.
double jsonNumber(double value);
// A float (a depth) as the shortest decimal that reads back as the same float: 5.1, not
// 5.099999904632568.
double jsonNumber(float value);

// matrix.json: each operation with its 4x4, the view and fit 4x4s, and "combined", as known at
// `step`: the operations' and the view's from Transform on, F and M from Fit on (null before).
QByteArray matrixJson(const Trace& trace, int64_t step);

// Where in the run a snapshot was taken.
struct SnapshotStep {
    int64_t index = 0;
    Step step;
    std::optional<int> untilPolygon; // when asked for as --until-polygon K
};

// What a snapshot taken while a lesson's question is open leaves out: the guard's values, and
// the files it kept back.
struct ManifestWithheld {
    const AnswerGuard* guard = nullptr; // none: nothing is withheld
    QStringList files;
};

// manifest.json: every effective setting, the counts per status, the step and the files; with
// a guard, "withheld" says what is left out and for which questions, and that the snapshot does
// not make the run again.
QByteArray manifestJson(const Trace& trace, const SnapshotStep& at, const DepthRange& range,
                        const QString& colormap, const QStringList& files,
                        const ManifestWithheld& withheld = {});

} // namespace pipestep
