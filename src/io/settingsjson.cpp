// SPDX-License-Identifier: MIT
#include "settingsjson.h"

#include "exportjson.h"
#include "regularfile.h"
#include "settingsreader.h"

#include <QJsonArray>
#include <QJsonDocument>

#include <cmath>

namespace pipestep {

namespace {

QJsonArray vector3(glm::dvec3 v)
{
    return {jsonNumber(v.x), jsonNumber(v.y), jsonNumber(v.z)};
}

} // namespace

QJsonObject settingsJson(const Settings& s)
{
    QJsonArray operations;
    for (const Operation& op : s.operations) {
        QJsonObject o{{"operation", QString::fromStdString(operationName(op.kind))}};
        if (op.isRotation()) {
            o["degrees"] = jsonNumber(op.degrees);
        } else {
            o["x"] = jsonNumber(op.amount.x);
            o["y"] = jsonNumber(op.amount.y);
            o["z"] = jsonNumber(op.amount.z);
        }
        operations.append(o);
    }
    QJsonObject o{{"size", QJsonArray{s.width, s.height}},
                  {"operations", operations},
                  {"view", QJsonObject{{"rotate_x_degrees", jsonNumber(s.viewPitchDegrees)},
                                       {"rotate_y_degrees", jsonNumber(s.viewYawDegrees)}}},
                  {"ambient", vector3(s.ambient)},
                  {"fit", s.fit},
                  {"shading", QString::fromStdString(shadingName(s.shading))}};
    if (s.lights) {
        QJsonArray lights;
        for (const Light& light : *s.lights)
            lights.append(QJsonObject{{"direction", vector3(light.direction)},
                                      {"intensity", vector3(light.intensity)}});
        o["lights"] = lights;
    }
    if (s.specular.on()) // matte surfaces, the lecture's, say nothing of it
        o["specular"] = QJsonObject{{"strength", jsonNumber(s.specular.strength)},
                                    {"exponent", jsonNumber(s.specular.exponent)}};
    if (s.convention != Convention::PixelCentres) // the lecture's says nothing of it
        o["convention"] = QString::fromStdString(conventionName(s.convention));
    if (s.mistakes) { // the lecture's pipeline says nothing of them
        QJsonArray names;
        for (const MistakeInfo& info : mistakeTable())
            if (has(s.mistakes, info.mistake))
                names.append(QString::fromLatin1(info.name));
        o["mistakes"] = names;
    }
    return o;
}

bool readSettingsFile(const QString& path, Settings& settings, QString& error)
{
    QByteArray bytes;
    QString why;
    if (!readRegularFile(path, 1 << 20, bytes, why)) {
        error = QStringLiteral("%1: %2").arg(path, why);
        return false;
    }
    ReadError read;
    if (!readSettingsText(std::string_view(bytes.constData(), static_cast<size_t>(bytes.size())),
                          path.toStdString(), settings, read)) {
        error = QStringLiteral("%1:%2: %3")
                    .arg(path)
                    .arg(read.line)
                    .arg(QString::fromStdString(read.what));
        return false;
    }
    return true;
}

} // namespace pipestep
