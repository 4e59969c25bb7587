// SPDX-License-Identifier: MIT
#include "lessonreader.h"

#include "numbertext.h"
#include "quantity.h"
#include "regularfile.h"
#include "settingsjson.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <set>

namespace pipestep {

namespace {

constexpr qint64 maxLessonFileBytes = 16 << 20;

// Where each line of a text starts, so the line of any offset is a binary search away: a
// lesson of fifty thousand steps names each field's line without counting from the top.
class LineIndex {
public:
    explicit LineIndex(const QByteArray& text)
    {
        m_starts.push_back(0);
        for (qsizetype i = 0; i < text.size(); ++i)
            if (text[i] == '\n')
                m_starts.push_back(i + 1);
    }
    int lineAt(qsizetype offset) const
    {
        return static_cast<int>(std::upper_bound(m_starts.begin(), m_starts.end(), offset) -
                                m_starts.begin());
    }

private:
    std::vector<qsizetype> m_starts;
};

struct TextRange {
    qsizetype begin = 0, end = 0;
};

// The index of the quote that closes the string whose opening quote is at `quote`.
qsizetype closingQuote(const QByteArray& text, qsizetype quote, qsizetype end)
{
    qsizetype i = quote + 1;
    for (; i < end && text[i] != '"'; ++i)
        if (text[i] == '\\')
            ++i;
    return i;
}

// Where the first member named `key` starts in `range` of the text: at any depth, or
// (topOnly) a member of the first object the range opens. -1 when there is none.
qsizetype memberOffset(const QByteArray& text, TextRange range, const char* key, bool topOnly)
{
    const QByteArray name = QByteArray("\"") + key + "\"";
    int depth = 0;
    for (qsizetype i = range.begin; i < range.end; ++i) {
        const char c = text[i];
        if (c == '{' || c == '[') {
            ++depth;
        } else if (c == '}' || c == ']') {
            if (--depth == 0)
                break; // the end of the object or array the range opens with
        } else if (c == '"') {
            const qsizetype start = i;
            i = closingQuote(text, i, range.end);
            qsizetype next = i + 1;
            while (next < range.end && std::isspace(static_cast<unsigned char>(text[next])))
                ++next;
            const bool isKey = next < range.end && text[next] == ':';
            if (isKey && (!topOnly || depth == 1) && text.mid(start, i + 1 - start) == name)
                return start;
        }
    }
    return -1;
}

// Where each element of the lesson's "steps" array starts and ends, found by walking the
// text (QJsonDocument keeps no positions).
std::vector<TextRange> stepRanges(const QByteArray& text)
{
    std::vector<TextRange> ranges;
    const qsizetype key = memberOffset(text, {0, text.size()}, "steps", true);
    if (key < 0)
        return ranges;
    const qsizetype open = text.indexOf('[', closingQuote(text, key, text.size()));
    if (open < 0)
        return ranges;
    // Each element, an object or not, from its first character to the comma or bracket after.
    int depth = 0;
    bool inElement = false;
    for (qsizetype i = open + 1; i < text.size(); ++i) {
        const char c = text[i];
        if (depth == 0 && (c == ',' || c == ']')) {
            if (inElement)
                ranges.back().end = i;
            inElement = false;
            if (c == ']')
                break; // the end of the steps
            continue;
        }
        if (depth == 0 && !inElement && !std::isspace(static_cast<unsigned char>(c))) {
            ranges.push_back({i, text.size()});
            inElement = true;
        }
        if (c == '"')
            i = closingQuote(text, i, text.size());
        else if (c == '{' || c == '[')
            ++depth;
        else if (c == '}' || c == ']')
            --depth;
    }
    return ranges;
}

// The parser stops at the member after a missing comma; an author looks for it at the end
// of the line before. A file cut short stops at its end instead.
QString commaHint(const QByteArray& text, const LineIndex& lines, const QJsonParseError& parse)
{
    if (parse.error != QJsonParseError::UnterminatedObject &&
        parse.error != QJsonParseError::UnterminatedArray &&
        parse.error != QJsonParseError::MissingValueSeparator)
        return {};
    if (text.mid(parse.offset).trimmed().isEmpty())
        return QStringLiteral(" (the file ends before every { and [ is closed)");
    qsizetype at = std::min<qsizetype>(parse.offset, text.size()) - 1;
    // Back over the token the parser stopped at, then the space before it.
    while (at >= 0 && !std::isspace(static_cast<unsigned char>(text[at])))
        --at;
    while (at >= 0 && std::isspace(static_cast<unsigned char>(text[at])))
        --at;
    if (at < 0 || QByteArray(",{[:").contains(text[at]))
        return {};
    const int before = lines.lineAt(at);
    if (before == lines.lineAt(parse.offset))
        return QStringLiteral(" (is a comma missing on this line?)");
    return QStringLiteral(" (is a comma missing at the end of line %1?)").arg(before);
}

class LessonParser {
public:
    LessonParser(const QString& file, const QByteArray& text, const LineIndex& lines)
        : m_file(file), m_text(text), m_lines(lines)
    {
    }

