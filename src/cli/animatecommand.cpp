// SPDX-License-Identifier: MIT
#include "animation.h"
#include "commands.h"
#include "lessonanimations.h"
#include "lessonreader.h"
#include "sceneloader.h"
#include "settingsoptions.h"
#include "shippedlessons.h"

#include <QCommandLineParser>
#include <QDir>
#include <QFileInfo>

#include <algorithm>
#include <cstdio>

namespace pipestep {

namespace {
QString sizeText(int64_t bytes)
{
    if (bytes < 1024 * 1024)
        return QStringLiteral("%1 KB").arg(QString::number(bytes / 1024.0, 'f', 1));
    return QStringLiteral("%1 MB").arg(QString::number(bytes / (1024.0 * 1024.0), 'f', 1));
}

QString reportText(const AnimationReport& report, QSize size)
{
    return QStringLiteral("%1 of %2x%3, %4 s a play, %5 (%6 bytes); %7")
        .arg(report.frames == 1 ? QStringLiteral("1 frame")
                                : QStringLiteral("%1 frames").arg(report.frames))
        .arg(size.width())
        .arg(size.height())
        .arg(QString::number(report.seconds, 'f', 2))
        .arg(sizeText(report.bytes))
        .arg(report.bytes)
        .arg(report.exactFrames == report.frames
                 ? QStringLiteral("every frame in its exact colours")
                 : QStringLiteral("%1 frames in exact colours, the others in the animation's "
                                  "256")
                       .arg(report.exactFrames));
}

// The options that shape an animation, read into `options` for `trace`.
bool readAnimationOptions(const QCommandLineParser& parser, const Trace& trace,
                          AnimationOptions& options, QString& error)
{
    if (parser.isSet("by")) {
        const auto by = granularityFromName(parser.value("by").toStdString());
        if (!by) {
            error = QStringLiteral("--by must be stage, polygon or scanline, not '%1'")
                        .arg(parser.value("by"));
            return false;
        }
        options.by = *by;
    }
    if (parser.isSet("view")) {
        const auto view = viewportViewNamed(parser.value("view").toStdString());
        if (!view) {
            error = QStringLiteral("--view must be image, depth, scene or all, not '%1'")
                        .arg(parser.value("view"));
            return false;
        }
        options.view = *view;
    }
    if (parser.isSet("fps")) {
        bool ok = false;
        options.fps = parser.value("fps").toInt(&ok);
        if (!ok) {
            error = QStringLiteral("--fps is a whole number of frames a second, not '%1'")
                        .arg(parser.value("fps"));
            return false;
        }
    }
    if (parser.isSet("hold-last")) {
        bool ok = false;
        options.holdLast = parser.value("hold-last").toDouble(&ok);
        if (!ok) {
            error =
                QStringLiteral("--hold-last is seconds, not '%1'").arg(parser.value("hold-last"));
            return false;
        }
    }
    if (parser.isSet("turntable")) {
        if (parser.isSet("from") || parser.isSet("to") || parser.isSet("by")) {
            error = QStringLiteral("--turntable shows each angle's finished image: --from, --to "
                                   "and --by are for the steps of one run");
            return false;
        }
        Turntable turntable;
        if (!parseTurntable(parser.value("turntable"), turntable, error))
            return false;
        options.turntable = turntable;
        return true;
    }
    if (parser.isSet("from") &&
        !parseAnimationStep(trace, parser.value("from"), options.from, error)) {
        error = "--from: " + error;
        return false;
    }
    if (parser.isSet("to") && !parseAnimationStep(trace, parser.value("to"), options.to, error)) {
        error = "--to: " + error;
        return false;
    }
    return true;
}
// One GIF per lesson step that names an animation, into `folder`.
int animateLessonCommand(const QString& path, const QString& folder, Colormap colormap,
                         const RunLimits& limits)
{
    LessonRun run;
    std::vector<LoadError> errors;
    if (!loadLesson(path, run, errors, limits)) {
        for (const LoadError& e : errors)
            std::fprintf(stderr, "%s\n", qPrintable(e.message()));
        return BadInput;
    }
    if (std::none_of(run.lesson.steps.begin(), run.lesson.steps.end(),
                     [](const LessonStep& step) { return step.animate.has_value(); })) {
        // Nothing to write, and no folder made for it.
        std::printf("\"%s\" names no animation: no step has \"animate\"\n",
                    run.lesson.title.c_str());
        return Success;
    }
    FolderUpdate update(folder, OutputSet::LessonAnimations);
    QStringList written;
    QString error;
    if (!writeLessonAnimations(run, update, colormap, written, error) || !update.commit(error))
        return fail("animate", error, IoFailure);
    std::printf("animations of \"%s\" written to %s: %s\n", run.lesson.title.c_str(),
                qPrintable(QDir(folder).absolutePath()), qPrintable(written.join(", ")));
    return Success;
}
// animate's options, the settings' among them.
void addAnimateOptions(QCommandLineParser& parser, SettingsOptions& settingsOptions)
{
    parser.setApplicationDescription(
        "Writes an animated GIF of SCENE's run, one frame per step from --from to --to at the "
        "granularity of --by (the whole run by polygon unless told), drawn as the viewport "
        "draws it with a caption below; or a turntable, one frame per view angle. Plays in "
        "slide programs and browsers. Of a LESSON, one GIF per step that names an animation "
        "(\"animate\" in lesson.json), into the folder --out: step-03.gif, ...");
    parser.addPositionalArgument("SCENE", "A scene file, or a lesson: its folder, its lesson.json "
                                          "or the name of one that comes with PipeStep.");
    parser.addOption({"out",
                      "The GIF to write, FILE.gif, its folder made if missing (for a lesson, "
                      "the folder its animations go to).",
                      "FILE"});
    parser.addOption({"frames",
                      "Also (or only) a PNG per frame into this folder: "
                      "frame-0001.png, ...",
                      "DIR"});
    parser.addOption({"from",
                      "The first step: its number as the timeline shows it, or "
                      "stage:polygon:scanline (z-buffer:4:296, shade:4, cull). Default: input.",
                      "STEP"});
    parser.addOption({"to", "The last step, as --from. Default: the image at the end.", "STEP"});
    parser.addOption({"by",
                      "A frame per polygon drawn (default), per scanline, or per stage (each "
                      "polygon's shade, edge list and z-buffer: finer than by polygon).",
                      "GRANULARITY"});
    parser.addOption({"view", "image (default), depth, scene or all three side by side.", "VIEW"});
    parser.addOption({"fps", "Frames a second, 1 to 50 (default 10).", "N"});
    parser.addOption({"hold-last",
                      "Seconds the last frame stays before it plays again "
                      "(default 2).",
                      "SECONDS"});
    parser.addOption({"turntable",
                      "One frame per view angle instead: FRAMES yaw angles from FROM to TO "
                      "degrees, both included (0:360:36).",
                      "FROM:TO:FRAMES"});
    SettingsOptions::addColormap(parser);
    SettingsOptions::addTraceLimit(parser);
    settingsOptions.addTo(parser);
}

// animate LESSON --out DIR: a lesson's animations are its own, so what shapes a scene's is
// refused rather than ignored.
int animateLessonFromParser(const QCommandLineParser& parser, const QString& lesson,
                            Colormap colormap, const RunLimits& limits)
{
    if (!parser.isSet("out"))
        return fail("animate", "--out DIR is required: the folder the lesson's animations "
                               "go to");
    for (const QString& option : parser.optionNames())
        if (option != "out" && option != "colormap" && option != "trace-limit")
            return fail("animate", QStringLiteral("--%1 is for a scene's animation: a "
                                                  "lesson's are as its lesson.json names them")
                                       .arg(option));
    if (parser.value("out").endsWith(".gif", Qt::CaseInsensitive))
        return fail("animate", "--out for a lesson is a folder (its animations are "
                               "step-NN.gif in it), not a .gif");
    return animateLessonCommand(lesson, parser.value("out"), colormap, limits);
}

// A scene's animation as --out's GIF and --frames' PNGs, `input` kept.
int writeSceneAnimation(const QCommandLineParser& parser, Animation& animation,
                        const QString& input, int fps)
{
    QString error;
    if (parser.isSet("out")) {
        AnimationReport report;
        if (!writeAnimationFile(animation, parser.value("out"), {}, report, error, {input}))
            return fail("animate", error, IoFailure);
        std::printf("animation written to %s: %s\n",
                    qPrintable(QFileInfo(parser.value("out")).absoluteFilePath()),
                    qPrintable(reportText(report, animation.frameSize())));
    }
    if (parser.isSet("frames")) {
        const QString folder = parser.value("frames");
        FolderUpdate update(folder, OutputSet::Frames);
        update.keepInput(input);
        for (const QString& earlier : earlierAnimationFrames(folder))
            update.retire(earlier);
        if (!animation.writePngFrames(update, {}, {}, error) ||
            !update.write("frames.json", animationFramesManifest(animation), error) ||
            !update.commit(error))
            return fail("animate", error, IoFailure);
        std::printf("frames written to %s: frame-0001.png to frame-%04d.png, %d a second\n",
                    qPrintable(QDir(folder).absolutePath()), animation.frameCount(), fps);
    }
    return Success;
}
} // namespace

int animateCommand(const QStringList& arguments)
{
    QCommandLineParser parser;
    SettingsOptions settingsOptions;
    addAnimateOptions(parser, settingsOptions);
    if (const int done = parseCommandLine(parser, "animate", arguments); done >= 0)
        return done;

    const QStringList positional = parser.positionalArguments();
    if (positional.size() != 1)
        return fail("animate", "give exactly one SCENE file or LESSON folder (see pipestep-cli "
                               "animate --help)");
    if (!parser.isSet("out") && !parser.isSet("frames"))
        return fail("animate", "--out FILE.gif (or --frames DIR) is required: where the "
                               "animation goes");
    RunLimits limits;
    AnimationOptions options;
    QString error;
    if (!SettingsOptions::readColormap(parser, options.colormap, error) ||
        !SettingsOptions::readTraceLimit(parser, limits, error))
        return fail("animate", error);
    options.limits = limits;

    if (isLessonPath(findLesson(positional[0])))
        return animateLessonFromParser(parser, findLesson(positional[0]), options.colormap, limits);
    if (parser.isSet("out")) {
        const QFileInfo out(parser.value("out"));
        if (out.isDir())
            return fail("animate", QStringLiteral("%1 is a folder: give the GIF's file name")
                                       .arg(parser.value("out")));
        if (!out.suffix().isEmpty() && out.suffix().compare("gif", Qt::CaseInsensitive) != 0)
            return fail("animate", QStringLiteral("--out %1: the animation is a GIF, FILE.gif")
                                       .arg(parser.value("out")));
    }
    if (!QFileInfo::exists(positional[0]) && QFileInfo(positional[0]).suffix().isEmpty()) {
        if (const QString why = lessonNotFound(positional[0]); !why.isEmpty())
            return fail("animate", why + " (nor a scene file)");
    }
    Settings settings;
    if (!settingsOptions.read(parser, settings, error))
        return fail("animate", error);
    auto scene = std::make_shared<Scene>();
    LoadError loadError;
    if (!loadScene(positional[0], *scene, loadError)) {
        std::fprintf(stderr, "%s\n", qPrintable(loadError.message()));
        return BadInput;
    }
    RunOutcome outcome;
    const std::shared_ptr<const Trace> trace = run(scene, settings, outcome, nullptr, limits);
    if (!trace)
        return fail("animate", QStringLiteral("%1: %2").arg(
                                   positional[0], QString::fromStdString(outcome.refusal)));
    if (!readAnimationOptions(parser, *trace, options, error))
        return fail("animate", error);
    Animation animation(trace, options);
    if (!animation.check(error))
        return fail("animate", error);

    return writeSceneAnimation(parser, animation, positional[0], options.fps);
}

} // namespace pipestep
