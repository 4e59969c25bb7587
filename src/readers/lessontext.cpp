// SPDX-License-Identifier: MIT
#include "lessontext.h"

#include "jsontree.h"
#include "numbertext.h"
#include "panelids.h"
#include "quantity.h"
#include "settingsreader.h"
#include "viewportview.h"

#include <algorithm>
#include <cmath>

namespace pipestep {

namespace {

std::string joined(const std::vector<std::string>& names, const char* between = ", ")
{
    std::string all;
    for (const std::string& name : names)
        all += (all.empty() ? "" : between) + name;
    return all;
}

// The views a lesson's step may show, by name.
std::vector<std::string> viewNames()
{
    std::vector<std::string> names;
    for (const ViewportViewInfo& info : viewportViews())
        if (info.everywhere)
            names.push_back(info.name);
    return names;
}

// Characters, not bytes, of UTF-8 text: what a page shows.
size_t characters(const std::string& text)
{
    return static_cast<size_t>(std::count_if(text.begin(), text.end(), [](char c) {
        return (static_cast<unsigned char>(c) & 0xC0) != 0x80;
    }));
}

class LessonParser {
public:
    LessonParser(const std::string& file, ReadError& error) : m_file(file), m_error(error) {}

    bool fail(int line, const std::string& what)
    {
        m_error = {m_file, line, what};
        return false;
    }

    bool number(const JsonValue* v, double& out, int line, const std::string& what)
    {
        if (!v || !v->isNumber() || !std::isfinite(v->number))
            return fail(line, what + " must be a number");
        out = v->number;
        return true;
    }
    bool integer(const JsonValue* v, int& out, int line, const std::string& what)
    {
        double d = 0.0;
        if (!number(v, d, line, what))
            return false;
        if (d != std::floor(d) || std::abs(d) > 1e9)
            return fail(line, what + " must be a whole number");
        out = static_cast<int>(d);
        return true;
    }
    // A string, or lines as an array of strings (easier to write in JSON), of at most `most`
    // characters.
    bool text(const JsonValue* v, std::string& out, int line, const std::string& what, size_t most)
    {
        if (v && v->isString()) {
            out = v->text;
        } else if (v && v->isArray()) {
            std::vector<std::string> lines;
            for (const JsonValue& l : v->items) {
                if (!l.isString())
                    return fail(line, what + " must be text or a list of lines");
                lines.push_back(l.text);
            }
            out = joined(lines, "\n");
        } else {
            return fail(line, what + " must be text or a list of lines");
        }
        if (characters(out) > most)
            return fail(line, what + " is " + std::to_string(characters(out)) +
                                  " characters long, more than a page shows (at most " +
                                  std::to_string(most) + ")");
        return true;
    }

    // Settings in their one JSON form (settingsreader.h); what is wrong names the field.
    bool settings(const JsonValue& v, Settings& s, int line)
    {
        if (!v.isObject())
            return fail(line, "settings must be a JSON object");
        const auto problem = readSettingsJson(v, s);
        if (!problem)
            return true;
        const std::string& field = problem->field;
        const std::string last =
            field.substr(field.rfind('.') == std::string::npos ? 0 : field.rfind('.') + 1);
        // A message that starts with the field's own name needs it only once.
        return fail(problem->line ? problem->line : line, problem->what.rfind(last, 0) == 0
                                                              ? problem->what
                                                              : field + ": " + problem->what);
    }

    bool quantity(const JsonValue& o, Quantity& q, int line)
    {
        const std::string name = o.string("name");
        const QuantityInfo* known = quantityNamed(name);
        if (!known) {
            std::vector<std::string> all;
            for (const QuantityInfo& info : quantityTable())
                all.push_back(info.name);
            return fail(line, "the quantity '" + name + "' is not one of: " + joined(all));
        }
        q.kind = known->kind;
        if (o.contains("component")) {
            const std::string c = o.string("component");
            if (c.size() != 1 || std::string("xyz").find(c) == std::string::npos)
                return fail(line, "component must be x, y or z");
            q.component = static_cast<int>(std::string("xyz").find(c));
        }
        // Every field the quantity needs.
        const std::vector<std::string> needs = fieldNames(known->fields);
        for (const std::string& field : needs) {
            const JsonValue* v = o.find(field);
            if (!v)
                return fail(line, "the quantity '" + name + "' needs " + joined(needs));
            if (field == "status") {
                q.status = o.string("status");
                continue;
            }
            if (field == "choices") {
                if (!v->isArray() || v->items.size() < 2 || v->items.size() > LessonLimits::choices)
                    return fail(line, "choices must be a list of two to " +
                                          std::to_string(LessonLimits::choices) +
                                          " mistakes on purpose");
                for (const JsonValue& n : v->items) {
                    const std::string choice = n.isString() ? n.text : std::string();
                    if (!mistakeNamed(choice))
                        return fail(line, "the choice '" + choice +
                                              "' is not a mistake PipeStep makes on purpose");
                    q.choices.push_back(choice);
                }
                continue;
            }
            int value;
            if (!integer(v, value, line, field))
                return false;
            *quantityFieldMember(q, field) = value;
        }
        return true;
    }