    bool fail(int line, const QString& what)
    {
        m_error = {m_file, line, what};
        return false;
    }
    // The line of a member of the lesson object, for messages about it.
    int keyLine(const char* key) const
    {
        const qsizetype at = memberOffset(m_text, {0, m_text.size()}, key, true);
        return at < 0 ? 1 : m_lines.lineAt(at);
    }
    // The step being read, so that a message names the line of the field that is wrong.
    void setStep(TextRange range) { m_step = range; }
    int stepLine() const { return m_lines.lineAt(m_step.begin); }
    // The line of the first member named `key` in the step: at any depth, as the step's own
    // member (topOnly), or as a member of the step's member `within`. The step's line when
    // there is none.
    int fieldLine(const char* key, bool topOnly = false) const
    {
        const qsizetype at = memberOffset(m_text, m_step, key, topOnly);
        return m_lines.lineAt(at >= 0 ? at : m_step.begin);
    }
    int fieldLine(const char* within, const char* key) const
    {
        const qsizetype outer = memberOffset(m_text, m_step, within, true);
        const qsizetype at = outer < 0 ? -1 : memberOffset(m_text, {outer, m_step.end}, key, true);
        return at >= 0 ? m_lines.lineAt(at) : fieldLine(within, true);
    }

    bool number(const QJsonValue& v, double& out, int line, const QString& what)
    {
        if (!v.isDouble() || !std::isfinite(v.toDouble()))
            return fail(line, QStringLiteral("%1 must be a number").arg(what));
        out = v.toDouble();
        return true;
    }
    bool integer(const QJsonValue& v, int& out, int line, const QString& what)
    {
        double d;
        if (!number(v, d, line, what))
            return false;
        if (d != std::floor(d) || std::abs(d) > 1e9)
            return fail(line, QStringLiteral("%1 must be a whole number").arg(what));
        out = static_cast<int>(d);
        return true;
    }
    bool text(const QJsonValue& v, std::string& out, int line, const QString& what)
    {
        // A string, or lines as an array of strings (easier to write in JSON).
        if (v.isString()) {
            out = v.toString().toStdString();
            return true;
        }
        if (v.isArray()) {
            QStringList lines;
            for (const QJsonValue& l : v.toArray()) {
                if (!l.isString())
                    return fail(line,
                                QStringLiteral("%1 must be text or a list of lines").arg(what));
                lines << l.toString();
            }
            out = lines.join('\n').toStdString();
            return true;
        }
        return fail(line, QStringLiteral("%1 must be text or a list of lines").arg(what));
    }

    // Settings in their one JSON form (settingsjson.h); what is wrong names the field.
    bool settings(const QJsonValue& v, Settings& s, int line)
    {
        if (!v.isObject())
            return fail(line, QStringLiteral("settings must be a JSON object"));
        const auto problem = readSettingsJson(v.toObject(), s);
        if (!problem)
            return true;
        const QString what = QString::fromStdString(problem->what);
        const QString field = QString::fromStdString(problem->field);
        // A message that starts with the field's own name needs it only once.
        return fail(line, what.startsWith(field.section('.', -1)) ? what : field + ": " + what);
    }

