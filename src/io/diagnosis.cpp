// SPDX-License-Identifier: MIT
#include "diagnosis.h"

#include "colourimage.h"
#include "pipeline.h"
#include "pixeldifference.h"
#include "runrules.h"

#include <algorithm>
#include <bit>
#include <cmath>

namespace pipestep {

double Candidate::explains() const
{
    return differing > 0 ? static_cast<double>(explained) / static_cast<double>(differing) : 0.0;
}

namespace {

// Mistakes that can be made together: not two that decide the same rule (runrules.h).
bool together(Mistake a, Mistake b)
{
    return !mistakesConflict(mistakeBit(a) | mistakeBit(b));
}

} // namespace

std::vector<Candidate> diagnose(const Scene& scene, const Settings& settings,
                                const ImageComparison& comparison, const QImage& theirsIn)
{
    const QImage theirs = theirsIn.convertToFormat(QImage::Format_RGB32);
    const std::vector<MistakeInfo>& table = mistakeTable();
    std::vector<Mistakes> sets;
    for (size_t i = 0; i < table.size(); ++i)
        sets.push_back(mistakeBit(table[i].mistake));
    for (size_t i = 0; i < table.size(); ++i)
        for (size_t j = i + 1; j < table.size(); ++j)
            if (together(table[i].mistake, table[j].mistake))
                sets.push_back(mistakeBit(table[i].mistake) | mistakeBit(table[j].mistake));

    const int64_t differing = comparison.differing();
    Frame frame;
    std::vector<QRgb> palette;
    std::vector<Candidate> all;
    for (const Mistakes set : sets) {
        Settings s = settings;
        s.mistakes = settings.mistakes | set;
        if (!render(scene, s, frame))
            continue;
        // Their background stands for the grey, so a chosen background is no difference.
        palette.assign(frame.polygonColours.size() + 1, comparison.theirBackground);
        for (size_t p = 0; p < frame.polygonColours.size(); ++p)
            palette[p + 1] = imageRgb(frame.polygonColours[p], frame.buffers.rule);
        Candidate candidate{set, 0, 0, differing};
        const FrameBuffer& b = frame.buffers;
        for (int y = 0; y < comparison.height; ++y) {
            const auto* line = reinterpret_cast<const QRgb*>(theirs.constScanLine(y));
            const size_t row = static_cast<size_t>(y) * comparison.width;
            for (int x = 0; x < comparison.width; ++x) {
                const size_t i = row + x;
                const QRgb drawn = b.owner[i] >= 0 ? pixelRgb(b, i, palette) : palette[0];
                const bool matches = nearColour(drawn, line[x]);
                if (comparison.differs(i))
                    candidate.explained += matches;
                else
                    candidate.broken += !matches;
            }
        }
        if (candidate.explained > 0)
            all.push_back(candidate);
    }
    auto score = [](const Candidate& c) { return c.explained - c.broken; };
    // A pair is worth naming only when its second mistake adds a real share: it draws, more
    // than either mistake alone, a twentieth of the differing pixels or half of what that
    // mistake leaves unexplained, whichever is less (so an unrelated second mistake is not
    // bolted onto a weak first, and a small second one is found beside a large first).
    std::vector<Candidate> kept;
    for (const Candidate& c : all) {
        bool better = true;
        if (std::popcount(c.mistakes) > 1)
            for (const Candidate& single : all) {
                const int64_t share = std::max<int64_t>(
                    1, std::min(differing / 20, (differing - single.explained) / 2));
                if (std::popcount(single.mistakes) == 1 && (c.mistakes & single.mistakes) &&
                    score(single) + share > score(c))
                    better = false;
            }
        if (better && score(c) > 0)
            kept.push_back(c);
    }
    std::stable_sort(kept.begin(), kept.end(), [&](const Candidate& a, const Candidate& b) {
        if (score(a) != score(b))
            return score(a) > score(b);
        return std::popcount(a.mistakes) < std::popcount(b.mistakes);
    });
    return kept;
}

bool namesABest(const std::vector<Candidate>& diagnosis)
{
    return !diagnosis.empty() && diagnosis.front().explains() >= kNamedShare;
}

namespace {

QString joinedNames(Mistakes mistakes)
{
    QString names = QString::fromStdString(mistakesText(mistakes));
    names.replace(QStringLiteral(", "), QStringLiteral("+"));
    return names;
}

QString percent(double share)
{
    return QString::number(share * 100.0, 'f', 1) + '%';
}

} // namespace

QString diagnosisLine(const std::vector<Candidate>& diagnosis)
{
    if (diagnosis.empty())
        return QStringLiteral("best=none explains=0.0%: no mistake on purpose draws any of the "
                              "differing pixels as your image does");
    const Candidate& best = diagnosis.front();
    if (!namesABest(diagnosis))
        return QStringLiteral("best=none explains=%1: no known mistake draws this (the nearest, "
                              "%2, draws %1 of the differing pixels as yours)")
            .arg(percent(best.explains()), joinedNames(best.mistakes));
    return QStringLiteral("best=%1 explains=%2")
        .arg(joinedNames(best.mistakes), percent(best.explains()));
}

namespace {

int64_t coverage(const ImageComparison& c)
{
    return c.counts[static_cast<int>(ImageVerdict::Hole)] +
           c.counts[static_cast<int>(ImageVerdict::Extra)];
}

int64_t drawnPixels(const ReferenceImage& reference)
{
    return std::count_if(reference.owner.begin(), reference.owner.end(),
                         [](int32_t o) { return o >= 0; });
}

bool rendered(const Scene& scene, const Settings& settings, ReferenceImage& reference)
{
    Frame frame;
    if (!render(scene, settings, frame))
        return false;
    reference = referenceOf(frame, settings, static_cast<int>(scene.polygons.size()));
    return true;
}

// A fit rule scales x and y alike: boxes of other proportions (a drawing with parts missing,
// or parts added) are no other fit. Within two pixels or 3% a side.
bool sameProportions(const FitEstimate& fit)
{
    auto agrees = [&](int theirs, int lecture) {
        const double expected = fit.scale * lecture;
        return std::abs(theirs - expected) <= std::max(2.0, 0.03 * expected);
    };
    return agrees(fit.theirs.width(), fit.reference.width()) &&
           agrees(fit.theirs.height(), fit.reference.height());
}

// Their fit is taken when, under it, the pixels they cover are nearly the lecture's: at most
// half as many covered otherwise as under the lecture's fit, and a tenth of what it draws.
void takeTheirFit(const std::shared_ptr<const Scene>& scene, const QImage& theirs,
                  ImageDiagnosis& d)
{
    const std::optional<FitEstimate> fit = estimateFit(d.reference, theirs, d.comparison);
    if (!fit || !sameProportions(*fit))
        return;
    RunOutcome outcome;
    const std::shared_ptr<const Trace> trace = run(scene, d.lecture, outcome);
    if (!trace)
        return;
    const Settings moved = settingsWithFit(*trace, *fit);
    ReferenceImage reference;
    if (!rendered(*scene, moved, reference))
        return;
    ImageComparison comparison = compareImages(reference, theirs);
    if (coverage(comparison) * 2 > coverage(d.comparison) ||
        coverage(comparison) * 10 > drawnPixels(reference))
        return;
    d.fitAssumed = fit;
    d.differingBeforeFit = d.comparison.differing();
    d.lecture = moved;
    d.reference = std::move(reference);
    d.comparison = std::move(comparison);
}

Convention otherThan(Convention c)
{
    return c == Convention::Comp261 ? Convention::PixelCentres : Convention::Comp261;
}

// The convention that covers their pixels better, with `mistakes` made as well: the settings'
// own unless the other leaves fewer pixels covered otherwise (holes and extra). Along every
// edge a renderer of one convention covers pixels the other does not, whatever its colours;
// a mistake that moves the picture (y-up) hides that until it is made too.
void chooseConvention(const Scene& scene, const QImage& theirs, Convention given, Mistakes mistakes,
                      ImageDiagnosis& d)
{
    Settings own = d.lecture, other = d.lecture;
    if (own.convention != given) // (the settings' ambient kept as given under their own)
        setConvention(own, given);
    setConvention(other, otherThan(given));
    own.mistakes |= mistakes;
    other.mistakes |= mistakes;
    // The run compared already is the settings' own when no mistake is added: not made again.
    ReferenceImage ownPicture, otherPicture;
    const bool compared = mistakes == 0 && d.lecture.convention == given;
    if ((!compared && !rendered(scene, own, ownPicture)) || !rendered(scene, other, otherPicture))
        return;
    d.coverageOwn = coverage(compared ? d.comparison : compareImages(ownPicture, theirs));
    d.coverageOther = coverage(compareImages(otherPicture, theirs));
    const Convention chosen = d.coverageOther < d.coverageOwn ? otherThan(given) : given;
    d.conventionAssumed =
        chosen != given ? std::optional<Convention>(chosen) : std::optional<Convention>();
    if (chosen == d.lecture.convention)
        return;
    setConvention(d.lecture, chosen);
    ReferenceImage reference;
    if (!rendered(scene, d.lecture, reference))
        return;
    d.comparison = compareImages(reference, theirs);
    d.reference = std::move(reference);
}

} // namespace

bool diagnoseImage(const std::shared_ptr<const Scene>& scene, const Settings& settings,
                   const QImage& theirsIn, bool rankMistakes, ImageDiagnosis& out, QString& error)
{
    out = ImageDiagnosis();
    const QImage theirs = theirsIn.convertToFormat(QImage::Format_RGB32);
    out.lecture = settings;
    if (!rendered(*scene, out.lecture, out.reference)) {
        RunOutcome outcome;
        run(scene, out.lecture, outcome);
        error = QString::fromStdString(outcome.refusal);
        return false;
    }
    out.comparison = compareImages(out.reference, theirs);
    out.differingBeforeFit = out.comparison.differing();
    out.nothingDrawn = drawsNothing(theirs);
    if (out.nothingDrawn || out.comparison.differing() == 0)
        return true;
    takeTheirFit(scene, theirs, out);
    chooseConvention(*scene, theirs, settings.convention, 0, out);
    out.ranks = rankMistakes;
    if (!rankMistakes || out.comparison.differing() == 0)
        return true;
    out.ranked = diagnose(*scene, out.lecture, out.comparison, theirs);
    // Decided again with the best made: ranked again if that changes the convention.
    if (namesABest(out.ranked)) {
        const Convention before = out.lecture.convention;
        chooseConvention(*scene, theirs, settings.convention, out.ranked.front().mistakes, out);
        if (out.lecture.convention != before)
            out.ranked = out.comparison.differing() > 0
                             ? diagnose(*scene, out.lecture, out.comparison, theirs)
                             : std::vector<Candidate>();
    }
    return true;
}

namespace {

QString boxText(const QRect& box)
{
    return QStringLiteral("(%1, %2) to (%3, %4)")
        .arg(box.left())
        .arg(box.top())
        .arg(box.right())
        .arg(box.bottom());
}

// Where the drawing and the lecture's agree and where not: coverage and colour apart.
QString coverageSentence(const ImageComparison& c)
{
    auto n = [&](ImageVerdict v) { return c.counts[static_cast<int>(v)]; };
    const int64_t holes = n(ImageVerdict::Hole), extra = n(ImageVerdict::Extra);
    const int64_t other = n(ImageVerdict::OtherPolygon), wrong = n(ImageVerdict::WrongColour);
    if (c.differing() == 0)
        return QStringLiteral("Your image is the lecture's, pixel for pixel (within one 8-bit "
                              "level a channel).");
    if (holes + extra == 0 && other == 0)
        return QStringLiteral("You cover exactly the lecture's pixels, each with the lecture's "
                              "polygon, but the colours differ: %1 pixels are the right polygon "
                              "in another colour.")
            .arg(wrong);
    if (holes + extra == 0)
        return QStringLiteral("You cover exactly the lecture's pixels, but the colours "
                              "differ: %1 have another polygon's colour (one drawn over the "
                              "nearest, or a colour that happens to be another's), %2 the right "
                              "polygon's in another colour.")
            .arg(other)
            .arg(wrong);
    if (other + wrong == 0)
        return QStringLiteral("Where you and the lecture both draw, the colours are the "
                              "lecture's; what is covered differs: %1 holes (your background "
                              "where the lecture draws), %2 extra.")
            .arg(holes)
            .arg(extra);
    return QStringLiteral("What is covered differs (%1 holes, %2 extra) and so do colours (%3 "
                          "another polygon's, %4 the right polygon in another colour).")
        .arg(holes)
        .arg(extra)
        .arg(other)
        .arg(wrong);
}

// The polygons with most of their pixels wrong or missing, up to three.
QString worstPolygons(const ImageComparison& c)
{
    std::vector<ImageComparison::PolygonRow> rows = c.polygons;
    std::stable_sort(rows.begin(), rows.end(), [](const auto& a, const auto& b) {
        return a.wrong + a.missing > b.wrong + b.missing;
    });
    QStringList parts;
    for (size_t k = 0; k < rows.size() && parts.size() < 3; ++k)
        if (rows[k].wrong + rows[k].missing > 0)
            parts << QStringLiteral("polygon %1 (%2 of its %3 pixels wrong or missing)")
                         .arg(rows[k].polygon)
                         .arg(rows[k].wrong + rows[k].missing)
                         .arg(rows[k].shouldOwn);
    return parts.isEmpty()
               ? QString()
               : QStringLiteral("Most wrong: %1.").arg(parts.join(QStringLiteral(", ")));
}

} // namespace

std::vector<DiagnosisSentence> diagnosisSentences(const ImageDiagnosis& d)
{
    std::vector<DiagnosisSentence> lines;
    if (d.nothingDrawn) {
        const QRgb c = d.comparison.theirBackground;
        lines.push_back({"nothing", QStringLiteral("Nothing is drawn: every pixel of your image "
                                                   "is (%1, %2, %3). No convention, fit or "
                                                   "mistake is assumed.")
                                        .arg(qRed(c))
                                        .arg(qGreen(c))
                                        .arg(qBlue(c))});
        return lines;
    }
    if (const auto& fit = d.fitAssumed)
        lines.push_back(
            {"fit", QStringLiteral("Your drawing covers %1, the lecture's %2: the same shape "
                                   "%3 times the size, moved by (%4, %5), as another fit rule "
                                   "draws it. Compared with the lecture's run under that fit: %6 "
                                   "pixels differ, not %7.")
                        .arg(boxText(fit->theirs), boxText(fit->reference))
                        .arg(QString::number(fit->scale, 'g', 4))
                        .arg(QString::number(fit->dx, 'f', 1))
                        .arg(QString::number(fit->dy, 'f', 1))
                        .arg(d.comparison.differing())
                        .arg(d.differingBeforeFit)});
    if (d.conventionAssumed) {
        const Convention own = *d.conventionAssumed == Convention::Comp261
                                   ? Convention::PixelCentres
                                   : Convention::Comp261;
        lines.push_back(
            {"convention",
             QStringLiteral("Your image follows the %1 convention (%2): under it the pixels "
                            "you cover are the lecture's but for %3, under %4 but for %5. The "
                            "diagnosis compares under %1.")
                 .arg(QString::fromStdString(conventionName(*d.conventionAssumed)),
                      QString::fromStdString(conventionMeaning(*d.conventionAssumed)))
                 .arg(d.coverageOther)
                 .arg(QString::fromStdString(conventionName(own)))
                 .arg(d.coverageOwn)});
    }
    lines.push_back({"coverage", coverageSentence(d.comparison)});
    if (!d.ranks || d.comparison.differing() == 0)
        return lines;
    lines.push_back({"best", diagnosisLine(d.ranked)});
    if (namesABest(d.ranked)) {
        const Candidate& best = d.ranked.front();
        QString text = QString::fromStdString(mistakesAdvice(best.mistakes));
        if (best.explains() < 0.99)
            text += QStringLiteral(" It draws %1 of what differs as yours: something else "
                                   "differs as well.")
                        .arg(percent(best.explains()));
        lines.push_back({"advice", text});
    } else {
        const QString worst = worstPolygons(d.comparison);
        if (!worst.isEmpty())
            lines.push_back({"polygons", worst});
    }
    return lines;
}

QString assumedText(const ImageDiagnosis& d)
{
    QString fit = QStringLiteral("the lecture's fit");
    if (d.fitAssumed)
        fit = QStringLiteral("your fit (the lecture's scaled by %1)")
                  .arg(QString::number(d.fitAssumed->scale, 'g', 4));
    return QStringLiteral("Compared under the %1 convention and %2")
        .arg(QString::fromStdString(conventionName(d.lecture.convention)), fit);
}

} // namespace pipestep