    // A step of the run, {"stage": ..., "polygon": ..., "scanline": ...}: a lesson step's "at",
    // a prompt's "reveal".
    bool place(const JsonValue* v, Step& out, int line, const std::string& what)
    {
        if (!v || !v->isObject())
            return fail(line, what + ": {\"stage\": ...}");
        const JsonValue& at = *v;
        const std::string stageName = at.string("stage");
        const auto stage = stageFromName(stageName);
        if (!stage)
            return fail(at.keyLine("stage", line),
                        "\"stage\" must be input, transform, fit, cull, shade, edge-list, "
                        "z-buffer or image, not '" +
                            stageName + "'");
        out = Step{};
        out.stage = *stage;
        const bool perPolygon =
            *stage == Stage::Shade || *stage == Stage::EdgeList || *stage == Stage::ZBuffer;
        if (perPolygon && !at.contains("polygon"))
            return fail(line, "the " + stageName + " stage is per polygon: give \"polygon\"");
        if (at.contains("polygon") &&
            !integer(at.find("polygon"), out.polygon, at.keyLine("polygon", line), "polygon"))
            return false;
        if (at.contains("scanline")) {
            const int scanlineLine = at.keyLine("scanline", line);
            if (*stage != Stage::ZBuffer)
                return fail(scanlineLine, "only the z-buffer stage has a scanline");
            if (!integer(at.find("scanline"), out.scanline, scanlineLine, "scanline"))
                return false;
        }
        if (!perPolygon) {
            out.polygon = -1;
            out.scanline = -1;
        }
        return true;
    }

    // "animate": {"to": {...}, "by": "scanline", "fps": 10, "view": "depth"}.
    bool animation(const JsonValue& step, LessonStep& s)
    {
        LessonAnimation a;
        a.line = step.keyLine("animate", s.line);
        const JsonValue& o = *step.find("animate");
        if (!o.isObject())
            return fail(a.line, "\"animate\" is {\"to\": {\"stage\": ...}, \"by\": \"polygon\"}");
        if (!place(o.find("to"), a.to, o.keyLine("to", a.line),
                   "an animation needs \"to\", the step it ends at"))
            return false;
        if (o.contains("by")) {
            const auto by = granularityFromName(o.string("by"));
            if (!by)
                return fail(o.keyLine("by", a.line), "\"by\" must be stage, polygon or scanline");
            a.by = *by;
        }
        const int fpsLine = o.keyLine("fps", a.line);
        if (o.contains("fps") &&
            (!integer(o.find("fps"), a.fps, fpsLine, "fps") || a.fps < 1 || a.fps > 50))
            return fail(fpsLine, "\"fps\" must be 1 to 50 frames a second");
        if (o.contains("view")) {
            a.view = o.string("view");
            if (!viewportViewNamed(a.view))
                return fail(o.keyLine("view", a.line),
                            "an animation's view must be " + viewportViewNames());
        }
        s.animate = a;
        return true;
    }