    bool quantity(const QJsonObject& o, Quantity& q, int line)
    {
        const QString name = o["name"].toString();
        const QuantityInfo* known = quantityNamed(name.toStdString());
        if (!known) {
            QStringList all;
            for (const QuantityInfo& info : quantityTable())
                all << info.name;
            return fail(
                line,
                QStringLiteral("the quantity '%1' is not one of: %2").arg(name, all.join(", ")));
        }
        q.kind = known->kind;
        if (o.contains("component")) {
            const QString c = o["component"].toString();
            if (c.size() != 1 || !QStringLiteral("xyz").contains(c))
                return fail(line, QStringLiteral("component must be x, y or z"));
            q.component = QStringLiteral("xyz").indexOf(c);
        }
        // Every field the quantity needs.
        QStringList needs;
        for (const std::string& field : fieldNames(known->fields))
            needs << QString::fromStdString(field);
        for (const QString& field : needs) {
            if (!o.contains(field))
                return fail(
                    line, QStringLiteral("the quantity '%1' needs %2").arg(name, needs.join(", ")));
            if (field == "status") {
                q.status = o["status"].toString().toStdString();
                continue;
            }
            if (field == "choices") {
                const QJsonArray names = o["choices"].toArray();
                if (!o["choices"].isArray() || names.size() < 2)
                    return fail(line, QStringLiteral("choices must be a list of two or more "
                                                     "mistakes on purpose"));
                for (const QJsonValue& n : names) {
                    const std::string choice = n.toString().toStdString();
                    if (!mistakeNamed(choice))
                        return fail(line, QStringLiteral("the choice '%1' is not a mistake "
                                                         "PipeStep makes on purpose")
                                              .arg(n.toString()));
                    q.choices.push_back(choice);
                }
                continue;
            }
            int value;
            if (!integer(o[field], value, line, field))
                return false;
            if (field == "polygon")
                q.polygon = value;
            else if (field == "vertex")
                q.vertex = value;
            else if (field == "light")
                q.light = value;
            else if (field == "row")
                q.row = value;
            else if (field == "column")
                q.column = value;
            else if (field == "x")
                q.x = value;
            else if (field == "y")
                q.y = value;
            else if (field == "scanline")
                q.scanline = value;
        }
        return true;
    }

    // A step of the run, {"stage": ..., "polygon": ..., "scanline": ...}: a lesson step's "at",
    // a prompt's "reveal".
    bool place(const QJsonValue& v, Step& out, int line, int stageLine, int polygonLine,
               int scanlineLine, const QString& what)
    {
        if (!v.isObject())
            return fail(line, QStringLiteral("%1: {\"stage\": ...}").arg(what));
        const QJsonObject at = v.toObject();
        const auto stage = stageFromName(at["stage"].toString().toStdString());
        if (!stage)
            return fail(stageLine, QStringLiteral("\"stage\" must be input, transform, fit, cull, "
                                                  "shade, edge-list, z-buffer or image, not '%1'")
                                       .arg(at["stage"].toString()));
        out = Step{};
        out.stage = *stage;
        const bool perPolygon =
            *stage == Stage::Shade || *stage == Stage::EdgeList || *stage == Stage::ZBuffer;
        if (perPolygon && !at.contains("polygon"))
            return fail(line, QStringLiteral("the %1 stage is per polygon: give \"polygon\"")
                                  .arg(at["stage"].toString()));
        if (at.contains("polygon") && !integer(at["polygon"], out.polygon, polygonLine, "polygon"))
            return false;
        if (at.contains("scanline")) {
            if (*stage != Stage::ZBuffer)
                return fail(scanlineLine, QStringLiteral("only the z-buffer stage has a scanline"));
            if (!integer(at["scanline"], out.scanline, scanlineLine, "scanline"))
                return false;
        }
        if (!perPolygon) {
            out.polygon = -1;
            out.scanline = -1;
        }
        return true;
    }

