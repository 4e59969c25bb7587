// SPDX-License-Identifier: MIT
#pragma once

#include <QString>
#include <QStringList>

namespace pipestep {

// What a command writes into a folder. Each has a fixed set of names: the only ones it ever
// creates, replaces or deletes there, whatever a manifest in the folder says.
enum class OutputSet {
    Snapshot,         // render, the window's export: the snapshot's files, the panels, run-a/
    Comparison,       // diff: diff.png, diff.csv, summary.json
    Frames,           // animate --frames: frame-NNNN.png, frames.json
    LessonAnimations, // animate LESSON: step-NN.gif
    Handout,          // lesson: handout.html, handout.pdf, step-NN/ with a snapshot each
};

// Whether `path` ("image.png", "step-01/run-a/owner.npy") is a name of `set`.
bool isOutputName(OutputSet set, const QString& path);

// The set's name in a journal ("snapshot"), and back.
QString outputSetName(OutputSet set);
bool outputSetNamed(const QString& name, OutputSet& set);

// The files of a snapshot that every snapshot has (the window adds its panels' pictures).
const QStringList& snapshotFileNames();

// The folder a snapshot taken in compare mode holds run A's own in.
inline const QString runAFolder = QStringLiteral("run-a");

} // namespace pipestep
