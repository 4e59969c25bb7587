// SPDX-License-Identifier: MIT
#pragma once

#include <QAbstractItemModel>
#include <QImage>
#include <QString>

namespace pipestep {

// A panel for a slide or a worksheet: drawn from what it shows (its worked example, its table's
// rows), on white, as a clean document: no window chrome, no scroll bar, no cover, whether or
// not its tab is in front.

// A table of a model's rows: a heading, the header, the rows [first, first + count), and a line
// saying how many more there are (all of them are in the CSV files).
QString tableHtml(const QString& heading, const QAbstractItemModel& model, int first, int count);

// HTML drawn as an image at most `width` pixels wide (no wider than it needs), as tall as it is.
QImage documentImage(const QString& html, int width = 900);

} // namespace pipestep