    // "animate": {"to": {...}, "by": "scanline", "fps": 10, "view": "depth"}.
    bool animation(const QJsonValue& v, LessonStep& s)
    {
        LessonAnimation a;
        a.line = fieldLine("animate", true);
        if (!v.isObject())
            return fail(a.line, QStringLiteral("\"animate\" is {\"to\": {\"stage\": ...}, \"by\": "
                                               "\"polygon\"}"));
        const QJsonObject o = v.toObject();
        const int toLine = fieldLine("animate", "to");
        if (!place(o["to"], a.to, toLine, toLine, toLine, toLine,
                   "an animation needs \"to\", the step it ends at"))
            return false;
        if (o.contains("by")) {
            const auto by = granularityFromName(o["by"].toString().toStdString());
            if (!by)
                return fail(fieldLine("animate", "by"),
                            QStringLiteral("\"by\" must be stage, polygon or scanline"));
            a.by = *by;
        }
        if (o.contains("fps") && (!integer(o["fps"], a.fps, fieldLine("animate", "fps"), "fps") ||
                                  a.fps < 1 || a.fps > 50))
            return fail(fieldLine("animate", "fps"),
                        QStringLiteral("\"fps\" must be 1 to 50 frames a second"));
        if (o.contains("view")) {
            a.view = o["view"].toString().toStdString();
            if (a.view != "image" && a.view != "depth" && a.view != "scene" && a.view != "all")
                return fail(fieldLine("animate", "view"),
                            QStringLiteral("an animation's view must be image, depth, scene or "
                                           "all"));
        }
        s.animate = a;
        return true;
    }

