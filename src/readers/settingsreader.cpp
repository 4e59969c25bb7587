// SPDX-License-Identifier: MIT
#include "settingsreader.h"

#include "numbertext.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <vector>

namespace pipestep {

namespace {

std::string joined(const std::vector<std::string>& names)
{
    std::string all;
    for (const std::string& name : names)
        all += (all.empty() ? "" : ", ") + name;
    return all;
}

// The reader of one settings object: each helper says what is wrong, with the field's name
// and line.
class SettingsReader {
public:
    std::optional<SettingsProblem> problem;

    bool fail(const std::string& field, int line, const std::string& what)
    {
        problem = SettingsProblem{field, what, line};
        return false;
    }
    bool number(const JsonValue* v, double& out, const std::string& field, int line,
                const std::string& what)
    {
        if (!v || !v->isNumber() || !std::isfinite(v->number))
            return fail(field, v ? v->line : line, what + " must be a number");
        out = v->number;
        return true;
    }
    // A light level: a number, or as the course GUI's sliders give it, "N/255" ("128/255").
    bool level(const JsonValue* v, double& out, const std::string& field, int line,
               const std::string& what)
    {
        if (!v || !v->isString())
            return number(v, out, field, line, what);
        const std::string_view text = v->text;
        const size_t slash = text.find('/');
        double n = 0.0;
        if (slash == std::string_view::npos || text.substr(slash + 1) != "255" ||
            readNumber(text.substr(0, slash), n) != NumberProblem::None || !std::isfinite(n))
            return fail(field, v->line,
                        what +
                            " must be a number, or N/255 as the course's sliders give it "
                            "(\"128/255\"), not \"" +
                            std::string(text) + "\"");
        out = n / 255.0;
        return true;
    }
    bool vector3(const JsonValue* v, glm::dvec3& out, const std::string& field, int line,
                 const std::string& what, bool levels = false)
    {
        if (!v || !v->isArray() || v->items.size() != 3)
            return fail(field, v ? v->line : line, what + " must be three numbers [x, y, z]");
        for (int i = 0; i < 3; ++i)
            if (!(levels ? level(&v->items[i], out[i], field, v->line, what)
                         : number(&v->items[i], out[i], field, v->line, what)))
                return false;
        return true;
    }
    bool size(const JsonValue& v, Settings& s)
    {
        const bool pair = v.isArray() && v.items.size() == 2;
        const double w = pair && v.items[0].isNumber() ? v.items[0].number : 0.5;
        const double h = pair && v.items[1].isNumber() ? v.items[1].number : 0.5;
        if (w != std::floor(w) || h != std::floor(h))
            return fail("size", v.line, "size must be [width, height], whole numbers");
        // Out of an int's range either way: the limits say so.
        s.width = std::abs(w) < 1e9 ? static_cast<int>(w) : -1;
        s.height = std::abs(h) < 1e9 ? static_cast<int>(h) : -1;
        return true;
    }
    bool operation(const JsonValue& op, const std::string& field, Operation& operation)
    {
        const std::string kind = op.string("operation");
        const auto named = operationFromName(kind);
        if (!op.isObject() || !named)
            return fail(field, op.line,
                        "an operation must be translate, scale, rotate-x, rotate-y or rotate-z, "
                        "not '" +
                            kind + "'");
        operation.kind = *named;
        if (operation.isRotation())
            return number(op.find("degrees"), operation.degrees, field, op.line, kind + " degrees");
        for (int i = 0; i < 3; ++i)
            if (!number(op.find(std::string(1, "xyz"[i])), operation.amount[i], field, op.line,
                        kind + " x, y and z"))
                return false;
        return true;
    }
    bool light(const JsonValue& o, const std::string& field, Light& light)
    {
        light.intensity = glm::dvec3(1.0);
        return vector3(o.find("direction"), light.direction, field, o.line,
                       "a light's direction") &&
               (!o.contains("intensity") || vector3(o.find("intensity"), light.intensity, field,
                                                    o.line, "a light's intensity", true));
    }
    bool mistakes(const JsonValue& v, Settings& s)
    {
        // Mistakes on purpose, by name: ["rounded-spans"]; a list given replaces the one
        // before, and [] is none.
        std::vector<std::string> all;
        for (const MistakeInfo& info : mistakeTable())
            all.push_back(info.name);
        if (!v.isArray())
            return fail("mistakes", v.line,
                        "mistakes must be a list of names (" + joined(all) + ")");
        s.mistakes = 0;
        for (const JsonValue& name : v.items) {
            const auto m = name.isString() ? mistakeNamed(name.text) : std::nullopt;
            if (!m)
                return fail("mistakes", name.line,
                            "'" + (name.isString() ? name.text : std::string("?")) +
                                "' is not a mistake PipeStep makes on purpose (it makes " +
                                joined(all) + ")");
            s.mistakes |= mistakeBit(*m);
        }
        return true;
    }
    bool view(const JsonValue& view, Settings& s)
    {
        for (const JsonValue::Member& m : view.members)
            if (m.key != "rotate_x_degrees" && m.key != "rotate_y_degrees")
                return fail("view." + m.key, m.keyLine,
                            "the view has rotate_x_degrees and rotate_y_degrees, not '" + m.key +
                                "'");
        if (view.contains("rotate_x_degrees") &&
            !number(view.find("rotate_x_degrees"), s.viewPitchDegrees, "view.rotate_x_degrees",
                    view.line, "rotate_x_degrees"))
            return false;
        return !view.contains("rotate_y_degrees") ||
               number(view.find("rotate_y_degrees"), s.viewYawDegrees, "view.rotate_y_degrees",
                      view.line, "rotate_y_degrees");
    }
    bool specular(const JsonValue& specular, Settings& s)
    {
        if (!specular.isObject())
            return fail("specular", specular.line,
                        "specular must be {\"strength\": KS, \"exponent\": P}");
        for (const JsonValue::Member& m : specular.members)
            if (m.key != "strength" && m.key != "exponent")
                return fail("specular." + m.key, m.keyLine,
                            "specular has strength and exponent, not '" + m.key + "'");
        if (specular.contains("strength") &&
            !number(specular.find("strength"), s.specular.strength, "specular.strength",
                    specular.line, "the highlight's strength"))
            return false;
        return !specular.contains("exponent") ||
               number(specular.find("exponent"), s.specular.exponent, "specular.exponent",
                      specular.line, "the highlight's exponent");
    }
    bool read(const JsonValue& o, Settings& s)
    {
        static const std::vector<std::string> known = {
            "size", "operations", "view",     "lights",   "ambient",
            "fit",  "shading",    "specular", "mistakes", "convention"};
        for (const JsonValue::Member& m : o.members)
            if (std::find(known.begin(), known.end(), m.key) == known.end())
                return fail(m.key, m.keyLine,
                            "settings has no field '" + m.key + "' (it has " + joined(known) + ")");
        if (const JsonValue* v = o.find("size"); v && !size(*v, s))
            return false;
        if (const JsonValue* v = o.find("mistakes"); v && !mistakes(*v, s))
            return false;
        if (const JsonValue* v = o.find("operations")) {
            if (!v->isArray())
                return fail("operations", v->line, "operations must be a list");
            s.operations.clear(); // a list given replaces the one before
            for (size_t i = 0; i < v->items.size(); ++i) {
                Operation op;
                if (!operation(v->items[i], "operations[" + std::to_string(i + 1) + "]", op))
                    return false;
                s.operations.push_back(op);
            }
        }
        if (const JsonValue* v = o.find("view"); v && !view(*v, s))
            return false;
        if (const JsonValue* v = o.find("lights")) {
            if (!v->isArray())
                return fail("lights", v->line, "lights must be a list");
            std::vector<Light> lights;
            for (size_t i = 0; i < v->items.size(); ++i) {
                Light l;
                if (!light(v->items[i], "lights[" + std::to_string(i + 1) + "]", l))
                    return false;
                lights.push_back(l);
            }
            s.lights = lights;
        }
        if (o.contains("ambient") &&
            !vector3(o.find("ambient"), s.ambient, "ambient", o.line, "ambient", true))
            return false;
        if (const JsonValue* v = o.find("fit")) {
            if (!v->isBoolean())
                return fail("fit", v->line, "fit must be true or false");
            s.fit = v->boolean;
        }
        if (const JsonValue* v = o.find("convention")) {
            const auto convention = conventionFromName(v->isString() ? v->text : "");
            if (!convention)
                return fail("convention", v->line, "convention must be pixel-centres or comp261");
            // Without an ambient of its own the convention's default goes with it.
            if (o.contains("ambient"))
                s.convention = *convention;
            else
                setConvention(s, *convention);
        }
        if (const JsonValue* v = o.find("shading")) {
            const auto shading = shadingFromName(v->isString() ? v->text : "");
            if (!shading)
                return fail("shading", v->line, "shading must be flat, gouraud or phong");
            s.shading = *shading;
        }
        return !o.contains("specular") || specular(*o.find("specular"), s);
    }
};

// The line of a field as validate() names it ("lights[2]", "view.rotate_x_degrees").
int fieldLine(const JsonValue& o, const std::string& field)
{
    const size_t end = field.find_first_of("[.");
    const std::string key = field.substr(0, end);
    const JsonValue* v = o.find(key);
    if (!v)
        return o.line;
    if (end != std::string::npos && field[end] == '[' && v->isArray()) {
        const size_t index = static_cast<size_t>(std::atoi(field.c_str() + end + 1));
        if (index >= 1 && index <= v->items.size())
            return v->items[index - 1].line;
    }
    return o.keyLine(key, o.line);
}

} // namespace

std::optional<SettingsProblem> readSettingsJson(const JsonValue& object, Settings& settings)
{
    if (!object.isObject())
        return SettingsProblem{"settings", "settings must be a JSON object", object.line};
    SettingsReader reader;
    Settings read = settings;
    if (!reader.read(object, read))
        return reader.problem;
    if (auto problem = validate(read)) {
        problem->line = fieldLine(object, problem->field);
        return problem;
    }
    settings = read;
    return std::nullopt;
}

bool readSettingsText(std::string_view text, const std::string& file, Settings& settings,
                      ReadError& error)
{
    JsonValue root;
    if (!parseJson(text, file, root, error))
        return false;
    if (!root.isObject()) {
        error = {file, root.line, "not a JSON object of settings (another JSON value)"};
        return false;
    }
    // A manifest holds its settings under "settings" beside what the snapshot shows.
    const JsonValue* object = &root;
    if (root.contains("generator") && root.find("settings") && root.find("settings")->isObject())
        object = root.find("settings");
    if (const auto problem = readSettingsJson(*object, settings)) {
        error = {file, problem->line, problem->field + ": " + problem->what};
        return false;
    }
    return true;
}

} // namespace pipestep
