// SPDX-License-Identifier: MIT
// pipestep: the step-through debugger for the z-buffer pipeline.
#include "appicon.h"
#include "mainwindow.h"
#include "rerunmemory.h"
#include "runlimits.h"
#include "shippedlessons.h"
#include "stopsignals.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QMessageBox>
#include <QStyleFactory>

#include <cstdio>

namespace {
const QCommandLineOption
    lesson("lesson",
           "A lesson to open: its folder, or the name of one that comes with PipeStep "
           "(05-hidden-polygons).",
           "LESSON");
const QCommandLineOption quitAfterLoad(
    "quit-after-load",
    "Open the scene or lesson (a large file is waited for), say whether it opened, and quit: "
    "exit 0 if it did, 2 if not.");
const QCommandLineOption
    traceLimit("trace-limit",
               "The most memory a run's trace may take, in MB (default a quarter of the machine's "
               "memory); a larger run is refused before it starts, and the run shown before stays.",
               "MB");

void describe(QCommandLineParser& parser)
{
    parser.setApplicationDescription(
        "Steps through the z-buffer rendering pipeline of the lecture, showing every number.");
    parser.addHelpOption();
    parser.addVersionOption();
    parser.addPositionalArgument("SCENE", "A scene to open: COMP261 format A or B, or OBJ.",
                                 "[SCENE]");
    parser.addOptions({lesson, quitAfterLoad, traceLimit});
}

void name()
{
    QCoreApplication::setApplicationName("PipeStep");
    QCoreApplication::setOrganizationName("PipeStep");
    QCoreApplication::setApplicationVersion(PIPESTEP_VERSION);
}

// --help and --version need no display: answered before the window's application exists.
void answerWithoutADisplay(int argc, char* argv[])
{
    for (int i = 1; i < argc; ++i) {
        const QByteArray argument(argv[i]);
        if (argument == "-h" || argument == "--help" || argument == "--help-all" ||
            argument == "-v" || argument == "--version") {
            QCoreApplication core(argc, argv);
            name();
            QCommandLineParser parser;
            describe(parser);
            parser.process(core); // prints and exits
        }
    }
}
} // namespace

int main(int argc, char* argv[])
{
    answerWithoutADisplay(argc, argv);
    pipestep::cleanUpOnStopSignals(); // before any thread: an export's staging never stays
    pipestep::keepFreedMemoryForReRuns();
    QApplication app(argc, argv);
    name();
    QApplication::setStyle(QStyleFactory::create("Fusion")); // the same look on every desktop
    // The desktop entry it is started from (pipestep.desktop), so the dock shows its icon.
    QGuiApplication::setDesktopFileName("pipestep");
    QApplication::setWindowIcon(pipestep::applicationIcon());

    QCommandLineParser parser;
    describe(parser);
    parser.process(app);

    pipestep::RunLimits limits = pipestep::defaultRunLimits();
    QString error;
    if (parser.isSet(traceLimit) &&
        !pipestep::readTraceLimit(parser.value(traceLimit), limits, error)) {
        std::fprintf(stderr, "pipestep: error: %s\n", qPrintable(error));
        return 2;
    }

    if (parser.isSet(lesson)) {
        if (const QString why = pipestep::lessonNotFound(parser.value(lesson)); !why.isEmpty()) {
            std::fprintf(stderr, "pipestep: error: --lesson: %s\n", qPrintable(why));
            return 2;
        }
    }

    pipestep::MainWindow window;
    window.controller().setLimits(limits);
    window.show();
    const QStringList files = parser.positionalArguments();
    bool opened = true;
    if (parser.isSet(lesson))
        opened = window.openLesson(pipestep::findLesson(parser.value(lesson)));
    else if (!files.isEmpty())
        opened = window.openScene(files.first());
    else if (!parser.isSet(quitAfterLoad))
        window.openFirstLessonOnFirstStart();
    if (parser.isSet(quitAfterLoad)) {
        // For scripts and package checks: the window opened what it was given, or why not,
        // once a large file read in the background and its run are done.
        QApplication::processEvents();
        while (window.opener().isOpening() || window.controller().isRunning())
            QApplication::processEvents(QEventLoop::WaitForMoreEvents, 50);
        QApplication::processEvents();
        if (auto* box = window.findChild<QMessageBox*>("errorDialog")) {
            std::fprintf(stderr, "pipestep: error: %s\n%s\n", qPrintable(box->text()),
                         qPrintable(box->informativeText()));
            opened = false;
        }
        if (opened)
            std::printf("pipestep: opened %s\n", qPrintable(window.windowTitle()));
        return opened ? 0 : 2; // a file that cannot be opened is bad input
    }
    return app.exec();
}
