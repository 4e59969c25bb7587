#include "commands.h"
#include "folderupdate.h"
#include "pipeline.h"
#include "sceneloader.h"
#include "settingsjson.h"
#include "snapshot.h"
#include "snapshotdiff.h"

#include <QCommandLineParser>
#include <QDir>
#include <QFileInfo>

#include <cstdio>

namespace pipestep {

namespace {

// A side of the comparison: a snapshot folder, or a scene run to its end with the settings
// of a file (the defaults without one), its snapshot made in memory.
bool readSide(const QString& what, const QString& path, const QString& settingsFile,
              SnapshotTables& tables, QString& error)
{
    if (!QFileInfo::exists(path)) {
        error = QStringLiteral("%1 (%2): no such snapshot folder or scene file").arg(path, what);
        return false;
    }
    if (QFileInfo(path).isDir()) {
        if (!settingsFile.isEmpty()) {
            error = QStringLiteral("--%1-settings goes with a scene; %2 is a snapshot folder, "
                                   "whose settings are its own")
                        .arg(what.toLower(), path);
            return false;
        }
        return readSnapshotFolder(path, tables, error);
    }
    Settings settings;
    if (!settingsFile.isEmpty() && !readSettingsFile(settingsFile, settings, error))
        return false;
    auto scene = std::make_shared<Scene>();
    LoadError loadError;
    if (!loadScene(path, *scene, loadError)) {
        // "FILE:LINE: error: WHAT" without its own "error: ", after fail's.
        error = loadError.message().replace(": error: ", ": ");
        return false;
    }
    auto trace = std::make_shared<Trace>();
    const RunOutcome outcome = run(scene, settings, *trace);
    if (!outcome.done()) {
        error = QStringLiteral("%1: %2").arg(path, QString::fromStdString(outcome.refusal));
        return false;
    }
    Cursor cursor(trace);
    cursor.seek(cursor.stepCount() - 1);
    const std::vector<ExportFile> files = snapshotFiles(cursor, SnapshotOptions());
    return readSnapshotTables(
        path,
        [&files](const QString& name, QString&) -> std::optional<QByteArray> {
            for (const ExportFile& f : files)
                if (f.name == name)
                    return f.pieces ? collectPieces(f.pieces) : f.bytes;
            return std::nullopt;
        },
        tables, error);
}

} // namespace

int diffCommand(const QStringList& arguments)
{
    QCommandLineParser parser;
    parser.setApplicationDescription(
        "Compares two runs, A and B, and writes what differs to DIR: diff.png (the pixels that "
        "differ, coloured by kind, with a legend), diff.csv (polygon,field,a,b for every "
        "polygon's value that differs) and summary.json. A and B are snapshot folders written "
        "by render, or scene files run to the end with --a-settings / --b-settings. Exit 0 when "
        "they are identical, 3 when they differ, 2 on bad input.");
    parser.addPositionalArgument("A", "A snapshot folder, or a scene file.");
    parser.addPositionalArgument("B", "A snapshot folder, or a scene file.");
    parser.addOption({"out", "The folder to write the difference to (created if missing).", "DIR"});
    parser.addOption({"a-settings",
                      "The settings A's scene runs with: a manifest.json or a settings object "
                      "as lessons write it.",
                      "FILE"});
    parser.addOption({"b-settings", "The settings B's scene runs with.", "FILE"});
    if (const int done = parseCommandLine(parser, "diff", arguments); done >= 0)
        return done;
    const QStringList sides = parser.positionalArguments();
    if (sides.size() != 2)
        return fail("diff", "give two runs, A and B (see pipestep-cli diff --help)");
    if (!parser.isSet("out"))
        return fail("diff", "--out DIR is required: the folder the difference goes to");

    SnapshotTables a, b;
    QString error;
    if (!readSide("A", sides[0], parser.value("a-settings"), a, error) ||
        !readSide("B", sides[1], parser.value("b-settings"), b, error))
        return fail("diff", error);
    SnapshotDifference difference;
    if (const std::optional<QString> why = compareSnapshots(a, b, difference))
        return fail("diff", *why);

    const std::vector<ExportFile> files = {{"diff.png", pngBytes(differenceImage(a, difference))},
                                           {"diff.csv", differenceCsv(difference)},
                                           {"summary.json", differenceSummary(a, b, difference)}};
    if (!writeExportFiles(parser.value("out"), files, error))
        return fail("diff", error, IoFailure);
    std::printf("pixels_differ=%lld of %lld polygons_differ=%d matrices_differ=%s\n",
                static_cast<long long>(difference.pixelsDiffering()),
                static_cast<long long>(difference.total()), difference.polygonsDiffering,
                difference.matrix.empty() ? "no" : "yes");
    return difference.identical() ? Success : Differ;
}

} // namespace pipestep
