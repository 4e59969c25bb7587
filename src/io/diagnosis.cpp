// SPDX-License-Identifier: MIT
#include "diagnosis.h"

#include "colourimage.h"
#include "pipeline.h"
#include "pixeldifference.h"
#include "runrules.h"

#include <algorithm>
#include <bit>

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
            palette[p + 1] = toRgb(frame.polygonColours[p], frame.buffers.rule.wholeNumbers);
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
    // A pair is worth naming only when it does better than each of its mistakes alone.
    std::vector<Candidate> kept;
    for (const Candidate& c : all) {
        bool better = true;
        if (std::popcount(c.mistakes) > 1)
            for (const Candidate& single : all)
                if (std::popcount(single.mistakes) == 1 && (c.mistakes & single.mistakes) &&
                    score(single) >= score(c))
                    better = false;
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

QString diagnosisLine(const std::vector<Candidate>& diagnosis)
{
    if (diagnosis.empty())
        return QStringLiteral("best=none: no mistake on purpose draws any of the differing "
                              "pixels as your image does");
    const Candidate& best = diagnosis.front();
    QString names = QString::fromStdString(mistakesText(best.mistakes));
    names.replace(QStringLiteral(", "), QStringLiteral("+"));
    return QStringLiteral("best=%1 explains=%2%")
        .arg(names)
        .arg(QString::number(best.explains() * 100.0, 'f', 1));
}

} // namespace pipestep