    bool step(const QJsonObject& o, LessonStep& s)
    {
        s.line = stepLine();
        s.atLine = fieldLine("at", true);
        s.polygonLine = o.contains("polygon") ? fieldLine("polygon", true) : s.line;
        s.pixelLine = fieldLine("pixel", true);
        s.quantityLine = fieldLine("prompt", "quantity");
        s.answerLine = fieldLine("prompt", "answer");
        // A step may change the lesson's settings: the lesson then runs again for it.
        if (o.contains("settings")) {
            s.settingsLine = fieldLine("settings", true);
            if (!settings(o["settings"], s.settings, s.settingsLine))
                return false;
            s.ownSettings = true;
        }
        // Compared with a run A: the step's settings with what "compare" changes.
        if (o.contains("compare")) {
            s.compareLine = fieldLine("compare", true);
            Settings a = s.settings;
            if (!settings(o["compare"], a, s.compareLine))
                return false;
            if (a == s.settings)
                return fail(s.compareLine,
                            QStringLiteral("\"compare\" changes nothing: give the settings in "
                                           "which run A differs from this step's"));
            if (a.width != s.settings.width || a.height != s.settings.height)
                return fail(s.compareLine,
                            QStringLiteral("\"compare\" changes the window's size: pixels "
                                           "compare only in windows of one size"));
            s.compare = a;
        }
        if (!place(o["at"], s.at, s.atLine, fieldLine("at", "stage"), fieldLine("at", "polygon"),
                   fieldLine("at", "scanline"), "a step needs \"at\""))
            return false;
        int line = s.atLine;
        if (o.contains("polygon")) {
            int polygon;
            if (!integer(o["polygon"], polygon, s.polygonLine, "the polygon to select"))
                return false;
            s.polygon = polygon;
        }
        if (o.contains("pixel")) {
            line = s.pixelLine;
            const QJsonArray p = o["pixel"].toArray();
            int x, y;
            if (p.size() != 2 || !integer(p[0], x, line, "pixel") ||
                !integer(p[1], y, line, "pixel"))
                return fail(line, QStringLiteral("pixel must be [x, y]"));
            s.pixel = std::make_pair(x, y);
        }
        static const std::set<QString> panels = {"pipeline", "viewport",  "matrix", "polygons",
                                                 "shading",  "edge-list", "pixel",  "scene"};
        s.panel = o["panel"].toString().toStdString();
        if (o.contains("panel") && !panels.count(o["panel"].toString()))
            return fail(fieldLine("panel", true),
                        QStringLiteral("panel must be pipeline, viewport, matrix, polygons, "
                                       "shading, edge-list, pixel or scene"));
        static const std::set<QString> views = {"image", "depth", "scene", "all"};
        s.view = o["view"].toString().toStdString();
        if (o.contains("view") && !views.count(o["view"].toString()))
            return fail(fieldLine("view", true),
                        QStringLiteral("view must be image, depth, scene or all"));
        if (!text(o["text"], s.text, fieldLine("text", true), "a step's \"text\""))
            return false;
        if (o.contains("handout") &&
            !text(o["handout"], s.handout, fieldLine("handout", true), "a step's \"handout\""))
            return false;
        if (o.contains("given")) {
            s.givenLine = fieldLine("given", true);
            const QJsonValue given = o["given"];
            if (!given.isArray() || given.toArray().isEmpty())
                return fail(s.givenLine, QStringLiteral("\"given\" is a list of quantities, "
                                                        "[{\"name\": ...}, ...]"));
            for (const QJsonValue& g : given.toArray()) {
                Quantity q;
                if (!g.isObject())
                    return fail(s.givenLine,
                                QStringLiteral("each of \"given\" is a quantity, {\"name\": ...}"));
                if (!quantity(g.toObject(), q, s.givenLine))
                    return false;
                s.given.push_back(q);
            }
        }
        if (o.contains("animate") && !animation(o["animate"], s))
            return false;
        if (o.contains("prompt")) {
            const QJsonObject p = o["prompt"].toObject();
            Prompt prompt;
            line = fieldLine("prompt", true);
            if (!text(p["question"], prompt.question, fieldLine("prompt", "question"),
                      "a prompt's \"question\""))
                return false;
            if (!p["quantity"].isObject())
                return fail(line, QStringLiteral("a prompt needs \"quantity\": {\"name\": ...}"));
            if (!quantity(p["quantity"].toObject(), prompt.quantity, s.quantityLine))
                return false;
            line = s.answerLine;
            const QJsonValue answer = p["answer"];
            if (answer.isDouble()) {
                prompt.answer = {answer.toDouble()};
            } else if (answer.isArray() && !answer.toArray().isEmpty() &&
                       answer.toArray().size() <= static_cast<qsizetype>(maxAnswerNumbers)) {
                for (const QJsonValue& v : answer.toArray()) {
                    double d;
                    if (!number(v, d, line, "each part of the answer"))
                        return false;
                    prompt.answer.push_back(d);
                }
            } else {
                return fail(line, QStringLiteral("a prompt needs its \"answer\": a number or a "
                                                 "list of at most %1 numbers")
                                      .arg(maxAnswerNumbers));
            }
            if (p.contains("tolerance") &&
                (!number(p["tolerance"], prompt.tolerance, fieldLine("prompt", "tolerance"),
                         "tolerance") ||
                 prompt.tolerance <= 0))
                return fail(fieldLine("prompt", "tolerance"),
                            QStringLiteral("tolerance must be a number above 0"));
            if (p.contains("reveal")) {
                s.revealLine = fieldLine("prompt", "reveal");
                Step reveal;
                if (!place(p["reveal"], reveal, s.revealLine, s.revealLine, s.revealLine,
                           s.revealLine, "a prompt's \"reveal\" is a step"))
                    return false;
                prompt.reveal = reveal;
            }
            s.prompt = prompt;
        }
        return true;
    }

