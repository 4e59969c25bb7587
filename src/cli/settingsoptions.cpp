// SPDX-License-Identifier: MIT
#include "settingsoptions.h"

#include "numbertext.h"
#include "runlimits.h"
#include "settingsjson.h"
#include "textlines.h"

namespace pipestep {

namespace {

bool number(const QString& text, const QString& what, double& value, QString& error)
{
    const QByteArray bytes = text.trimmed().toUtf8();
    std::string why;
    if (!parseNumber(std::string_view(bytes.constData(), bytes.size()), value, why)) {
        error = QStringLiteral("%1: %2").arg(what, QString::fromStdString(why));
        return false;
    }
    return true;
}

// A value outside the limits every setting has (core's), named by its option.
bool within(const std::optional<std::string>& problem, const QString& what, QString& error)
{
    if (!problem)
        return true;
    error = QStringLiteral("%1: %2").arg(what, QString::fromStdString(*problem));
    return false;
}

// A light level as a number, or as the course GUI's sliders give it, N/255 (128/255).
bool level(const QString& text, const QString& what, double& value, QString& error)
{
    const qsizetype slash = text.indexOf('/');
    if (slash < 0)
        return number(text, what, value, error);
    if (text.mid(slash + 1).trimmed() != QLatin1String("255")) {
        error = QStringLiteral("%1: a level as a fraction is N/255, as the course's sliders give "
                               "it (128/255), got '%2'")
                    .arg(what, text.trimmed());
        return false;
    }
    if (!number(text.left(slash), what, value, error))
        return false;
    value /= 255.0;
    return true;
}

// Three numbers X,Y,Z; with `levels`, each may be N/255 too.
bool triple(const QString& text, const QString& what, glm::dvec3& value, QString& error,
            bool levels = false)
{
    const QStringList parts = text.split(',');
    if (parts.size() != 3) {
        error = QStringLiteral("%1 needs three numbers X,Y,Z, got '%2'").arg(what, text);
        return false;
    }
    for (int i = 0; i < 3; ++i)
        if (!(levels ? level(parts[i], what, value[i], error)
                     : number(parts[i], what, value[i], error)))
            return false;
    return true;
}

bool operation(const QString& text, Operation& op, QString& error)
{
    const QString what = QStringLiteral("--op %1").arg(text);
    const int colon = text.indexOf(':');
    const QString kind = text.left(colon);
    const QString value = colon < 0 ? QString() : text.mid(colon + 1);
    if (const auto k = operationFromName(kind.toStdString())) {
        op.kind = *k;
        const bool read = op.isRotation() ? number(value, what, op.degrees, error)
                                          : triple(value, what, op.amount, error);
        return read && within(operationProblem(op), what, error);
    }
    error = QStringLiteral("%1: the operation must be translate:X,Y,Z, scale:X,Y,Z, "
                           "rotate-x:DEG, rotate-y:DEG or rotate-z:DEG")
                .arg(what);
    return false;
}

bool light(const QString& text, Light& light, QString& error)
{
    const QString what = QStringLiteral("--light %1").arg(text);
    const QStringList parts = text.split(':');
    if (parts.size() > 2) {
        error = QStringLiteral("%1: write X,Y,Z or X,Y,Z:R,G,B").arg(what);
        return false;
    }
    if (!triple(parts[0], what, light.direction, error))
        return false;
    light.intensity = glm::dvec3(1.0);
    if (parts.size() == 2 && !triple(parts[1], what, light.intensity, error, true))
        return false;
    return within(lightProblem(light), what, error);
}

} // namespace

void SettingsOptions::addTo(QCommandLineParser& parser)
{
    parser.addOptions({
        {"settings",
         "Start from the settings in FILE: a snapshot's manifest.json or a settings object as "
         "lessons write it; the options given with it change it.",
         "FILE"},
        {"size", "Window size (default 600x600).", "WxH"},
        {"rotate-x", "View rotation about x (pitch) in degrees; turns polygons and lights.", "DEG"},
        {"rotate-y", "View rotation about y (yaw) in degrees; turns polygons and lights.", "DEG"},
        {"op",
         "A model operation, repeatable, applied in the order given: translate:X,Y,Z, "
         "scale:X,Y,Z, rotate-x:DEG, rotate-y:DEG or rotate-z:DEG.",
         "OP"},
        {"light",
         "A light direction (towards the light) and its intensity per channel (a number, or "
         "N/255), repeatable; replaces the scene's lights.",
         "X,Y,Z[:R,G,B]"},
        {"ambient",
         "Ambient light per channel, 0-1 or N/255 as the course's sliders give it "
         "(128/255,128/255,128/255); default 0.5,0.5,0.5.",
         "R,G,B"},
        {"no-fit", "Do not scale and centre the scene to the window."},
        {"shading", "flat (default), gouraud or phong.", "MODE"},
        {"convention",
         "pixel-centres (default: sample at pixel centres, round colours) or comp261 (the "
         "assignment's: sample at whole x and y, truncate colours).",
         "NAME"},
        {"specular",
         "Shiny surfaces: a highlight of strength KS (0-1) and exponent P (1 or more, larger "
         "for a sharper highlight), Phong's reflection model. Default off (matte).",
         "KS,P"},
        {"mistake",
         "Run with a classic mistake on purpose, repeatable (see the README): " + mistakeNames() +
             ".",
         "NAME"},
    });
}

void SettingsOptions::addColormap(QCommandLineParser& parser)
{
    parser.addOption(
        {"colormap", "Depth heatmap colours: viridis (default), cividis or grey.", "NAME"});
}

bool SettingsOptions::readColormap(const QCommandLineParser& parser, Colormap& colormap,
                                   QString& error)
{
    if (!parser.isSet("colormap"))
        return true;
    const auto named = colormapFromName(parser.value("colormap"));
    if (!named) {
        error = QStringLiteral("--colormap must be viridis, cividis or grey, got '%1'")
                    .arg(parser.value("colormap"));
        return false;
    }
    colormap = *named;
    return true;
}

void SettingsOptions::addTraceLimit(QCommandLineParser& parser)
{
    parser.addOption({"trace-limit",
                      "The most memory a run's trace may take, in MB (default a quarter of the "
                      "machine's memory); a larger run is refused before it starts.",
                      "MB"});
}

bool SettingsOptions::readTraceLimit(const QCommandLineParser& parser, RunLimits& limits,
                                     QString& error)
{
    limits = defaultRunLimits();
    return !parser.isSet("trace-limit") ||
           pipestep::readTraceLimit(parser.value("trace-limit"), limits, error);
}

bool SettingsOptions::readSize(const QString& text, int& width, int& height, QString& error)
{
    const QStringList parts = text.toLower().split('x');
    long long side[2] = {0, 0};
    for (int i = 0; i < 2 && parts.size() == 2; ++i) {
        const NumberProblem problem = readWholeNumber(parts[i].trimmed().toStdString(), side[i]);
        if (problem == NumberProblem::TooLarge)
            side[i] = maxWindowSide + 1LL; // too large either way: said so below
        else if (problem != NumberProblem::None)
            side[i] = -1;
    }
    if (parts.size() != 2 || side[0] < 0 || side[1] < 0) {
        error = QStringLiteral("--size must be WxH, like 800x600, got '%1'").arg(text);
        return false;
    }
    if (!within(windowSizeProblem(side[0], side[1]), QStringLiteral("--size %1").arg(text), error))
        return false;
    width = static_cast<int>(side[0]);
    height = static_cast<int>(side[1]);
    return true;
}

bool SettingsOptions::read(const QCommandLineParser& parser, Settings& settings,
                           QString& error) const
{
    if (parser.isSet("settings") && !readSettingsFile(parser.value("settings"), settings, error))
        return false;
    if (parser.isSet("size") &&
        !readSize(parser.value("size"), settings.width, settings.height, error))
        return false;
    if (parser.isSet("rotate-x") &&
        (!number(parser.value("rotate-x"), "--rotate-x", settings.viewPitchDegrees, error) ||
         !within(degreesProblem(settings.viewPitchDegrees), "--rotate-x", error)))
        return false;
    if (parser.isSet("rotate-y") &&
        (!number(parser.value("rotate-y"), "--rotate-y", settings.viewYawDegrees, error) ||
         !within(degreesProblem(settings.viewYawDegrees), "--rotate-y", error)))
        return false;
    for (const QString& text : parser.values("op")) {
        Operation op;
        if (!operation(text, op, error))
            return false;
        settings.operations.push_back(op);
    }
    if (parser.isSet("light")) {
        std::vector<Light> lights;
        for (const QString& text : parser.values("light")) {
            Light l;
            if (!light(text, l, error))
                return false;
            lights.push_back(l);
        }
        settings.lights = lights;
    }
    if (parser.isSet("ambient")) {
        const QString what = QStringLiteral("--ambient %1").arg(parser.value("ambient"));
        if (!triple(parser.value("ambient"), what, settings.ambient, error, true) ||
            !within(ambientProblem(settings.ambient), what, error))
            return false;
    }
    if (parser.isSet("no-fit"))
        settings.fit = false;
    if (parser.isSet("convention")) {
        const auto convention = conventionFromName(parser.value("convention").toStdString());
        if (!convention) {
            error = QStringLiteral("--convention must be pixel-centres or comp261, got '%1'")
                        .arg(parser.value("convention"));
            return false;
        }
        // Without --ambient the convention's default goes with it.
        if (parser.isSet("ambient"))
            settings.convention = *convention;
        else
            setConvention(settings, *convention);
    }
    if (parser.isSet("shading")) {
        const auto shading = shadingFromName(parser.value("shading").toStdString());
        if (!shading) {
            error = QStringLiteral("--shading must be flat, gouraud or phong, got '%1'")
                        .arg(parser.value("shading"));
            return false;
        }
        settings.shading = *shading;
    }
    if (parser.isSet("specular")) {
        const QString text = parser.value("specular");
        const QString what = QStringLiteral("--specular %1").arg(text);
        const QStringList parts = text.split(',');
        if (parts.size() != 2) {
            error = QStringLiteral("%1 needs two numbers KS,P (strength and exponent)").arg(what);
            return false;
        }
        if (!number(parts[0], what, settings.specular.strength, error) ||
            !number(parts[1], what, settings.specular.exponent, error) ||
            !within(specularStrengthProblem(settings.specular.strength), what, error) ||
            !within(specularExponentProblem(settings.specular.exponent), what, error))
            return false;
    }
    if (parser.isSet("mistake") && !readMistakes(parser, settings.mistakes, error))
        return false;
    return true;
}

bool SettingsOptions::readMistakes(const QCommandLineParser& parser, Mistakes& mistakes,
                                   QString& error)
{
    if (!parser.isSet("mistake"))
        return true;
    mistakes = 0;
    for (const QString& name : parser.values("mistake")) {
        const auto m = mistakeNamed(name.toStdString());
        if (!m) {
            error = QStringLiteral("--mistake %1: not a mistake PipeStep makes on purpose "
                                   "(it makes %2)")
                        .arg(name, mistakeNames());
            return false;
        }
        mistakes |= mistakeBit(*m);
    }
    return true;
}

QString SettingsOptions::mistakeNames()
{
    QStringList all;
    for (const MistakeInfo& info : mistakeTable())
        all << info.name;
    return all.join(", ");
}

} // namespace pipestep