    bool prompt(const JsonValue& p, LessonStep& s)
    {
        Prompt prompt;
        const int line = s.promptLine;
        if (!p.isObject())
            return fail(line,
                        "a prompt is {\"question\": ..., \"quantity\": ..., \"answer\": ...}");
        if (!text(p.find("question"), prompt.question, p.keyLine("question", line),
                  "a prompt's \"question\"", LessonLimits::question))
            return false;
        const JsonValue* quantity = p.find("quantity");
        if (!quantity || !quantity->isObject())
            return fail(line, "a prompt needs \"quantity\": {\"name\": ...}");
        if (!this->quantity(*quantity, prompt.quantity, s.quantityLine))
            return false;
        const JsonValue* answer = p.find("answer");
        if (answer && answer->isNumber() && std::isfinite(answer->number)) {
            prompt.answer = {answer->number};
        } else if (answer && answer->isArray() && !answer->items.empty() &&
                   answer->items.size() <= maxAnswerNumbers) {
            for (const JsonValue& v : answer->items) {
                double d = 0.0;
                if (!number(&v, d, s.answerLine, "each part of the answer"))
                    return false;
                prompt.answer.push_back(d);
            }
        } else {
            return fail(s.answerLine, "a prompt needs its \"answer\": a number or a list of at "
                                      "most " +
                                          std::to_string(maxAnswerNumbers) + " numbers");
        }
        const int toleranceLine = p.keyLine("tolerance", line);
        if (p.contains("tolerance") &&
            (!number(p.find("tolerance"), prompt.tolerance, toleranceLine, "tolerance") ||
             prompt.tolerance <= 0))
            return fail(toleranceLine, "tolerance must be a number above 0");
        if (p.contains("reveal")) {
            s.revealLine = p.keyLine("reveal", line);
            Step reveal;
            if (!place(p.find("reveal"), reveal, s.revealLine, "a prompt's \"reveal\" is a step"))
                return false;
            prompt.reveal = reveal;
        }
        s.prompt = prompt;
        return true;
    }

    bool given(const JsonValue& o, LessonStep& s)
    {
        s.givenLine = o.keyLine("given", s.line);
        const JsonValue& given = *o.find("given");
        if (!given.isArray() || given.items.empty() || given.items.size() > LessonLimits::given)
            return fail(s.givenLine, "\"given\" is a list of quantities, [{\"name\": ...}, ...], "
                                     "at most " +
                                         std::to_string(LessonLimits::given));
        for (const JsonValue& g : given.items) {
            Quantity q;
            if (!g.isObject())
                return fail(s.givenLine, "each of \"given\" is a quantity, {\"name\": ...}");
            if (!quantity(g, q, s.givenLine))
                return false;
            s.given.push_back(q);
        }
        return true;
    }

    bool choice(const JsonValue& o, const char* key, const std::vector<std::string>& names,
                std::string& out, int line, const std::string& noun)
    {
        out = o.string(key);
        if (o.contains(key) && std::find(names.begin(), names.end(), out) == names.end()) {
            std::string list;
            for (size_t i = 0; i < names.size(); ++i)
                list += (i == 0 ? "" : i + 1 == names.size() ? " or " : ", ") + names[i];
            return fail(o.keyLine(key, line), noun + " must be " + list);
        }
        return true;
    }

