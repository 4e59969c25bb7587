// SPDX-License-Identifier: MIT
#include "sceneloader.h"

#include "comp261reader.h"
#include "objreader.h"
#include "regularfile.h"
#include "textlines.h"

#include <QFileInfo>

#include <algorithm>

namespace pipestep {

namespace {

// Checks that apply to every text format, before any parsing: a NUL byte means binary data,
// and one enormous line means the file is not what it claims to be.
bool checkText(const QByteArray& bytes, const QString& path, LoadError& error)
{
    bool good = true;
    forEachLine(bytes, [&](const TextLine& line) {
        const size_t nul = line.text.find('\0');
        if (nul != std::string_view::npos) {
            error = {path, line.number,
                     QStringLiteral("binary data (a NUL byte at offset %1), not a text "
                                    "scene file")
                         .arg(line.text.data() + nul - bytes.constData())};
            return good = false;
        }
        if (static_cast<qsizetype>(line.text.size()) > maxLineLength) {
            error = {path, line.number,
                     QStringLiteral("the line is %1 characters long, more than a "
                                    "scene file line can be (%2)")
                         .arg(line.text.size())
                         .arg(maxLineLength)};
            return good = false;
        }
        return true;
    });
    return good;
}

// Nothing but white space, found without copying a file of many megabytes.
bool isBlankText(const QByteArray& bytes)
{
    return std::all_of(bytes.begin(), bytes.end(),
                       [](char c) { return isBlank(c) || c == '\r' || c == '\n'; });
}

} // namespace

bool loadScene(const QString& path, Scene& scene, LoadError& error, LoadControl* control)
{
    QByteArray bytes;
    QString why;
    if (!readRegularFile(path, maxSceneFileBytes, bytes, why, control, 150)) {
        error = {path, 0, why};
        return false;
    }
    return readSceneBytes(std::move(bytes), path, scene, error, control);
}

bool readSceneBytes(QByteArray bytes, const QString& path, Scene& scene, LoadError& error,
                    LoadControl* control)
{
    // Editors on some systems start a UTF-8 file with a byte order mark: not part of the text.
    if (bytes.startsWith("\xEF\xBB\xBF"))
        bytes.remove(0, 3);
    if (isBlankText(bytes)) {
        error = {path, 1, QStringLiteral("the file is empty")};
        return false;
    }
    if (!checkText(bytes, path, error))
        return false;
    const bool obj = QFileInfo(path).suffix().compare("obj", Qt::CaseInsensitive) == 0 ||
                     (!looksLikeComp261(bytes) && looksLikeObj(bytes));
    return obj ? readObj(bytes, path, scene, error, control)
               : readComp261(bytes, path, scene, error, control);
}

} // namespace pipestep
