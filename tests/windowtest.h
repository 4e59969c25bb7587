// SPDX-License-Identifier: MIT
#pragma once

// What the window tests share: settings of their own, a window with the course scene open, and
// what a student can read on the screen.

#include "mainwindow.h"

#include <QList>
#include <QString>
#include <QTimer>

#include <utility>

namespace pipestep::windowtest {

// The scene most tests open: the repository's own, so every checkout tests the same thing.
QString courseScene();

QString n4(float v);

// What a student can read on the window: every visible text, tooltip and table cell (all rows:
// a table scrolls), the viewport's readout and its labels, each with where it is. Not the
// lesson's own words, which pose the questions, nor what is under a "Predict first" cover.
struct OnScreen {
    QString where;
    QString text;
};
QList<OnScreen> everythingOnScreen(MainWindow* window);

// The numbers a text writes, with the decimals each is written to.
QList<std::pair<double, int>> numbersIn(const QString& text);

// Whether a number written to `decimals` is `value`, for a value of at least `digits`
// significant digits (a round number like 1 or 50 is everywhere; 0.8742 is an answer).
bool writes(std::pair<double, int> number, double value, int digits);

// For initTestCase: the locale the run expects, and settings in `settingsPath` only. Returns
// what is wrong, or nothing.
QString prepareWindowTests(const QString& settingsPath);

// For init: a window of 1400 x 900, shown and active, with the course scene open; nullptr if
// any of that failed.
MainWindow* openWindow();

// Answers every folder dialog that comes up with `folder`, as a user would, from now until
// `timer` stops: a dialog blocks in a loop of its own, and may come up slowly.
void answerFolderDialogs(QTimer& timer, const QString& folder);

} // namespace pipestep::windowtest
