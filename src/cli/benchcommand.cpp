// SPDX-License-Identifier: MIT
#include "commands.h"
#include "cursor.h"
#include "numbertext.h"
#include "pipeline.h"
#include "sceneloader.h"
#include "settingsoptions.h"

#include <QCommandLineParser>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <random>

namespace pipestep {

namespace {

using Clock = std::chrono::steady_clock;

double milliseconds(Clock::time_point start)
{
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

double median(std::vector<double> values)
{
    std::sort(values.begin(), values.end());
    const size_t n = values.size();
    return n % 2 ? values[n / 2] : (values[n / 2 - 1] + values[n / 2]) / 2;
}

// The slowest of 30 cursor moves to random steps, forwards and back, each until the z-buffer
// is ready, in milliseconds.
double slowestCursorMove(std::shared_ptr<const Trace> trace)
{
    Cursor cursor(std::move(trace));
    cursor.seek(cursor.stepCount() - 1);
    cursor.buffers();
    std::mt19937_64 random(1);
    double slowestSeek = 0;
    for (int i = 0; i < 30; ++i) {
        const auto start = Clock::now();
        cursor.seek(static_cast<int64_t>(random() % static_cast<uint64_t>(cursor.stepCount())));
        cursor.buffers();
        slowestSeek = std::max(slowestSeek, milliseconds(start));
    }

    return slowestSeek;
}

} // namespace

int benchCommand(const QStringList& arguments)
{
    QCommandLineParser parser;
    parser.setApplicationDescription(
        "Renders SCENE K times untraced and K times traced, in turns, the buffers allocated once "
        "and no "
        "file I/O in the timed part, then moves a cursor to random steps of the trace. Prints "
        "one line: polygons, size, frames, the median times, triangles and pixels per second, "
        "the slowest cursor move and the memory the trace holds.");
    parser.addPositionalArgument("SCENE", "A COMP261 scene (format A or B) or an OBJ file.");
    parser.addOption({"frames", "How many frames of each kind (default 10).", "K"});
    SettingsOptions options;
    options.addTo(parser);
    SettingsOptions::addTraceLimit(parser);
    if (const int done = parseCommandLine(parser, "bench", arguments); done >= 0)
        return done;
    if (parser.positionalArguments().size() != 1)
        return fail("bench", "give exactly one SCENE file (see pipestep-cli bench --help)");
    Settings settings;
    QString error;
    RunLimits limits;
    if (!options.read(parser, settings, error) ||
        !SettingsOptions::readTraceLimit(parser, limits, error))
        return fail("bench", error);
    int frames = 10;
    if (parser.isSet("frames")) {
        bool ok = false;
        frames = parser.value("frames").toInt(&ok);
        if (!ok || frames < 1 || frames > 10000)
            return fail("bench", QStringLiteral("--frames must be 1 to 10000, got '%1'")
                                     .arg(parser.value("frames")));
    }
    auto scene = std::make_shared<Scene>();
    LoadError loadError;
    if (!loadScene(parser.positionalArguments()[0], *scene, loadError)) {
        std::fprintf(stderr, "%s\n", qPrintable(loadError.message()));
        return BadInput;
    }

    // One warm-up of each, so the timed frames reuse buffers as an interactive session does.
    auto trace = std::make_shared<Trace>();
    const RunOutcome outcome = run(scene, settings, *trace, nullptr, limits);
    if (!outcome.done())
        return fail("bench", QStringLiteral("%1: %2").arg(parser.positionalArguments()[0],
                                                          QString::fromStdString(outcome.refusal)));
    Frame frame;
    render(*scene, settings, frame);
    std::vector<double> untraced, traced;
    // Untraced and traced frames take turns, so a machine that speeds up or slows down
    // meanwhile (other work, its clock) changes both alike.
    for (int i = 0; i < frames; ++i) {
        auto start = Clock::now();
        render(*scene, settings, frame);
        untraced.push_back(milliseconds(start));
        start = Clock::now();
        run(scene, settings, *trace, nullptr, limits);
        traced.push_back(milliseconds(start));
    }

    const double slowestSeek = slowestCursorMove(trace);

    const double ms = median(untraced), tracedMs = median(traced);
    const double pixels = static_cast<double>(settings.width) * settings.height;
    const std::string line = "polygons=" + std::to_string(scene->polygons.size()) +
                             " size=" + std::to_string(settings.width) + "x" +
                             std::to_string(settings.height) + " frames=" + std::to_string(frames) +
                             " median_ms=" + fixedText(ms, 3) +
                             " traced_median_ms=" + fixedText(tracedMs, 3) +
                             " mtri_s=" + fixedText(scene->polygons.size() / ms / 1000.0, 2) +
                             " mpix_s=" + fixedText(pixels / ms / 1000.0, 1) +
                             " seek_max_ms=" + fixedText(slowestSeek, 3) +
                             " writes=" + std::to_string(trace->log.size()) +
                             " trace_mb=" + fixedText(trace->bytes() / 1e6, 1);
    std::printf("%s\n", line.c_str());
    return Success;
}

} // namespace pipestep
