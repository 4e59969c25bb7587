// SPDX-License-Identifier: MIT
// pipestep-cli: the pipeline without a window, for scripts, slides and marking.
#include "commands.h"
#include "runlimits.h"
#include "stopsignals.h"

#include <QCommandLineParser>
#include <QGuiApplication>
#include <QRegularExpression>

#include <cstdio>

using namespace pipestep;

namespace {

const char* usage =
    "Usage: pipestep-cli COMMAND [options]\n"
    "\n"
    "Runs the z-buffer pipeline of the lecture without a window.\n"
    "\n"
    "Commands:\n"
    "  render SCENE --out DIR   export a snapshot of a step (PNG, CSV, JSON, NPY)\n"
    "  check FILE...            validate scene files and lessons\n"
    "  lesson LESSON --out DIR  a snapshot of every step and a handout\n"
    "  explain SCENE            print the working of each stage, a polygon or a pixel\n"
    "  diff A B --out DIR       what differs between two runs: pixels, polygons, matrices\n"
    "  animate SCENE --out GIF  the run in motion, for slides: a GIF, frame by frame\n"
    "  bench SCENE              time untraced and traced renders\n"
    "\n"
    "pipestep-cli COMMAND --help shows a command's options.\n";

// Qt's notes about the environment (no XDG_RUNTIME_DIR on a bare machine) are not the user's
// business; real warnings still go to stderr.
void messages(QtMsgType type, const QMessageLogContext& context, const QString& text)
{
    if (type == QtDebugMsg || type == QtInfoMsg || text.contains("XDG_RUNTIME_DIR"))
        return;
    // What libpng thinks of a student's PNG (an sRGB profile it dislikes) is not an error of
    // theirs nor ours: the image is read all the same.
    if (text.startsWith("libpng warning"))
        return;
    std::fprintf(stderr, "%s\n", qPrintable(qFormatLogMessage(type, context, text)));
}

} // namespace

int pipestep::fail(const QString& command, const QString& what, int code)
{
    std::fprintf(stderr, "pipestep-cli %s: error: %s\n", qPrintable(command), qPrintable(what));
    return code;
}

int pipestep::parseCommandLine(QCommandLineParser& parser, const QString& command,
                               const QStringList& arguments)
{
    parser.setSingleDashWordOptionMode(QCommandLineParser::ParseAsLongOptions);
    const QCommandLineOption help({"h", "help"}, "Show this help.");
    parser.addOption(help);
    if (!parser.parse(QStringList{"pipestep-cli " + command} + arguments))
        return fail(command, parser.errorText() + " (see pipestep-cli " + command + " --help)");
    // An option given an empty value ("--out ''") is a slip of the shell, not a folder.
    for (const QString& name : parser.optionNames())
        if (parser.values(name).contains(QString()))
            return fail(command, QStringLiteral("--%1 was given an empty value (see pipestep-cli "
                                                "%2 --help)")
                                     .arg(name, command));
    if (parser.isSet(help)) {
        // Named as it is typed, not by the path the program was started from.
        QString text = parser.helpText();
        text.replace(QRegularExpression(QStringLiteral("^Usage: \\S+")),
                     QStringLiteral("Usage: pipestep-cli ") + command);
        std::fputs(qPrintable(text), stdout);
        return Success;
    }
    return -1;
}

int runCommand(const QString& command, const QStringList& arguments);

int main(int argc, char* argv[])
{
    // No window is ever shown; the offscreen platform still gives fonts for the legends, on a
    // machine with no display at all.
    qputenv("QT_QPA_PLATFORM", "offscreen");
    cleanUpOnStopSignals(); // before any thread: a write's staging never stays

    qInstallMessageHandler(messages);
    QGuiApplication app(argc, argv);
    QCoreApplication::setApplicationName("pipestep-cli");
    QCoreApplication::setApplicationVersion(PIPESTEP_VERSION);

    QStringList arguments = app.arguments().mid(1);
    if (arguments.isEmpty() || arguments[0] == "--help" || arguments[0] == "-h") {
        std::fputs(usage, arguments.isEmpty() ? stderr : stdout);
        return arguments.isEmpty() ? BadInput : Success;
    }
    if (arguments[0] == "--version") {
        std::printf("pipestep-cli %s\n", PIPESTEP_VERSION);
        return Success;
    }
    const QString command = arguments.takeFirst();
    try {
        return runCommand(command, arguments);
    } catch (const std::bad_alloc&) {
        // Whatever was staged is gone with the objects that held it; the earlier files stay.
        return fail(command, QString::fromStdString(notEnoughMemory));
    }
}

int runCommand(const QString& command, const QStringList& arguments)
{
    if (command == "render")
        return renderCommand(arguments);
    if (command == "check")
        return checkCommand(arguments);
    if (command == "explain")
        return explainCommand(arguments);
    if (command == "diff")
        return diffCommand(arguments);
    if (command == "animate")
        return animateCommand(arguments);
    if (command == "bench")
        return benchCommand(arguments);
    if (command == "lesson")
        return lessonCommand(arguments);
    std::fprintf(stderr, "pipestep-cli: error: unknown command '%s'\n\n%s", qPrintable(command),
                 usage);
    return BadInput;
}
