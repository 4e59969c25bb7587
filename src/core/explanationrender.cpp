// SPDX-License-Identifier: MIT
#include "explanation.h"

#include <algorithm>

namespace pipestep {

namespace {

std::string escaped(const std::string& text)
{
    std::string out;
    for (const char c : text) {
        if (c == '<')
            out += "&lt;";
        else if (c == '>')
            out += "&gt;";
        else if (c == '&')
            out += "&amp;";
        else
            out += c;
    }
    return out;
}

// `_{c}` as a subscript in HTML, as `_c` in text, `^{p}` a superscript, `^p` in text;
// `**...**` bold in HTML, plain in text.
std::string subscripts(const std::string& text, bool html)
{
    std::string out;
    bool bold = false;
    for (size_t i = 0; i < text.size(); ++i) {
        if (text.compare(i, 2, "**") == 0) {
            if (html)
                out += bold ? "</b>" : "<b>";
            bold = !bold;
            ++i;
            continue;
        }
        const bool sub = text.compare(i, 2, "_{") == 0, sup = text.compare(i, 2, "^{") == 0;
        if (sub || sup) {
            const size_t close = text.find('}', i);
            if (close != std::string::npos) {
                const std::string inner = text.substr(i + 2, close - i - 2);
                const std::string tag = sub ? "sub" : "sup";
                out += html ? "<" + tag + ">" + escaped(inner) + "</" + tag + ">"
                            : (sub ? "_" : "^") + inner;
                i = close;
                continue;
            }
        }
        out += html ? escaped(std::string(1, text[i])) : std::string(1, text[i]);
    }
    return out;
}

// A matrix as a student writes it: a row a line, each column's numbers right-aligned.
std::string matrixText(const ExplanationBlock& block)
{
    std::vector<size_t> widths;
    for (const auto& cells : block.rows)
        for (size_t i = 0; i < cells.size(); ++i) {
            widths.resize(std::max(widths.size(), i + 1));
            widths[i] = std::max(widths[i], cells[i].text.size());
        }
    std::string text;
    for (const auto& cells : block.rows) {
        text += "|";
        for (size_t i = 0; i < cells.size(); ++i)
            text += std::string(widths[i] - cells[i].text.size() + 1, ' ') + cells[i].text;
        text += " |\n";
    }
    return text;
}

} // namespace

std::string explanationHtml(const Explanation& explanation)
{
    std::string html;
    for (const ExplanationBlock& block : explanation.blocks) {
        if (!block.isTable()) {
            const std::string text = subscripts(block.paragraph, true);
            html += block.strong ? "<p><b>" + text + "</b></p>" : "<p>" + text + "</p>";
            continue;
        }
        if (block.matrix) {
            html += "<table class='matrix' cellspacing='0' cellpadding='4' border='1'>";
        } else {
            html += "<table cellspacing='0' cellpadding='3' border='1'><tr>";
            for (const std::string& heading : block.headings)
                html += "<th>" + subscripts(heading, true) + "</th>";
            html += "</tr>";
        }
        for (const auto& cells : block.rows) {
            html += "<tr>";
            for (size_t i = 0; i < cells.size(); ++i) {
                const ExplanationCell& c = cells[i];
                std::string text = subscripts(c.text, true);
                if (c.result)
                    text = "<b>" + text + "</b>";
                if (!c.note.empty())
                    text += " (" + escaped(c.note) + ")";
                html += (i == 0 && !block.matrix ? "<td>" : "<td align='right'>") + text + "</td>";
            }
            html += "</tr>";
        }
        html += "</table>";
    }
    return html;
}

std::string explanationText(const Explanation& explanation)
{
    std::string text;
    for (const ExplanationBlock& block : explanation.blocks) {
        if (!block.isTable()) {
            text += subscripts(block.paragraph, false) + "\n";
            continue;
        }
        if (block.matrix) {
            text += matrixText(block);
            continue;
        }
        // A row a line: its first cell, then the others under their headings.
        for (const auto& cells : block.rows) {
            std::string line;
            for (size_t i = 0; i < cells.size(); ++i) {
                const ExplanationCell& c = cells[i];
                if (i > 0)
                    line += i == 1 ? ": " : ", ";
                if (i > 0 && i < block.headings.size() && !block.headings[i].empty() &&
                    !block.headings[0].empty())
                    line += subscripts(block.headings[i], false) + " = ";
                line += subscripts(c.text, false);
                if (!c.note.empty())
                    line += " (" + c.note + ")";
            }
            text += line + "\n";
        }
    }
    return text;
}

} // namespace pipestep
