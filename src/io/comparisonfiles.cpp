// SPDX-License-Identifier: MIT
#include "comparisonfiles.h"

#include "exportjson.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

namespace pipestep {

QByteArray comparisonCsv(const ImageComparison& c)
{
    QByteArray csv("polygon,should_own,right,wrong,missing,reference_r,reference_g,reference_b,"
                   "drawn_r,drawn_g,drawn_b\n");
    for (const ImageComparison::PolygonRow& row : c.polygons) {
        csv += QByteArray::number(row.polygon) + ',' + QByteArray::number(row.shouldOwn) + ',' +
               QByteArray::number(row.right) + ',' + QByteArray::number(row.wrong) + ',' +
               QByteArray::number(row.missing);
        for (const QRgb colour : {row.reference, row.drawn})
            csv += ',' + QByteArray::number(qRed(colour)) + ',' +
                   QByteArray::number(qGreen(colour)) + ',' + QByteArray::number(qBlue(colour));
        csv += '\n';
    }
    return csv;
}

namespace {
QJsonArray rgbArray(QRgb colour)
{
    return {qRed(colour), qGreen(colour), qBlue(colour)};
}
} // namespace

QByteArray comparisonSummary(const QString& reference, const QString& image,
                             const ImageComparison& c, const std::optional<FitEstimate>& fit,
                             const std::vector<Candidate>* diagnosis,
                             std::optional<Convention> conventionAssumed)
{
    QJsonObject pixels{{"total", static_cast<qint64>(c.total())},
                       {"differ", static_cast<qint64>(c.differing())}};
    for (int k = 1; k < kImageVerdicts; ++k)
        pixels[imageVerdictKey(static_cast<ImageVerdict>(k))] = static_cast<qint64>(c.counts[k]);
    QJsonObject summary{{"reference", reference},
                        {"image", image},
                        {"window", QJsonArray{c.width, c.height}},
                        {"identical", c.differing() == 0},
                        {"pixels", pixels},
                        {"their_background", rgbArray(c.theirBackground)},
                        {"rounding_tolerance", "one 8-bit level a channel"}};
    if (fit) {
        summary["fit_assumed"] = QJsonObject{
            {"scale", jsonNumber(fit->scale)},
            {"translation", QJsonArray{jsonNumber(fit->dx), jsonNumber(fit->dy)}},
            {"their_box", QJsonArray{fit->theirs.left(), fit->theirs.top(), fit->theirs.right(),
                                     fit->theirs.bottom()}},
            {"reference_box", QJsonArray{fit->reference.left(), fit->reference.top(),
                                         fit->reference.right(), fit->reference.bottom()}},
            {"note", "their drawing covers another box than the lecture's fit: compared with the "
                     "reference re-run with its fit scaled by 'scale' and moved by 'translation'"}};
    } else {
        summary["fit_assumed"] = QJsonValue();
    }
    summary["convention_assumed"] =
        conventionAssumed ? QJsonValue(QString::fromStdString(conventionName(*conventionAssumed)))
                          : QJsonValue();
    if (diagnosis) {
        QJsonArray ranked;
        for (size_t k = 0; k < diagnosis->size() && k < 5; ++k) {
            const Candidate& candidate = (*diagnosis)[k];
            QJsonArray names;
            for (const MistakeInfo& info : mistakeTable())
                if (has(candidate.mistakes, info.mistake))
                    names.append(QString::fromLatin1(info.name));
            ranked.append(QJsonObject{
                {"mistakes", names},
                {"explains", jsonNumber(std::round(candidate.explains() * 10000.0) / 10000.0)},
                {"explained_pixels", static_cast<qint64>(candidate.explained)},
                {"pixels_it_gets_wrong", static_cast<qint64>(candidate.broken)},
                {"advice", QString::fromStdString(mistakesAdvice(candidate.mistakes))}});
        }
        summary["diagnosis"] = ranked;
        // The best, when one is named (diagnosis.h's threshold), as the best= line says.
        summary["best"] = namesABest(*diagnosis) ? ranked[0].toObject()["mistakes"] : QJsonValue();
    }
    return QJsonDocument(summary).toJson(QJsonDocument::Indented);
}

} // namespace pipestep
