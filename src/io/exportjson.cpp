// SPDX-License-Identifier: MIT
#include "exportjson.h"

#include "cursor.h"
#include "numbertext.h"
#include "settingsjson.h"
#include "transforms.h"

#include <QCoreApplication>
#include <QJsonDocument>
#include <QJsonObject>
#include <QRegularExpression>

namespace pipestep {

double jsonNumber(double value)
{
    return value == 0.0 ? 0.0 : value; // no -0
}

double jsonNumber(float value)
{
    double shortest = 0;
    readNumber(numberText(value), shortest);
    return shortest;
}

namespace {

QJsonArray vector3(glm::dvec3 v)
{
    return {jsonNumber(v.x), jsonNumber(v.y), jsonNumber(v.z)};
}

QJsonObject operationJson(const Operation& op)
{
    QJsonObject o{{"operation", QString::fromStdString(operationName(op.kind))},
                  {"text", QString::fromStdString(operationText(op))}};
    if (op.kind == OperationKind::Translate || op.kind == OperationKind::Scale) {
        o["x"] = jsonNumber(op.amount.x);
        o["y"] = jsonNumber(op.amount.y);
        o["z"] = jsonNumber(op.amount.z);
    } else {
        o["degrees"] = jsonNumber(op.degrees);
    }
    return o;
}

// The polygons, and how many of each status once the Cull step has decided them.
QJsonObject countsJson(const Trace& trace, bool culled)
{
    auto count = [&](PolygonStatus s) {
        return culled ? QJsonValue(trace.statusCount(s)) : QJsonValue();
    };
    return {{"polygons", trace.polygonCount()},
            {"visible", count(PolygonStatus::Visible)},
            {"culled", count(PolygonStatus::Culled)},
            {"degenerate", count(PolygonStatus::Degenerate)},
            {"clipped", count(PolygonStatus::Clipped)}};
}

} // namespace

QJsonArray matrixRows(const glm::dmat4& m)
{
    QJsonArray rows;
    for (int r = 0; r < 4; ++r)
        rows.append(QJsonArray{jsonNumber(mathsEntry(m, r, 0)), jsonNumber(mathsEntry(m, r, 1)),
                               jsonNumber(mathsEntry(m, r, 2)), jsonNumber(mathsEntry(m, r, 3))});
    return rows;
}

// Indented JSON, but an array of plain numbers on one line, so a matrix reads row by row.
QByteArray readableJson(const QJsonObject& root)
{
    static const QRegularExpression numbers(QStringLiteral(R"(\[\s*([-+0-9.eE,\s]*?)\s*\])"));
    static const QRegularExpression space(QStringLiteral(R"(,\s+)"));
    QString text = QString::fromUtf8(QJsonDocument(root).toJson(QJsonDocument::Indented));
    QString out;
    qsizetype last = 0;
    for (auto it = numbers.globalMatch(text); it.hasNext();) {
        const auto match = it.next();
        out += text.mid(last, match.capturedStart() - last);
        out += '[' + match.captured(1).replace(space, QStringLiteral(", ")) + ']';
        last = match.capturedEnd();
    }
    out += text.mid(last);
    return out.toUtf8();
}

QByteArray matrixJson(const Trace& trace, int64_t step)
{
    const Settings& s = trace.settings;
    const bool transformed = Cursor::transformedAt(step), fitted = Cursor::fittedAt(step);
    auto known = [](bool known, const glm::dmat4& m) {
        return known ? QJsonValue(matrixRows(m)) : QJsonValue();
    };
    QJsonArray operations;
    for (size_t i = 0; i < s.operations.size(); ++i) {
        QJsonObject o = operationJson(s.operations[i]);
        o["matrix"] = known(transformed, trace.operationMatrices[i]);
        operations.append(o);
    }
    const QJsonObject root{
        {"convention", "rows of the 4x4 in maths form: M (x, y, z, 1), translation in the last "
                       "column; combined = fit * view * op_n * ... * op_1"},
        {"operations", operations},
        {"view", QJsonObject{{"rotate_x_degrees", jsonNumber(s.viewPitchDegrees)},
                             {"rotate_y_degrees", jsonNumber(s.viewYawDegrees)},
                             {"formula", "Rx(rotate_x) * Ry(rotate_y)"},
                             {"matrix", known(transformed, trace.view)}}},
        {"fit", QJsonObject{{"enabled", s.fit}, {"matrix", known(fitted, trace.fit)}}},
        {"combined", known(fitted, trace.combined)}};
    return readableJson(root);
}

namespace {

// The withheld entry, and the values it names taken out of the manifest.
QJsonObject withheldJson(QJsonObject& root, const Trace& trace, const ManifestWithheld& kept)
{
    const AnswerGuard& guard = *kept.guard;
    QJsonArray values;
    if (guard.hidesMistakes()) {
        QJsonObject settings = root["settings"].toObject();
        settings["mistakes"] = QStringLiteral("withheld");
        root["settings"] = settings;
        values.append(QStringLiteral("settings.mistakes"));
    }
    if (guard.hidesCounts()) {
        root["counts"] = QJsonValue();
        values.append(QStringLiteral("counts"));
    }
    QJsonObject lights = root["lights_in_effect"].toObject();
    QJsonArray list = lights["lights"].toArray();
    for (int k = 0; k < trace.lightCount(); ++k)
        if (guard.hidesLight(k)) {
            QJsonObject light = list[k].toObject();
            light["direction_view"] = QJsonValue();
            list[k] = light;
            values.append(QStringLiteral("lights_in_effect.lights[%1].direction_view").arg(k));
        }
    lights["lights"] = list;
    root["lights_in_effect"] = lights;
    for (const auto& [x, y] : guard.hiddenPixels())
        values.append(
            QStringLiteral("pixel (%1, %2) in depth.npy (NaN) and owner.npy (-2)").arg(x).arg(y));
    if (!guard.ledgerCells().empty())
        values.append(QStringLiteral("polygons.csv cells written as ?"));
    QJsonArray questions;
    for (const std::string& question : guard.questions())
        questions.append(QString::fromStdString(question));
    return {{"questions", questions},
            {"files", QJsonArray::fromStringList(kept.files)},
            {"values", values},
            {"reproducible", false},
            {"why", QStringLiteral("Taken while a lesson's question was unanswered: what it asks "
                                   "is left out, so these files do not make the run again.")}};
}

} // namespace

QByteArray manifestJson(const Trace& trace, const SnapshotStep& at, const DepthRange& range,
                        const QString& colormap, const QStringList& files,
                        const ManifestWithheld& withheld)
{
    const Settings& s = trace.settings;
    QJsonArray lights;
    for (size_t k = 0; k < trace.lights.size(); ++k)
        lights.append(QJsonObject{{"direction", vector3(trace.lights[k].direction)},
                                  {"direction_view", vector3(trace.viewLights[k].direction)},
                                  {"intensity", vector3(trace.lights[k].intensity)}});
    QJsonObject step{
        {"index", static_cast<qint64>(at.index)},
        {"number", static_cast<qint64>(at.index + 1)}, // as the window counts, from 1
        {"count", static_cast<qint64>(trace.stepCount)},
        {"stage", QString::fromStdString(stageName(at.step.stage))},
        {"polygon", at.step.polygon >= 0 ? QJsonValue(at.step.polygon) : QJsonValue()},
        {"scanline", at.step.scanline >= 0 ? QJsonValue(at.step.scanline) : QJsonValue()},
        {"until_polygon", at.untilPolygon ? QJsonValue(*at.untilPolygon) : QJsonValue()}};
    const Scene& scene = *trace.scene;
    QJsonObject root{
        {"generator", QStringLiteral("PipeStep %1").arg(QCoreApplication::applicationVersion())},
        {"scene", QJsonObject{{"path", QString::fromStdString(scene.sourcePath)},
                              {"format", QString::fromStdString(scene.format)},
                              {"polygons", trace.polygonCount()},
                              {"vertices", static_cast<qint64>(scene.vertices.size())}}},
        // The settings in the form lessons and `render --settings` read: fed back, they
        // make this snapshot again.
        {"settings", settingsJson(s)},
        {"lights_in_effect",
         QJsonObject{{"from", s.lights ? "settings" : "scene"}, {"lights", lights}}},
        {"step", step},
        {"counts", countsJson(trace, Cursor::culledAt(at.index))},
        {"depth_range", range.empty || !Cursor::culledAt(at.index)
                            ? QJsonValue()
                            : QJsonValue(QJsonObject{{"near", jsonNumber(range.nearZ)},
                                                     {"far", jsonNumber(range.farZ)}})},
        {"heatmap_colormap", colormap},
        {"background", vector3(glm::dvec3(backgroundGrey))},
        {"files", QJsonArray::fromStringList(files)}};
    if (withheld.guard)
        root["withheld"] = withheldJson(root, trace, withheld);
    return readableJson(root);
}

} // namespace pipestep