    LoadError m_error;

private:
    QString m_file;
    const QByteArray& m_text;
    const LineIndex& m_lines;
    TextRange m_step;
};

} // namespace

QString lessonFile(const QString& path)
{
    const QFileInfo info(path);
    return info.isDir() ? QDir(path).filePath("lesson.json") : path;
}

bool isLessonPath(const QString& path)
{
    const QFileInfo info(path);
    return (info.isDir() && QFileInfo::exists(QDir(path).filePath("lesson.json"))) ||
           info.fileName().endsWith(".json", Qt::CaseInsensitive);
}

bool readLesson(const QString& path, Lesson& lesson, LoadError& error)
{
    const QString file = lessonFile(path);
    QByteArray text;
    QString why;
    if (!readRegularFile(file, maxLessonFileBytes, text, why)) {
        error = {file, 0, why};
        return false;
    }
    if (text.startsWith("\xEF\xBB\xBF"))
        text.remove(0, 3); // a byte order mark is not part of the JSON
    const LineIndex lines(text);
    QJsonParseError parse;
    const QJsonDocument doc = QJsonDocument::fromJson(text, &parse);
    if (parse.error != QJsonParseError::NoError) {
        error = {file, lines.lineAt(parse.offset),
                 QStringLiteral("not valid JSON: %1").arg(parse.errorString()) +
                     commaHint(text, lines, parse)};
        return false;
    }
    LessonParser parser(file, text, lines);
    auto fail = [&](int line, const QString& what) {
        parser.fail(line, what);
        error = parser.m_error;
        return false;
    };
    if (!doc.isObject())
        return fail(1, QStringLiteral("a lesson is a JSON object with title, scene and steps"));
    const QJsonObject root = doc.object();

    Lesson read;
    read.folder = QFileInfo(file).absolutePath().toStdString();
    if (!root["title"].isString() || root["title"].toString().trimmed().isEmpty())
        return fail(parser.keyLine("title"), QStringLiteral("a lesson needs a \"title\""));
    read.title = root["title"].toString().toStdString();
    read.slide = root["slide"].toString().toStdString();
    if (!root["scene"].isString() || root["scene"].toString().isEmpty())
        return fail(parser.keyLine("scene"),
                    QStringLiteral("a lesson needs a \"scene\": a file in its folder"));
    // Only files of the lesson's own folder: no absolute path, no way up and out of it.
    const QString scene = root["scene"].toString();
    if (std::any_of(scene.begin(), scene.end(), [](QChar c) { return c.unicode() < 0x20; }))
        return fail(parser.keyLine("scene"),
                    QStringLiteral("the scene's name has a control character in it: not a "
                                   "file's name"));
    const QString folder = QFileInfo(file).absoluteDir().canonicalPath();
    const QString resolved = QFileInfo(QDir(folder).filePath(scene)).canonicalFilePath();
    if (QDir::isAbsolutePath(scene) || scene.split('/').contains("..") ||
        (!resolved.isEmpty() && !resolved.startsWith(folder + "/")))
        return fail(parser.keyLine("scene"),
                    QStringLiteral("the scene '%1' is outside the lesson's folder; a lesson "
                                   "names only its own files")
                        .arg(scene));
    if (resolved.isEmpty())
        return fail(parser.keyLine("scene"),
                    QStringLiteral("the scene '%1' is not in the lesson's folder").arg(scene));
    read.scene = scene.toStdString();
    read.settingsLine = parser.keyLine("settings");
    if (root.contains("settings") &&
        !parser.settings(root["settings"], read.settings, read.settingsLine)) {
        error = parser.m_error;
        return false;
    }
    const QJsonArray steps = root["steps"].toArray();
    if (steps.isEmpty())
        return fail(parser.keyLine("steps"), QStringLiteral("a lesson needs \"steps\""));
    const std::vector<TextRange> ranges = stepRanges(text);
    const qsizetype stepsAt = memberOffset(text, {0, text.size()}, "steps", true);
    for (int i = 0; i < steps.size(); ++i) {
        LessonStep step;
        step.settings = read.settings;
        // The JSON parsed, so every element has its range; the key's line is a safe default.
        parser.setStep(i < static_cast<int>(ranges.size()) ? ranges[i]
                                                           : TextRange{stepsAt, stepsAt + 1});
        step.line = parser.stepLine();
        if (!steps[i].isObject())
            return fail(step.line, QStringLiteral("each step is a JSON object"));
        if (!parser.step(steps[i].toObject(), step)) {
            error = parser.m_error;
            return false;
        }
        read.steps.push_back(step);
    }
    lesson = std::move(read);
    return true;
}

} // namespace pipestep
