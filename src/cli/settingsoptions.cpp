#include "settingsoptions.h"

#include "textlines.h"

namespace pipestep {

namespace {

bool number(const QString& text, const QString& what, float& value, QString& error)
{
    const QByteArray bytes = text.trimmed().toUtf8();
    double parsed;
    QString why;
    if (!parseNumber(std::string_view(bytes.constData(), bytes.size()), parsed, why)) {
        error = QStringLiteral("%1: %2").arg(what, why);
        return false;
    }
    value = static_cast<float>(parsed);
    return true;
}

bool triple(const QString& text, const QString& what, glm::vec3& value, QString& error)
{
    const QStringList parts = text.split(',');
    if (parts.size() != 3) {
        error = QStringLiteral("%1 needs three numbers X,Y,Z, got '%2'").arg(what, text);
        return false;
    }
    for (int i = 0; i < 3; ++i)
        if (!number(parts[i], what, value[i], error))
            return false;
    return true;
}

bool operation(const QString& text, Operation& op, QString& error)
{
    const QString what = QStringLiteral("--op %1").arg(text);
    const int colon = text.indexOf(':');
    const QString kind = text.left(colon);
    const QString value = colon < 0 ? QString() : text.mid(colon + 1);
    for (OperationKind k : {OperationKind::Translate, OperationKind::Scale, OperationKind::RotateX,
                            OperationKind::RotateY, OperationKind::RotateZ}) {
        if (kind != QString::fromStdString(operationName(k)))
            continue;
        op.kind = k;
        if (k == OperationKind::Translate || k == OperationKind::Scale)
            return triple(value, what, op.amount, error);
        return number(value, what, op.degrees, error);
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
    if (light.direction == glm::vec3(0.0f)) {
        error = QStringLiteral("%1: the direction (0, 0, 0) points nowhere").arg(what);
        return false;
    }
    light.intensity = glm::vec3(1.0f);
    if (parts.size() == 2) {
        if (!triple(parts[1], what, light.intensity, error))
            return false;
        if (light.intensity.r < 0 || light.intensity.g < 0 || light.intensity.b < 0) {
            error = QStringLiteral("%1: an intensity cannot be negative").arg(what);
            return false;
        }
    }
    return true;
}

} // namespace

void SettingsOptions::addTo(QCommandLineParser& parser)
{
    parser.addOptions({
        {"size", "Window size (default 600x600).", "WxH"},
        {"rotate-x", "View rotation about x (pitch) in degrees; turns polygons and lights.", "DEG"},
        {"rotate-y", "View rotation about y (yaw) in degrees; turns polygons and lights.", "DEG"},
        {"op",
         "A model operation, repeatable, applied in the order given: translate:X,Y,Z, "
         "scale:X,Y,Z, rotate-x:DEG, rotate-y:DEG or rotate-z:DEG.",
         "OP"},
        {"light",
         "A light direction (towards the light) and its intensity per channel, repeatable; "
         "replaces the scene's lights.",
         "X,Y,Z[:R,G,B]"},
        {"ambient", "Ambient light per channel, 0-1 (default 0.5,0.5,0.5).", "R,G,B"},
        {"no-fit", "Do not scale and centre the scene to the window."},
        {"shading", "flat (default), gouraud or phong.", "MODE"},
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

bool SettingsOptions::readSize(const QString& text, int& width, int& height, QString& error)
{
    const QStringList parts = text.toLower().split('x');
    bool okW = false, okH = false;
    if (parts.size() == 2) {
        width = parts[0].toInt(&okW);
        height = parts[1].toInt(&okH);
    }
    if (!okW || !okH) {
        error = QStringLiteral("--size must be WxH, like 800x600, got '%1'").arg(text);
        return false;
    }
    if (width < 1 || height < 1 || width > maxWindowSide || height > maxWindowSide ||
        static_cast<qint64>(width) * height > qint64(8192) * 8192) {
        error = QStringLiteral("--size %1 is not a window size: each side 1 to %2, at most "
                               "8192x8192 pixels in all")
                    .arg(text)
                    .arg(maxWindowSide);
        return false;
    }
    return true;
}

bool SettingsOptions::read(const QCommandLineParser& parser, Settings& settings,
                           QString& error) const
{
    if (parser.isSet("size") &&
        !readSize(parser.value("size"), settings.width, settings.height, error))
        return false;
    if (parser.isSet("rotate-x") &&
        !number(parser.value("rotate-x"), "--rotate-x", settings.viewPitchDegrees, error))
        return false;
    if (parser.isSet("rotate-y") &&
        !number(parser.value("rotate-y"), "--rotate-y", settings.viewYawDegrees, error))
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
        if (!triple(parser.value("ambient"), "--ambient", settings.ambient, error))
            return false;
        for (int c = 0; c < 3; ++c)
            if (settings.ambient[c] < 0 || settings.ambient[c] > 1) {
                error = QStringLiteral("--ambient %1: each channel is 0-1")
                            .arg(parser.value("ambient"));
                return false;
            }
    }
    settings.fit = !parser.isSet("no-fit");
    if (parser.isSet("shading")) {
        const auto shading = shadingFromName(parser.value("shading").toStdString());
        if (!shading) {
            error = QStringLiteral("--shading must be flat, gouraud or phong, got '%1'")
                        .arg(parser.value("shading"));
            return false;
        }
        settings.shading = *shading;
    }
    return true;
}

} // namespace pipestep
