// SPDX-License-Identifier: MIT
#include "outputnames.h"

#include "panelids.h"

#include <QRegularExpression>

namespace pipestep {

namespace {

// What the window adds to a snapshot: each panel as a picture (panel-ID.png, by the panels'
// one list of ids), and a comparison's.
const QStringList& windowPictureNames()
{
    static const QStringList names = [] {
        QStringList all{"compare.png", "difference.png"};
        for (const std::string& id : panelIds())
            all << QStringLiteral("panel-%1.png").arg(QString::fromStdString(id));
        return all;
    }();
    return names;
}

bool isSnapshotName(const QString& path, bool withWindow)
{
    if (path.startsWith(runAFolder + '/'))
        return snapshotFileNames().contains(path.mid(runAFolder.size() + 1));
    return snapshotFileNames().contains(path) ||
           (withWindow && windowPictureNames().contains(path));
}

bool isHandoutName(const QString& path)
{
    if (path == "handout.html" || path == "handout.pdf")
        return true;
    static const QRegularExpression step(QStringLiteral(R"(^step-\d{2,}/(.+)$)"));
    const QRegularExpressionMatch m = step.match(path);
    if (!m.hasMatch())
        return false;
    const QString inside = m.captured(1);
    return inside == "animation.gif" || isSnapshotName(inside, false);
}

} // namespace

const QStringList& snapshotFileNames()
{
    static const QStringList names{"manifest.json",   "matrix.json", "vertices.csv", "polygons.csv",
                                   "edges.csv",       "depth.npy",   "owner.npy",    "image.png",
                                   "image-large.png", "zbuffer.png"};
    return names;
}

bool isOutputName(OutputSet set, const QString& path)
{
    static const QRegularExpression frame(QStringLiteral(R"(^frame-\d{4,}\.png$)"));
    static const QRegularExpression stepGif(QStringLiteral(R"(^step-\d{2,}\.gif$)"));
    switch (set) {
    case OutputSet::Snapshot:
        return isSnapshotName(path, true);
    case OutputSet::Comparison:
        return path == "diff.png" || path == "diff.csv" || path == "summary.json";
    case OutputSet::Frames:
        return path == "frames.json" || frame.match(path).hasMatch();
    case OutputSet::LessonAnimations:
        return stepGif.match(path).hasMatch();
    case OutputSet::Handout:
        return isHandoutName(path);
    }
    return false;
}

namespace {
const std::pair<OutputSet, const char*> setNames[] = {
    {OutputSet::Snapshot, "snapshot"}, {OutputSet::Comparison, "comparison"},
    {OutputSet::Frames, "frames"},     {OutputSet::LessonAnimations, "lesson-animations"},
    {OutputSet::Handout, "handout"},
};
} // namespace

QString outputSetName(OutputSet set)
{
    for (const auto& [s, name] : setNames)
        if (s == set)
            return QString::fromLatin1(name);
    return {};
}

bool outputSetNamed(const QString& name, OutputSet& set)
{
    for (const auto& [s, n] : setNames)
        if (name == QLatin1String(n)) {
            set = s;
            return true;
        }
    return false;
}

} // namespace pipestep
