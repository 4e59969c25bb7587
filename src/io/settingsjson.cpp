// SPDX-License-Identifier: MIT
#include "settingsjson.h"

#include "exportjson.h"
#include "regularfile.h"

#include <QJsonArray>
#include <QJsonDocument>

#include <cmath>

namespace pipestep {

namespace {

QJsonArray vector3(glm::dvec3 v)
{
    return {jsonNumber(v.x), jsonNumber(v.y), jsonNumber(v.z)};
}

// The reader of one settings object: each helper says what is wrong, with the field's name.
class SettingsReader {
public:
    std::optional<SettingsProblem> problem;

    bool fail(const QString& field, const QString& what)
    {
        problem = SettingsProblem{field.toStdString(), what.toStdString()};
        return false;
    }
    bool number(const QJsonValue& v, double& out, const QString& field, const QString& what)
    {
        if (!v.isDouble() || !std::isfinite(v.toDouble()))
            return fail(field, QStringLiteral("%1 must be a number").arg(what));
        out = v.toDouble();
        return true;
    }
    bool vector3(const QJsonValue& v, glm::dvec3& out, const QString& field, const QString& what)
    {
        const QJsonArray a = v.toArray();
        if (!v.isArray() || a.size() != 3)
            return fail(field, QStringLiteral("%1 must be three numbers [x, y, z]").arg(what));
        for (int i = 0; i < 3; ++i)
            if (!number(a[i], out[i], field, what))
                return false;
        return true;
    }
    bool size(const QJsonValue& v, Settings& s)
    {
        const QJsonArray size = v.toArray();
        const double w = size.size() == 2 ? size[0].toDouble(0.5) : 0.5;
        const double h = size.size() == 2 ? size[1].toDouble(0.5) : 0.5;
        if (!v.isArray() || w != std::floor(w) || h != std::floor(h))
            return fail("size", QStringLiteral("size must be [width, height], whole numbers"));
        // Out of an int's range either way: the limits below say so.
        s.width = std::abs(w) < 1e9 ? static_cast<int>(w) : -1;
        s.height = std::abs(h) < 1e9 ? static_cast<int>(h) : -1;
        return true;
    }
    bool operation(const QJsonValue& v, const QString& field, Operation& operation)
    {
        const QJsonObject op = v.toObject();
        const QString kind = op["operation"].toString();
        const auto named = operationFromName(kind.toStdString());
        if (!named)
            return fail(field, QStringLiteral("an operation must be translate, scale, rotate-x, "
                                              "rotate-y or rotate-z, not '%1'")
                                   .arg(kind));
        operation.kind = *named;
        if (operation.isRotation())
            return number(op["degrees"], operation.degrees, field, kind + " degrees");
        for (int i = 0; i < 3; ++i)
            if (!number(op[QString(QChar("xyz"[i]))], operation.amount[i], field,
                        kind + " x, y and z"))
                return false;
        return true;
    }
    bool light(const QJsonValue& v, const QString& field, Light& light)
    {
        const QJsonObject o = v.toObject();
        light.intensity = glm::dvec3(1.0);
        return vector3(o["direction"], light.direction, field, "a light's direction") &&
               (!o.contains("intensity") ||
                vector3(o["intensity"], light.intensity, field, "a light's intensity"));
    }
    bool read(const QJsonObject& o, Settings& s)
    {
        static const QStringList known = {"size",     "operations", "view",    "lights",
                                          "ambient",  "fit",        "shading", "specular",
                                          "mistakes", "convention"};
        for (const QString& key : o.keys())
            if (!known.contains(key))
                return fail(key, QStringLiteral("settings has no field '%1' (it has %2)")
                                     .arg(key, known.join(", ")));
        if (o.contains("size") && !size(o["size"], s))
            return false;
        if (o.contains("mistakes")) {
            // Mistakes on purpose, by name: ["rounded-spans"]; a list given replaces the one
            // before, and [] is none.
            QStringList all;
            for (const MistakeInfo& info : mistakeTable())
                all << info.name;
            if (!o["mistakes"].isArray())
                return fail(
                    "mistakes",
                    QStringLiteral("mistakes must be a list of names (%1)").arg(all.join(", ")));
            s.mistakes = 0;
            for (const QJsonValue& name : o["mistakes"].toArray()) {
                const auto m = mistakeNamed(name.toString().toStdString());
                if (!name.isString() || !m)
                    return fail("mistakes",
                                QStringLiteral("'%1' is not a mistake PipeStep makes on purpose "
                                               "(it makes %2)")
                                    .arg(name.toVariant().toString(), all.join(", ")));
                s.mistakes |= mistakeBit(*m);
            }
        }
        if (o.contains("operations")) {
            if (!o["operations"].isArray())
                return fail("operations", QStringLiteral("operations must be a list"));
            s.operations.clear(); // a list given replaces the one before
            const QJsonArray list = o["operations"].toArray();
            for (qsizetype i = 0; i < list.size(); ++i) {
                Operation op;
                if (!operation(list[i], QStringLiteral("operations[%1]").arg(i + 1), op))
                    return false;
                s.operations.push_back(op);
            }
        }
        if (o.contains("view")) {
            const QJsonObject view = o["view"].toObject();
            for (const QString& key : view.keys())
                if (key != "rotate_x_degrees" && key != "rotate_y_degrees")
                    return fail("view." + key, QStringLiteral("the view has rotate_x_degrees and "
                                                              "rotate_y_degrees, not '%1'")
                                                   .arg(key));
            if (view.contains("rotate_x_degrees") &&
                !number(view["rotate_x_degrees"], s.viewPitchDegrees, "view.rotate_x_degrees",
                        "rotate_x_degrees"))
                return false;
            if (view.contains("rotate_y_degrees") &&
                !number(view["rotate_y_degrees"], s.viewYawDegrees, "view.rotate_y_degrees",
                        "rotate_y_degrees"))
                return false;
        }
        if (o.contains("lights")) {
            if (!o["lights"].isArray())
                return fail("lights", QStringLiteral("lights must be a list"));
            std::vector<Light> lights;
            const QJsonArray list = o["lights"].toArray();
            for (qsizetype i = 0; i < list.size(); ++i) {
                Light l;
                if (!light(list[i], QStringLiteral("lights[%1]").arg(i + 1), l))
                    return false;
                lights.push_back(l);
            }
            s.lights = lights;
        }
        if (o.contains("ambient") && !vector3(o["ambient"], s.ambient, "ambient", "ambient"))
            return false;
        if (o.contains("fit")) {
            if (!o["fit"].isBool())
                return fail("fit", QStringLiteral("fit must be true or false"));
            s.fit = o["fit"].toBool();
        }
        if (o.contains("convention")) {
            const auto convention = conventionFromName(o["convention"].toString().toStdString());
            if (!convention)
                return fail("convention",
                            QStringLiteral("convention must be pixel-centres or comp261"));
            s.convention = *convention;
        }
        if (o.contains("shading")) {
            const auto shading = shadingFromName(o["shading"].toString().toStdString());
            if (!shading)
                return fail("shading", QStringLiteral("shading must be flat, gouraud or phong"));
            s.shading = *shading;
        }
        if (o.contains("specular")) {
            const QJsonObject specular = o["specular"].toObject();
            if (!o["specular"].isObject())
                return fail("specular", QStringLiteral("specular must be {\"strength\": KS, "
                                                       "\"exponent\": P}"));
            for (const QString& key : specular.keys())
                if (key != "strength" && key != "exponent")
                    return fail(
                        "specular." + key,
                        QStringLiteral("specular has strength and exponent, not '%1'").arg(key));
            if (specular.contains("strength") &&
                !number(specular["strength"], s.specular.strength, "specular.strength",
                        "the highlight's strength"))
                return false;
            if (specular.contains("exponent") &&
                !number(specular["exponent"], s.specular.exponent, "specular.exponent",
                        "the highlight's exponent"))
                return false;
        }
        return true;
    }
};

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

std::optional<SettingsProblem> readSettingsJson(const QJsonObject& object, Settings& settings)
{
    SettingsReader reader;
    Settings read = settings;
    if (!reader.read(object, read))
        return reader.problem;
    if (auto problem = validate(read))
        return problem;
    settings = read;
    return std::nullopt;
}

bool readSettingsFile(const QString& path, Settings& settings, QString& error)
{
    QByteArray bytes;
    QString why;
    if (!readRegularFile(path, 1 << 20, bytes, why)) {
        error = QStringLiteral("%1: %2").arg(path, why);
        return false;
    }
    QJsonParseError parse;
    const QJsonDocument doc = QJsonDocument::fromJson(bytes, &parse);
    if (parse.error != QJsonParseError::NoError || !doc.isObject()) {
        error = QStringLiteral("%1: not a JSON object (%2)")
                    .arg(path, parse.error != QJsonParseError::NoError ? parse.errorString()
                                                                       : "another JSON value");
        return false;
    }
    // A manifest holds its settings under "settings" beside what the snapshot shows.
    QJsonObject object = doc.object();
    if (object.contains("generator") && object["settings"].isObject())
        object = object["settings"].toObject();
    if (const auto problem = readSettingsJson(object, settings)) {
        error = QStringLiteral("%1: %2: %3")
                    .arg(path, QString::fromStdString(problem->field),
                         QString::fromStdString(problem->what));
        return false;
    }
    return true;
}

} // namespace pipestep
