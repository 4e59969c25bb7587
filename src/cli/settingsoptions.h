// SPDX-License-Identifier: MIT
#pragma once

#include "colormap.h"
#include "pipeline.h"
#include "settings.h"

#include <QCommandLineParser>
#include <QString>

#include <optional>

namespace pipestep {

// The render options shared by `render` and `bench`: they add themselves to a parser and read
// it back into Settings, saying what is wrong when they cannot.
class SettingsOptions {
public:
    void addTo(QCommandLineParser& parser);
    bool read(const QCommandLineParser& parser, Settings& settings, QString& error) const;
    static bool readSize(const QString& text, int& width, int& height, QString& error);
    // --colormap, shared by the commands that draw a heatmap.
    static void addColormap(QCommandLineParser& parser);
    static bool readColormap(const QCommandLineParser& parser, Colormap& colormap, QString& error);
    // --trace-limit, shared by the commands that run the pipeline traced.
    // --mistake NAME, repeatable, into a set (left as it is when not given).
    static bool readMistakes(const QCommandLineParser& parser, Mistakes& mistakes, QString& error);
    static QString mistakeNames(); // "rounded-spans, truncated-spans, ..."
    static void addTraceLimit(QCommandLineParser& parser);
    static bool readTraceLimit(const QCommandLineParser& parser, RunLimits& limits, QString& error);
};

} // namespace pipestep
