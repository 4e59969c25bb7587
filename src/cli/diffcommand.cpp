// SPDX-License-Identifier: MIT
#include "commands.h"
#include "comparisonfiles.h"
#include "diagnosis.h"
#include "folderupdate.h"
#include "imagecomparison.h"
#include "outputnames.h"
#include "pipeline.h"
#include "pngfile.h"
#include "regularfile.h"
#include "sceneloader.h"
#include "settingsjson.h"
#include "snapshot.h"
#include "snapshotdiff.h"
#include "stagereport.h"
#include "studentfiles.h"

#include <QCommandLineParser>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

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
    RunOutcome outcome;
    const std::shared_ptr<const Trace> trace = run(scene, settings, outcome);
    if (!trace) {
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

// Whether B is a PNG image (a student's renderer saved it), read as a file like any other
// (never a pipe or a device).
bool isImage(const QString& path)
{
    if (QFileInfo(path).suffix().compare("png", Qt::CaseInsensitive) == 0)
        return true; // readPngFile says what it is if it is not one
    QByteArray head;
    QString why;
    return QFileInfo(path).isFile() &&
           readRegularFile(path, maxSnapshotFileBytes(QStringLiteral("image.png")), head, why) &&
           (looksLikePng(head) || !otherImageKind(head).isEmpty());
}

// What a comparison reads, so that it never writes over one: each side, and a snapshot
// folder's files.
QStringList comparisonInputs(const QStringList& sides)
{
    QStringList inputs = sides;
    for (const QString& side : sides)
        if (QFileInfo(side).isDir())
            for (const QString& name : snapshotFileNames())
                inputs << QDir(side).filePath(name);
    return inputs;
}

// A snapshot's scene and settings, to run its reference again: the manifest's settings and the
// scene it names (as written, else beside the snapshot).
bool snapshotRun(const QString& folder, std::shared_ptr<Scene>& scene, Settings& settings,
                 QString& error)
{
    const QString manifest = QDir(folder).filePath(QStringLiteral("manifest.json"));
    if (!readSettingsFile(manifest, settings, error))
        return false;
    QByteArray bytes;
    if (!readRegularFile(manifest, 1 << 20, bytes, error)) {
        error = manifest + ": " + error;
        return false;
    }
    const QString path = QJsonDocument::fromJson(bytes)
                             .object()
                             .value(QStringLiteral("scene"))
                             .toObject()
                             .value(QStringLiteral("path"))
                             .toString();
    QString found = path;
    if (!QFileInfo::exists(found))
        found = QDir(folder).filePath(QFileInfo(path).fileName());
    if (path.isEmpty() || !QFileInfo::exists(found)) {
        error = QStringLiteral("%1: its scene %2 is not there any more, and a diagnosis or another "
                               "fit runs it again: render the snapshot again from the scene")
                    .arg(manifest, path.isEmpty() ? QStringLiteral("(none named)") : path);
        return false;
    }
    scene = std::make_shared<Scene>();
    LoadError loadError;
    if (!loadScene(found, *scene, loadError)) {
        error = loadError.message().replace(": error: ", ": ");
        return false;
    }
    return true;
}

std::shared_ptr<const Trace> runToEnd(std::shared_ptr<const Scene> scene, const Settings& settings,
                                      const QString& name, QString& error)
{
    RunOutcome outcome;
    std::shared_ptr<const Trace> trace = run(std::move(scene), settings, outcome);
    if (!trace) {
        error = QStringLiteral("%1: %2").arg(name, QString::fromStdString(outcome.refusal));
        return nullptr;
    }
    return trace;
}

// What diff compares a student's image with: the lecture's image as the snapshot holds it (or
// its scene file run), and the scene and settings the diagnosis runs again when they differ.
struct DiffReference {
    QString path; // the snapshot folder or scene file
    ReferenceImage reference;
    std::shared_ptr<Scene> scene; // read when needed (a snapshot's scene)
    Settings settings;
    std::shared_ptr<const Trace> trace; // a scene file's run
};

// The reference read from a snapshot folder as written, or run from a scene file.
bool readReference(const QCommandLineParser& parser, DiffReference& r, QString& error)
{
    if (QFileInfo(r.path).isDir()) {
        SnapshotTables tables;
        if (!readSnapshotFolder(r.path, tables, error))
            return false;
        r.reference.image = tables.image.convertToFormat(QImage::Format_RGB32);
        r.reference.owner = tables.owner;
        r.reference.polygonCount = static_cast<int>(tables.polygons.size());
        return true;
    }
    if (!QFileInfo::exists(r.path)) {
        error = r.path + QStringLiteral(": no such snapshot folder or scene file");
        return false;
    }
    if (parser.isSet("a-settings") &&
        !readSettingsFile(parser.value("a-settings"), r.settings, error))
        return false;
    r.scene = std::make_shared<Scene>();
    LoadError loadError;
    if (!loadScene(r.path, *r.scene, loadError)) {
        error = loadError.message().replace(": error: ", ": ");
        return false;
    }
    if (!(r.trace = runToEnd(r.scene, r.settings, r.path, error)))
        return false;
    r.reference = referenceOf(*r.trace);
    return true;
}

// The comparison's pixel classes on stdout.
void printClasses(const ImageComparison& comparison)
{
    const auto count = [&](ImageVerdict v) {
        return static_cast<long long>(comparison.counts[static_cast<int>(v)]);
    };
    std::printf(
        "pixels_differ=%lld of %lld holes=%lld extra=%lld wrong_colour=%lld "
        "other_polygon=%lld rounding=%lld ties=%lld\n",
        static_cast<long long>(comparison.differing()), static_cast<long long>(comparison.total()),
        count(ImageVerdict::Hole), count(ImageVerdict::Extra), count(ImageVerdict::WrongColour),
        count(ImageVerdict::OtherPolygon), count(ImageVerdict::Rounding), count(ImageVerdict::Tie));
}

// The diagnosis's sentences (diagnosis.h), as the window shows them: the fit, the convention
// and nothing-drawn before the classes, the rest after; the best line and its advice as they
// are (and that nothing is drawn), the others under their key.
void printSentences(const std::vector<DiagnosisSentence>& sentences, bool beforeClasses)
{
    for (const DiagnosisSentence& s : sentences) {
        const QByteArray key(s.key);
        const bool before = key == "fit" || key == "convention" || key == "nothing";
        if (before != beforeClasses)
            continue;
        if (key == "best" || key == "advice" || key == "nothing")
            std::printf("%s\n", qPrintable(s.text));
        else
            std::printf("%s: %s\n", s.key, qPrintable(s.text));
    }
}

// A student's image against the reference, diagnosed as the window does it (diagnosis.h),
// made from the snapshot's scene and settings whenever the images differ.
// `differed`: whether it differed under the settings given, before any convention or fit was
// taken (then the diagnosis says what it found, even where that explains every pixel).
bool diagnoseTheirImage(const QCommandLineParser& parser, DiffReference& r, const QImage& theirs,
                        const QString& imagePath, ImageDiagnosis& d, bool& differed, QString& error)
{
    if (theirs.size() != r.reference.image.size()) {
        error = QStringLiteral("%1 is %2 x %3 pixels, the lecture's window %4 x %5: render the "
                               "snapshot at your renderer's size (--size %2x%3)")
                    .arg(imagePath)
                    .arg(theirs.width())
                    .arg(theirs.height())
                    .arg(r.reference.image.width())
                    .arg(r.reference.image.height());
        return false;
    }
    d.reference = r.reference;
    d.comparison = compareImages(r.reference, theirs);
    d.lecture = r.settings;
    d.nothingDrawn = drawsNothing(theirs);
    differed = d.comparison.differing() > 0 || d.nothingDrawn;
    if (differed) {
        if (!r.scene && !snapshotRun(r.path, r.scene, r.settings, error))
            return false;
        if (!diagnoseImage(r.scene, r.settings, theirs, parser.isSet("diagnose"), d, error))
            return false;
    }
    return true;
}

// diff.png, diff.csv and summary.json of an image's diagnosis; `stages`, a student folder's
// stage report, goes into summary.json too.
std::vector<ExportFile> imageFiles(const QCommandLineParser& parser, const QString& a,
                                   const QString& imagePath, const QImage& theirs,
                                   const ImageDiagnosis& d, const QJsonObject& stages = {})
{
    const bool ranked = parser.isSet("diagnose") && !d.nothingDrawn;
    QByteArray summary = comparisonSummary(a, imagePath, d.comparison, d.fitAssumed,
                                           ranked ? &d.ranked : nullptr, d.conventionAssumed);
    if (!stages.isEmpty()) {
        QJsonObject object = QJsonDocument::fromJson(summary).object();
        for (auto it = stages.begin(); it != stages.end(); ++it)
            object.insert(it.key(), it.value());
        summary = QJsonDocument(object).toJson();
    }
    return {{"diff.png",
             pngBytes(comparisonPicture(d.reference, theirs, d.comparison, assumedText(d)))},
            {"diff.csv", comparisonCsv(d.comparison)},
            {"summary.json", summary}};
}

// What an image's diagnosis prints: the fit and convention, the classes, the rest when it
// differed as given.
void printDiagnosis(const ImageDiagnosis& d, bool differed)
{
    const std::vector<DiagnosisSentence> sentences = diagnosisSentences(d);
    printSentences(sentences, true);
    printClasses(d.comparison);
    if (differed)
        printSentences(sentences, false);
}

// diff SNAPSHOT IMAGE: a student's image against the lecture's run.
int diffImage(const QCommandLineParser& parser, const QString& a, const QString& imagePath)
{
    QString error;
    QImage theirs;
    if (!readPngFile(imagePath, theirs, error))
        return fail("diff", error);
    DiffReference r;
    r.path = a;
    ImageDiagnosis d;
    bool differed = false;
    if (!readReference(parser, r, error) ||
        !diagnoseTheirImage(parser, r, theirs, imagePath, d, differed, error))
        return fail("diff", error);
    if (!writeExportFiles(parser.value("out"), imageFiles(parser, a, imagePath, theirs, d), error,
                          OutputSet::Comparison, comparisonInputs({a, imagePath})))
        return fail("diff", error, IoFailure);
    printDiagnosis(d, differed);
    return d.comparison.differing() == 0 ? Success : Differ;
}

// The stage report in summary.json: each stage's counts and its first difference.
QJsonObject stagesJson(const StageReport& report, const QString& convention)
{
    QJsonArray stages;
    for (const StageFinding& s : report.stages) {
        QJsonObject stage{{"stage", s.stage},
                          {"units", s.units},
                          {"compared", static_cast<qint64>(s.checked)},
                          {"differ", static_cast<qint64>(s.differing)}};
        if (s.differing > 0)
            stage.insert("first", QJsonObject{{"where", s.where},
                                              {"polygon", s.polygon},
                                              {"value", s.value},
                                              {"yours", s.theirs},
                                              {"lecture", s.ours},
                                              {"words", s.words},
                                              {"formula", s.formula}});
        stages.append(stage);
    }
    const StageFinding* first = report.first();
    return {{"stages", stages},
            {"first_stage", first ? QJsonValue(first->stage) : QJsonValue()},
            {"stages_convention", convention}};
}

// diff SNAPSHOT STUDENT_FOLDER: a student's own numbers, stage by stage, then their image.
int diffStudent(const QCommandLineParser& parser, const QString& a, const QString& folder)
{
    QString error;
    StudentFiles files;
    if (!readStudentFiles(folder, files, error))
        return fail("diff", error);
    DiffReference r;
    r.path = a;
    if (!readReference(parser, r, error))
        return fail("diff", error);
    if (!r.scene && !snapshotRun(r.path, r.scene, r.settings, error))
        return fail("diff", error);
    QImage theirs;
    ImageDiagnosis d;
    bool differed = false;
    const bool image = !files.image.isEmpty();
    if (image && (!readPngFile(files.image, theirs, error) ||
                  !diagnoseTheirImage(parser, r, theirs, files.image, d, differed, error)))
        return fail("diff", error);

    // The stages under what the image's diagnosis took (its convention and fit); without an
    // image, under the convention their edge lists follow better, as the image's is decided.
    Settings settings = image ? d.lecture : r.settings;
    settings.mistakes = 0;
    std::shared_ptr<const Trace> lecture = runToEnd(r.scene, settings, a, error);
    if (!lecture)
        return fail("diff", error);
    StageReport report = compareStages(*lecture, files);
    QString conventionNote;
    auto edgesDiffer = [](const StageReport& s) {
        for (const StageFinding& f : s.stages)
            if (f.stage == "edges")
                return f.differing;
        return int64_t{0};
    };
    if (!image && files.edges && edgesDiffer(report) > 0) {
        Settings other = settings;
        setConvention(other, settings.convention == Convention::Comp261 ? Convention::PixelCentres
                                                                        : Convention::Comp261);
        if (std::shared_ptr<const Trace> run = runToEnd(r.scene, other, a, error)) {
            StageReport theirsOther = compareStages(*run, files);
            if (edgesDiffer(theirsOther) * 2 < edgesDiffer(report)) {
                conventionNote =
                    QStringLiteral("convention: your edge lists follow the %1 convention "
                                   "(%2 rows differ under it, %3 under %4): compared under it")
                        .arg(QString::fromStdString(conventionName(other.convention)))
                        .arg(edgesDiffer(theirsOther))
                        .arg(edgesDiffer(report))
                        .arg(QString::fromStdString(conventionName(settings.convention)));
                report = std::move(theirsOther);
                lecture = run;
            }
        }
    }
    const QString convention = QString::fromStdString(conventionName(lecture->settings.convention));
    const QJsonObject stages = stagesJson(report, convention);
    std::vector<ExportFile> out;
    if (image)
        out = imageFiles(parser, a, files.image, theirs, d, stages);
    else {
        QJsonObject summary{{"reference", a}, {"theirs", folder}};
        for (auto it = stages.begin(); it != stages.end(); ++it)
            summary.insert(it.key(), it.value());
        out = {{"summary.json", QJsonDocument(summary).toJson()}};
    }
    if (!writeExportFiles(parser.value("out"), out, error, OutputSet::Comparison,
                          comparisonInputs({a, folder})))
        return fail("diff", error, IoFailure);

    QStringList read;
    if (files.polygons)
        read << QStringLiteral("polygons.csv (%1 rows)").arg(files.polygons->rows.size());
    if (files.edges)
        read << QStringLiteral("edges.csv (%1 rows)").arg(files.edges->rows.size());
    if (files.depth)
        read << QStringLiteral("depth.npy (%1 x %2)")
                    .arg(files.depth->width)
                    .arg(files.depth->height);
    if (image)
        read << QStringLiteral("image.png");
    std::printf("read: %s from %s, compared under the %s convention\n", qPrintable(read.join(", ")),
                qPrintable(folder), qPrintable(convention));
    if (!conventionNote.isEmpty())
        std::printf("%s\n", qPrintable(conventionNote));
    for (const StageFinding& s : report.stages)
        std::printf("%s\n", qPrintable(stageLine(s)));
    std::printf("%s\n", qPrintable(firstStageLine(report)));
    if (image)
        printDiagnosis(d, differed);
    const bool same = !report.first() && (!image || d.comparison.differing() == 0);
    return same ? Success : Differ;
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
        "they are identical, 3 when they differ, 2 on bad input.\n\n"
        "With a PNG image as B (the image your own renderer saved, of the same size), A is the "
        "lecture's run and diff classes every pixel of B: the same (one 8-bit level off counts "
        "as rounding), a hole, extra, another polygon's colour, or a wrong colour. It writes "
        "diff.png (the lecture's, yours and the difference), diff.csv (per polygon: pixels it "
        "should own, right, wrong, missing, its colour and the median you drew) and "
        "summary.json. A drawing scaled or moved against the lecture's fit, in the same "
        "proportions, is compared with the lecture's run under that fit, and one that covers "
        "the pixels of the other convention under it; each is said so. --diagnose runs the "
        "lecture's pipeline with each mistake on purpose, and each pair, and names the one "
        "that draws most of the differing pixels as yours does when it draws at least half of "
        "them (best=none otherwise).");
    parser.addPositionalArgument("A", "A snapshot folder, or a scene file.");
    parser.addPositionalArgument("B", "A snapshot folder, a scene file, or a PNG image.");
    parser.addOption({"out", "The folder to write the difference to (created if missing).", "DIR"});
    parser.addOption({"a-settings",
                      "The settings A's scene runs with: a manifest.json or a settings object "
                      "as lessons write it.",
                      "FILE"});
    parser.addOption({"b-settings", "The settings B's scene runs with.", "FILE"});
    parser.addOption({"diagnose",
                      "B an image: rank the mistakes on purpose by how much of the difference "
                      "each explains."});
    if (const int done = parseCommandLine(parser, "diff", arguments); done >= 0)
        return done;
    const QStringList sides = parser.positionalArguments();
    if (sides.size() != 2)
        return fail("diff", "give two runs, A and B (see pipestep-cli diff --help)");
    if (!parser.isSet("out"))
        return fail("diff", "--out DIR is required: the folder the difference goes to");

    if (isImage(sides[1]))
        return diffImage(parser, sides[0], sides[1]);
    if (isStudentFolder(sides[1]))
        return diffStudent(parser, sides[0], sides[1]);
    if (parser.isSet("diagnose"))
        return fail("diff",
                    "--diagnose goes with an image as B: " + sides[1] + " is not a PNG image");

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
    if (!writeExportFiles(parser.value("out"), files, error, OutputSet::Comparison,
                          comparisonInputs(sides)))
        return fail("diff", error, IoFailure);
    std::printf("pixels_differ=%lld of %lld polygons_differ=%d matrices_differ=%s\n",
                static_cast<long long>(difference.pixelsDiffering()),
                static_cast<long long>(difference.total()), difference.polygonsDiffering,
                difference.matrix.empty() ? "no" : "yes");
    return difference.identical() ? Success : Differ;
}

} // namespace pipestep
