// SPDX-License-Identifier: MIT
#include "commands.h"
#include "explanation.h"
#include "pipeline.h"
#include "sceneloader.h"
#include "settingsoptions.h"

#include <QCommandLineParser>

#include <algorithm>
#include <cstdio>

namespace pipestep {

namespace {

void print(const char* heading, const Explanation& explanation)
{
    std::printf("== %s ==\n%s\n", heading, explanationText(explanation).c_str());
}

// A whole number in [low, high].
bool readIndex(const QString& text, int low, int high, int& value)
{
    bool ok = false;
    value = text.toInt(&ok);
    return ok && value >= low && value <= high;
}

// What explain is asked to explain besides the stages: a polygon (and one of its rows), a
// pixel's depth test after some polygons. -1 where not asked.
struct ExplainWhat {
    int polygon = -1, row = -1, x = -1, y = -1, until = 0;
};

// --polygon, --row, --pixel and --until-polygon read against the scene and window; false, and
// why, when one is outside them.
bool readWhat(const QCommandLineParser& parser, int count, const Settings& settings,
              ExplainWhat& what, QString& error)
{
    what.until = count;
    if (parser.isSet("polygon") &&
        !readIndex(parser.value("polygon"), 0, count - 1, what.polygon)) {
        error = QStringLiteral("--polygon must be 0 to %1 (the scene has %2 polygons), got '%3'")
                    .arg(count - 1)
                    .arg(count)
                    .arg(parser.value("polygon"));
        return false;
    }
    if (parser.isSet("row") && what.polygon < 0) {
        error = "--row needs --polygon";
        return false;
    }
    if (parser.isSet("row") && !readIndex(parser.value("row"), 0, settings.height - 1, what.row)) {
        error = QStringLiteral("--row must be a scanline 0 to %1, got '%2'")
                    .arg(settings.height - 1)
                    .arg(parser.value("row"));
        return false;
    }
    if (parser.isSet("pixel")) {
        const QStringList parts = parser.value("pixel").split(',');
        if (parts.size() != 2 || !readIndex(parts[0], 0, settings.width - 1, what.x) ||
            !readIndex(parts[1], 0, settings.height - 1, what.y)) {
            error = QStringLiteral("--pixel must be X,Y inside the %1 x %2 window, got '%3'")
                        .arg(settings.width)
                        .arg(settings.height)
                        .arg(parser.value("pixel"));
            return false;
        }
    }
    if (parser.isSet("until-polygon") &&
        !readIndex(parser.value("until-polygon"), 0, count, what.until)) {
        error = QStringLiteral("--until-polygon must be 0 to %1, got '%2'")
                    .arg(count)
                    .arg(parser.value("until-polygon"));
        return false;
    }
    return true;
}

// A polygon through M, its normal and decision, and when visible its shading and edge list
// (the whole table, or one row of it worked out).
void printPolygon(const Cursor& cursor, int polygon, int row)
{
    const Trace& t = cursor.trace();
    for (int k = 0; k < t.polygonVertexCount(polygon); ++k)
        print("Vertex through M", vertexExplanation(t, polygon, k));
    print("Stage 3, the normal", normalExplanation(t, polygon));
    if (t.polygons[polygon].status != PolygonStatus::Visible)
        return;
    print(stageHeading(Stage::Shade).c_str(), shadingExplanation(t, polygon));
    const std::vector<EdgeRow> rows = cursor.edgeList(polygon);
    if (row < 0) {
        print(stageHeading(Stage::EdgeList).c_str(), edgeListExplanation(t, rows, -1));
        return;
    }
    const auto at =
        std::find_if(rows.begin(), rows.end(), [row](const EdgeRow& r) { return r.y == row; });
    if (at == rows.end())
        std::printf("== Stage 4b, scanline %d ==\nPolygon %d has no row at scanline %d: "
                    "its rows are %d to %d.\n\n",
                    row, polygon, row, rows.empty() ? 0 : rows.front().y,
                    rows.empty() ? -1 : rows.back().y);
    else
        print("Stage 4b and 4c, one scanline", rowExplanation(t, polygon, *at));
}

} // namespace

int explainCommand(const QStringList& arguments)
{
    QCommandLineParser parser;
    parser.setApplicationDescription(
        "Prints how the pipeline works SCENE out, step by step, with the numbers a student "
        "checks by hand: the scene, each matrix and the fit, the polygon counts. --polygon P adds "
        "that polygon's vertices through M, its normal and decision, its shading and each row of "
        "its edge list; --pixel X,Y the depth test at that pixel (and, for Gouraud and Phong "
        "shading, its colour worked out there).");
    parser.addPositionalArgument("SCENE", "A COMP261 scene (format A or B) or an OBJ file.");
    parser.addOption({"polygon", "Explain polygon P (from 0, in file order).", "P"});
    parser.addOption({"row", "With --polygon, only scanline Y of its edge list.", "Y"});
    parser.addOption({"pixel", "Explain the depth test at pixel X,Y of the image.", "X,Y"});
    parser.addOption(
        {"until-polygon", "The depth test as it stood after polygons 0..K-1 were drawn.", "K"});
    SettingsOptions::addTraceLimit(parser);
    SettingsOptions options;
    options.addTo(parser);
    if (const int done = parseCommandLine(parser, "explain", arguments); done >= 0)
        return done;

    const QStringList scenes = parser.positionalArguments();
    if (scenes.size() != 1)
        return fail("explain", "give exactly one SCENE file (see pipestep-cli explain --help)");
    Settings settings;
    RunLimits limits;
    QString error;
    if (!options.read(parser, settings, error) ||
        !SettingsOptions::readTraceLimit(parser, limits, error))
        return fail("explain", error);
    auto scene = std::make_shared<Scene>();
    LoadError loadError;
    if (!loadScene(scenes[0], *scene, loadError)) {
        std::fprintf(stderr, "%s\n", qPrintable(loadError.message()));
        return BadInput;
    }
    const int count = static_cast<int>(scene->polygons.size());
    ExplainWhat what;
    if (!readWhat(parser, count, settings, what, error))
        return fail("explain", error);

    RunOutcome outcome;
    const std::shared_ptr<const Trace> trace = run(scene, settings, outcome, nullptr, limits);
    if (!trace)
        return fail("explain", QStringLiteral("%1: %2").arg(
                                   scenes[0], QString::fromStdString(outcome.refusal)));
    Cursor cursor(trace);
    const Trace& t = cursor.trace();
    print("Input", inputExplanation(t));
    print(stageHeading(Stage::Transform).c_str(), transformExplanation(t));
    print(stageHeading(Stage::Fit).c_str(), fitExplanation(t));
    // Every polygon's decision only when asked for one; else the counts.
    print(stageHeading(Stage::Cull).c_str(), cullExplanation(t, 0));
    if (what.polygon >= 0)
        printPolygon(cursor, what.polygon, what.row);
    if (what.x >= 0) {
        cursor.seek(what.until < count ? Cursor::indexAfterPolygons(t, what.until)
                                       : cursor.stepCount() - 1);
        print("Stage 4c, the depth test",
              depthTestExplanation(t, cursor.buffers(), cursor.pixelHistory(what.x, what.y), what.x,
                                   what.y));
        const Explanation smooth = pixelShadingExplanation(t, cursor.buffers(), what.x, what.y);
        if (!smooth.blocks.empty())
            print("The pixel's colour", smooth);
    }
    return Success;
}

} // namespace pipestep