    bool step(const JsonValue& o, LessonStep& s)
    {
        s.atLine = o.keyLine("at", s.line);
        s.polygonLine = o.keyLine("polygon", s.line);
        s.pixelLine = o.keyLine("pixel", s.line);
        s.promptLine = o.keyLine("prompt", s.line);
        const JsonValue* p = o.find("prompt");
        s.quantityLine = p && p->isObject() ? p->keyLine("quantity", s.promptLine) : s.promptLine;
        s.answerLine = p && p->isObject() ? p->keyLine("answer", s.promptLine) : s.promptLine;
        // A step may change the lesson's settings: the lesson then runs again for it.
        if (o.contains("settings")) {
            s.settingsLine = o.keyLine("settings", s.line);
            if (!settings(*o.find("settings"), s.settings, s.settingsLine))
                return false;
            s.ownSettings = true;
        }
        // Compared with a run A: the step's settings with what "compare" changes.
        if (o.contains("compare")) {
            s.compareLine = o.keyLine("compare", s.line);
            Settings a = s.settings;
            if (!settings(*o.find("compare"), a, s.compareLine))
                return false;
            if (a == s.settings)
                return fail(s.compareLine, "\"compare\" changes nothing: give the settings in "
                                           "which run A differs from this step's");
            if (a.width != s.settings.width || a.height != s.settings.height)
                return fail(s.compareLine, "\"compare\" changes the window's size: pixels "
                                           "compare only in windows of one size");
            s.compare = a;
        }
        if (!place(o.find("at"), s.at, s.atLine, "a step needs \"at\""))
            return false;
        if (o.contains("polygon")) {
            int polygon;
            if (!integer(o.find("polygon"), polygon, s.polygonLine, "the polygon to select"))
                return false;
            s.polygon = polygon;
        }
        if (const JsonValue* pixel = o.find("pixel")) {
            int x, y;
            if (!pixel->isArray() || pixel->items.size() != 2 ||
                !integer(&pixel->items[0], x, s.pixelLine, "pixel") ||
                !integer(&pixel->items[1], y, s.pixelLine, "pixel"))
                return fail(s.pixelLine, "pixel must be [x, y]");
            s.pixel = std::make_pair(x, y);
        }
        if (!choice(o, "panel", panelIds(), s.panel, s.line, "panel") ||
            !choice(o, "view", viewNames(), s.view, s.line, "view"))
            return false;
        if (!text(o.find("text"), s.text, o.keyLine("text", s.line), "a step's \"text\"",
                  LessonLimits::text))
            return false;
        if (o.contains("handout") &&
            !text(o.find("handout"), s.handout, o.keyLine("handout", s.line),
                  "a step's \"handout\"", LessonLimits::text))
            return false;
        if (o.contains("given") && !given(o, s))
            return false;
        if (o.contains("animate") && !animation(o, s))
            return false;
        return !p || prompt(*p, s);
    }

private:
    const std::string& m_file;
    ReadError& m_error;
};

// A name of a file beside the lesson, with no way out of its folder.
std::string sceneNameProblem(const std::string& scene)
{
    if (std::any_of(scene.begin(), scene.end(),
                    [](char c) { return static_cast<unsigned char>(c) < 0x20; }))
        return "the scene's name has a control character in it: not a file's name";
    if (scene.size() > LessonLimits::sceneName)
        return "the scene's name is " + std::to_string(scene.size()) +
               " characters long: not a file's name";
    bool up = scene.front() == '/';
    for (size_t start = 0; start <= scene.size();) {
        const size_t slash = std::min(scene.find('/', start), scene.size());
        up = up || scene.substr(start, slash - start) == "..";
        start = slash + 1;
    }
    if (up)
        return "the scene '" + scene +
               "' is outside the lesson's folder; a lesson names only "
               "its own files";
    return {};
}

} // namespace

bool readLessonText(std::string_view text, const std::string& file,
                    const LessonSceneCheck& sceneCheck, Lesson& lesson, ReadError& error)
{
    JsonValue root;
    if (!parseJson(text, file, root, error))
        return false;
    LessonParser parser(file, error);
    if (!root.isObject())
        return parser.fail(1, "a lesson is a JSON object with title, scene and steps");

    Lesson read;
    const int titleLine = root.keyLine("title", 1);
    if (root.string("title").find_first_not_of(" \t\r\n") == std::string::npos)
        return parser.fail(titleLine, "a lesson needs a \"title\"");
    for (const char* key : {"title", "slide"}) {
        std::string& out = std::string(key) == "title" ? read.title : read.slide;
        out = root.string(key);
        if (characters(out) > LessonLimits::title)
            return parser.fail(root.keyLine(key, 1),
                               "the " + std::string(key) + " is " +
                                   std::to_string(characters(out)) +
                                   " characters long, more than a heading shows (at most " +
                                   std::to_string(LessonLimits::title) + ")");
    }
    const int sceneLine = root.keyLine("scene", 1);
    const std::string scene = root.string("scene");
    if (scene.empty())
        return parser.fail(sceneLine, "a lesson needs a \"scene\": a file in its folder");
    if (std::string problem = sceneNameProblem(scene); !problem.empty())
        return parser.fail(sceneLine, problem);
    if (std::string problem = sceneCheck ? sceneCheck(scene) : ""; !problem.empty())
        return parser.fail(sceneLine, problem);
    read.scene = scene;
    read.settingsLine = root.keyLine("settings", 1);
    if (root.contains("settings") &&
        !parser.settings(*root.find("settings"), read.settings, read.settingsLine))
        return false;
    const JsonValue* steps = root.find("steps");
    const int stepsLine = root.keyLine("steps", 1);
    if (!steps || !steps->isArray() || steps->items.empty())
        return parser.fail(stepsLine, "a lesson needs \"steps\"");
    if (steps->items.size() > LessonLimits::steps)
        return parser.fail(stepsLine, "the lesson has " + std::to_string(steps->items.size()) +
                                          " steps, more than a lesson takes (at most " +
                                          std::to_string(LessonLimits::steps) + ")");
    for (const JsonValue& item : steps->items) {
        LessonStep step;
        step.settings = read.settings;
        step.line = item.line;
        if (!item.isObject())
            return parser.fail(step.line, "each step is a JSON object");
        if (!parser.step(item, step))
            return false;
        read.steps.push_back(step);
    }
    lesson = std::move(read);
    return true;
}

} // namespace pipestep
