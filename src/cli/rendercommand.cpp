// SPDX-License-Identifier: MIT
#include "commands.h"
#include "pipeline.h"
#include "runlimits.h"
#include "sceneloader.h"
#include "settingsoptions.h"
#include "snapshot.h"

#include <QCommandLineParser>
#include <QDir>
#include <QFileInfo>

#include <cstdio>

namespace pipestep {

int renderCommand(const QStringList& arguments)
{
    QCommandLineParser parser;
    parser.setApplicationDescription(
        "Runs the pipeline on SCENE and writes a snapshot of the final image, or of the state "
        "after --until-polygon K, to DIR: manifest.json, matrix.json, vertices.csv, "
        "polygons.csv, edges.csv (every row of the edge lists drawn so far, in the convention in "
        "force), depth.npy, owner.npy, image.png and zbuffer.png.");
    parser.addPositionalArgument("SCENE", "A COMP261 scene (format A or B) or an OBJ file.");
    parser.addOption({"out", "The folder to write the snapshot to (created if missing).", "DIR"});
    parser.addOption(
        {"until-polygon", "Export the state after polygons 0..K-1 (file order) are drawn.", "K"});
    SettingsOptions::addColormap(parser);
    SettingsOptions::addTraceLimit(parser);
    SettingsOptions options;
    options.addTo(parser);
    if (const int done = parseCommandLine(parser, "render", arguments); done >= 0)
        return done;

    const QStringList scenes = parser.positionalArguments();
    if (scenes.size() != 1)
        return fail("render", "give exactly one SCENE file (see pipestep-cli render --help)");
    if (!parser.isSet("out"))
        return fail("render", "--out DIR is required: the folder the snapshot goes to");
    Settings settings;
    QString error;
    if (!options.read(parser, settings, error))
        return fail("render", error);
    SnapshotOptions snapshot;
    RunLimits limits;
    if (!SettingsOptions::readColormap(parser, snapshot.colormap, error) ||
        !SettingsOptions::readTraceLimit(parser, limits, error))
        return fail("render", error);
    keepRoomForPictures(limits, static_cast<uint64_t>(settings.width) * settings.height);

    auto scene = std::make_shared<Scene>();
    LoadError loadError;
    if (!loadScene(scenes[0], *scene, loadError)) {
        std::fprintf(stderr, "%s\n", qPrintable(loadError.message()));
        return BadInput;
    }
    int untilPolygon = -1;
    if (parser.isSet("until-polygon")) {
        bool ok = false;
        untilPolygon = parser.value("until-polygon").toInt(&ok);
        const int count = static_cast<int>(scene->polygons.size());
        if (!ok || untilPolygon < 0 || untilPolygon > count)
            return fail("render", QStringLiteral("--until-polygon must be 0 to %1 (the scene has "
                                                 "%1 polygons), got '%2'")
                                      .arg(count)
                                      .arg(parser.value("until-polygon")));
        snapshot.untilPolygon = untilPolygon;
    }

    RunOutcome outcome;
    const std::shared_ptr<const Trace> trace = run(scene, settings, outcome, nullptr, limits);
    if (!trace)
        return fail("render", QStringLiteral("%1: %2").arg(
                                  scenes[0], QString::fromStdString(outcome.refusal)));
    Cursor cursor(trace);
    cursor.seek(untilPolygon >= 0 ? Cursor::indexAfterPolygons(cursor.trace(), untilPolygon)
                                  : cursor.stepCount() - 1);
    const std::vector<ExportFile> files = snapshotFiles(cursor, snapshot);
    const QString folder = parser.value("out");
    QStringList inputs{scenes[0]};
    if (parser.isSet("settings"))
        inputs << parser.value("settings");
    if (!writeExportFiles(folder, files, error, OutputSet::Snapshot, inputs))
        return fail("render", error, IoFailure);

    QStringList names;
    for (const ExportFile& f : files)
        names << f.name;
    std::printf("snapshot written to %s: %s\n", qPrintable(QDir(folder).absolutePath()),
                qPrintable(names.join(' ')));
    return Success;
}

} // namespace pipestep
