// SPDX-License-Identifier: MIT
#pragma once

#include <QStringList>

class QCommandLineParser;

namespace pipestep {

// Exit codes of every command.
enum ExitCode { Success = 0, IoFailure = 1, BadInput = 2, Differ = 3 }; // 3: diff only

// Each takes the arguments after its name.
int renderCommand(const QStringList& arguments);
int checkCommand(const QStringList& arguments);
int benchCommand(const QStringList& arguments);
int lessonCommand(const QStringList& arguments);
int explainCommand(const QStringList& arguments);
int diffCommand(const QStringList& arguments);
int animateCommand(const QStringList& arguments);

// Parses `arguments` for `command`; prints help or the error itself. Returns -1 to go on,
// else the exit code.
int parseCommandLine(QCommandLineParser& parser, const QString& command,
                     const QStringList& arguments);

// Prints "pipestep-cli COMMAND: error: WHAT" on stderr and returns `code`.
int fail(const QString& command, const QString& what, int code = BadInput);

} // namespace pipestep
