// SPDX-License-Identifier: MIT
#include "lessonhandout.h"

#include "folderupdate.h"
#include "handout.h"
#include "lessonanimations.h"
#include "quantity.h"
#include "snapshot.h"

#include <QDir>
#include <QFileInfo>
#include <QRegularExpression>

namespace pipestep {

namespace {
QString stepFolderName(int step)
{
    return QStringLiteral("step-%1").arg(step, 2, 10, QChar('0'));
}

// On a worksheet every question is open at once: its pictures leave out what any asks that a
// picture shows (a light's direction after V, which polygons are culled). So do the window's
// handout's for the questions not answered there. (A polygon's fill, from its Shade step on,
// is its colour.)
WireframeHidden askedAndOpen(const Lesson& lesson, const std::vector<bool>& answered)
{
    WireframeHidden hidden;
    for (size_t i = 0; i < lesson.steps.size(); ++i) {
        const LessonStep& step = lesson.steps[i];
        if (!step.prompt || answered[i])
            continue;
        const Quantity& q = step.prompt->quantity;
        const unsigned shows = quantityInfo(q.kind).shows;
        if (shows & ShowsViewLight)
            hidden.lights.push_back(q.light - 1);
        if (shows & ShowsStatuses)
            hidden.statuses = true;
        // A filled polygon's colour tells its colour, and with its reflectance its cosine.
        if (shows & (ShowsLedgerColour | ShowsLedgerCosine))
            hidden.colours.push_back(q.polygon);
        if (q.kind == QuantityKind::PixelColour)
            hidden.anyColour = true;
    }
    return hidden;
}

// What each step may give: a worksheet's no answer, the window's those answered there.
std::vector<bool> givenAnswers(const Lesson& lesson, const LessonHandoutOptions& options)
{
    std::vector<bool> answered(lesson.steps.size(), options.answers);
    for (size_t i = 0; i < answered.size() && i < options.answered.size(); ++i)
        answered[i] = options.answers && options.answered[i];
    return answered;
}

// Step `step`'s animation, into the update and its handout page; retired when it has none or
// a question is open.
bool addAnimation(const LessonRun& run, size_t step, bool allAnswered, Colormap colormap,
                  FolderUpdate& update, HandoutStep& page, QString& error)
{
    const QString name = stepFolderName(static_cast<int>(step + 1));
    AnimationOptions animate;
    if (!allAnswered || !lessonAnimationOptions(run, step, colormap, animate)) {
        update.retire(name + "/animation.gif");
        return true;
    }
    Animation animation(run.trace(step), animate);
    AnimationReport written;
    QByteArray gif;
    QString why;
    const bool made = animation.writeGif(
        [&gif](const char* data, size_t size) {
            gif.append(data, static_cast<qsizetype>(size));
            return true;
        },
        {}, written, why);
    if (!made) {
        error = QStringLiteral("step %1's animation: %2").arg(step + 1).arg(why);
        return false;
    }
    if (!update.write(name + "/animation.gif", gif, error))
        return false;
    page.animation = gif;
    page.animationCaption = animationCaption(run, step, animation);
    return true;
}

// The step folders of an earlier, longer lesson: what PipeStep wrote in them goes (not through
// a link, which is not PipeStep's, wherever it leads). Their names.
QStringList retireStepsBeyond(const QDir& out, size_t count, FolderUpdate& update)
{
    static const QRegularExpression stepName("^step-(\\d+)$");
    QStringList beyond;
    for (const QString& name : out.entryList(QDir::Dirs | QDir::NoDotAndDotDot)) {
        const QRegularExpressionMatch match = stepName.match(name);
        if (!match.hasMatch() || match.captured(1).toULongLong() <= count)
            continue;
        beyond << name;
        if (QFileInfo(out.filePath(name)).isSymLink())
            continue;
        for (const QString& earlier : earlierSnapshotFiles(out.filePath(name)))
            update.retire(name + '/' + earlier);
    }
    return beyond;
}
} // namespace

bool writeLessonHandout(const LessonRun& run, const QString& folder,
                        const LessonHandoutOptions& options, LessonHandoutReport& report,
                        QString& error)
{
    report = {};
    SnapshotOptions snapshot;
    snapshot.colormap = options.colormap;
    const QDir out(folder);
    FolderUpdate update(folder, OutputSet::Handout);
    std::vector<HandoutStep> handout;
    const size_t count = run.lesson.steps.size();
    const std::vector<bool> answered = givenAnswers(run.lesson, options);
    bool allAnswered = true;
    for (size_t i = 0; i < count; ++i)
        allAnswered = allAnswered && (!run.lesson.steps[i].prompt || answered[i]);
    const WireframeHidden hidden = askedAndOpen(run.lesson, answered);
    // A step's snapshot is written as soon as it is made, so the lesson's files are never all
    // in memory at once.
    for (size_t i = 0; i < count; ++i) {
        const QString name = stepFolderName(static_cast<int>(i + 1));
        Cursor cursor = run.cursorAt(i);
        for (const QString& part : {name, name + '/' + runAFolder})
            for (const QString& earlier : earlierSnapshotFiles(out.filePath(part)))
                update.retire(part + '/' + earlier);
        const LessonStep& step = run.lesson.steps[i];
        const int highlight = step.polygon ? *step.polygon : cursor.step().polygon;
        // The step's files keep back what its question and those to come on its run ask, as
        // the window does at that step.
        AnswerGuard::Shown shown{highlight, std::nullopt};
        if (step.pixel)
            shown.pixel = *step.pixel;
        snapshot.guard = run.guardAt(i, answered, shown);
        for (const ExportFile& file : snapshotFiles(cursor, snapshot))
            if (!file.writeTo(update, name + '/' + file.name, error))
                return false;
        handout.push_back(handoutStep(cursor, options.colormap, highlight, hidden));
        // Its animation plays on past the step: with any question open it is left out.
        if (!addAnimation(run, i, allAnswered, options.colormap, update, handout.back(), error))
            return false;
        // A step that compares: run A's snapshot beside it, at B's step or the nearest (the
        // step itself where A has it).
        if (const std::shared_ptr<const Trace> a = run.compareTrace(i)) {
            Cursor aCursor(a);
            aCursor.seek(Cursor::nearestIndex(*a, cursor.step()));
            for (const ExportFile& file : snapshotFiles(aCursor, snapshot))
                if (!file.writeTo(update, name + '/' + runAFolder + '/' + file.name, error))
                    return false;
            addComparison(handout.back(), cursor, aCursor, highlight, hidden,
                          step.prompt && step.prompt->quantity.kind == QuantityKind::Mistake);
        }
    }
    HandoutOptions page;
    page.answers = options.answers;
    page.answered = answered;
    if (!update.write("handout.html", handoutHtml(run, handout, page).toUtf8(), error))
        return false;
    if (options.pdf && !update.write("handout.pdf", handoutPdf(run, handout, page), error))
        return false;
    if (!options.pdf)
        update.retire("handout.pdf");

    const QStringList beyond = retireStepsBeyond(out, count, update);
    const bool hadPdf = QFileInfo(out.filePath("handout.pdf")).isFile();
    if (!update.commit(error))
        return false;

    report.written << "handout.html";
    if (options.pdf)
        report.written << "handout.pdf";
    else if (hadPdf)
        report.removed << "handout.pdf";
    report.stepFolders = static_cast<int>(count);
    for (const QString& name : beyond) {
        if (QFileInfo(out.filePath(name)).isSymLink() || !out.rmdir(name))
            report.keptStale << name; // a link, or a folder with files of someone else's
        else
            report.removed << name;
    }
    return true;
}

} // namespace pipestep
