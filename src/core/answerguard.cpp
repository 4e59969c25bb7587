// SPDX-License-Identifier: MIT
#include "answerguard.h"

#include "quantity.h"

#include <algorithm>
#include <sstream>

namespace pipestep {

namespace {

std::vector<std::string> words(const char* text)
{
    std::vector<std::string> list;
    std::istringstream in(text);
    for (std::string word; in >> word;)
        list.push_back(word);
    return list;
}

bool contains(const std::vector<std::string>& list, std::string_view name)
{
    return std::find(list.begin(), list.end(), name) != list.end();
}

void addOnce(std::vector<std::string>& list, const std::string& name)
{
    if (!contains(list, name))
        list.push_back(name);
}

// The tables and arrays of a snapshot that hold what a panel shows (a panel's picture is
// panel-NAME.png besides). The Pipeline panel's counts and the Pixel panel's readout are values
// inside other files, which the questions' own rules withhold.
struct PanelFiles {
    const char* panel;
    const char* files;
};
constexpr PanelFiles panelFiles[] = {
    {"matrix", "matrix.json vertices.csv"},
    {"polygons", "polygons.csv"},
    {"edge-list", "edges.csv"},
};

} // namespace

AnswerGuard::AnswerGuard(std::optional<Quantity> open, std::vector<Quantity> later, Shown shown)
    : m_open(std::move(open)), m_later(std::move(later)), m_shown(shown)
{
}

std::vector<std::string> AnswerGuard::panelsShowing(QuantityKind kind)
{
    return words(quantityInfo(kind).panels);
}

std::vector<Quantity> AnswerGuard::all() const
{
    std::vector<Quantity> quantities = m_later;
    if (m_open)
        quantities.insert(quantities.begin(), *m_open);
    return quantities;
}

bool AnswerGuard::anyShows(unsigned shows) const
{
    for (const Quantity& q : all())
        if (quantityInfo(q.kind).shows & shows)
            return true;
    return false;
}

bool AnswerGuard::coversForTheOpenQuestion(std::string_view panel) const
{
    return m_open && contains(panelsShowing(m_open->kind), panel);
}

std::vector<std::string> AnswerGuard::coveredPanels() const
{
    std::vector<std::string> covered =
        m_open ? panelsShowing(m_open->kind) : std::vector<std::string>();
    for (const Quantity& q : m_later) {
        // A panel that shows every one of its kind at once is covered whole; one that shows a
        // polygon or a pixel at a time, while it shows that one.
        const QuantityInfo& info = quantityInfo(q.kind);
        const bool shown =
            info.laterScope == QuantityScope::All ||
            (info.laterScope == QuantityScope::ThePolygon && q.polygon == m_shown.polygon) ||
            (info.laterScope == QuantityScope::ThePixel && m_shown.pixel &&
             *m_shown.pixel == std::pair(q.x, q.y));
        if (shown)
            for (const std::string& panel : words(info.laterPanels))
                addOnce(covered, panel);
    }
    return covered;
}

bool AnswerGuard::covers(std::string_view panel) const
{
    return contains(coveredPanels(), panel);
}

std::vector<std::pair<int, unsigned>> AnswerGuard::ledgerCells() const
{
    constexpr unsigned ledger = ShowsLedgerNormal | ShowsLedgerCosine | ShowsLedgerColour |
                                ShowsLedgerDrawn | ShowsLedgerKept;
    std::vector<std::pair<int, unsigned>> cells;
    for (const Quantity& q : m_later)
        if (const unsigned part = quantityInfo(q.kind).shows & ledger)
            cells.emplace_back(q.polygon, part);
    return cells;
}

bool AnswerGuard::hidesPixel(int x, int y) const
{
    for (const Quantity& q : all())
        if ((quantityInfo(q.kind).shows & ShowsPixel) && q.x == x && q.y == y)
            return true;
    return false;
}

std::vector<std::pair<int, int>> AnswerGuard::hiddenPixels() const
{
    std::vector<std::pair<int, int>> pixels;
    for (const Quantity& q : all())
        if ((quantityInfo(q.kind).shows & ShowsPixel) &&
            std::find(pixels.begin(), pixels.end(), std::pair(q.x, q.y)) == pixels.end())
            pixels.emplace_back(q.x, q.y);
    return pixels;
}

bool AnswerGuard::hidesLight(int light) const
{
    for (const Quantity& q : all())
        if ((quantityInfo(q.kind).shows & ShowsViewLight) && q.light - 1 == light)
            return true;
    return false;
}

bool AnswerGuard::hidesNormal(int polygon) const
{
    for (const Quantity& q : all())
        if ((quantityInfo(q.kind).shows & ShowsViewNormal) && q.polygon == polygon)
            return true;
    return false;
}

bool AnswerGuard::hidesMistakes() const
{
    return anyShows(ShowsMistakes);
}

bool AnswerGuard::hidesStatuses() const
{
    return anyShows(ShowsStatuses);
}

bool AnswerGuard::hidesCounts() const
{
    return hidesStatuses() || covers("pipeline");
}

std::vector<std::string> AnswerGuard::withheldFiles() const
{
    std::vector<std::string> panels = coveredPanels();
    std::vector<std::string> files;
    for (const std::string& panel : panels)
        addOnce(files, "panel-" + panel + ".png");
    // A later question's table lists every polygon, the one it asks about too, whichever the
    // panel shows now.
    for (const Quantity& q : m_later)
        for (const std::string& panel : words(quantityInfo(q.kind).laterPanels))
            addOnce(panels, panel);
    for (const PanelFiles& entry : panelFiles)
        if (contains(panels, entry.panel))
            for (const std::string& file : words(entry.files))
                addOnce(files, file);
    return files;
}

bool AnswerGuard::withholdsFile(std::string_view name) const
{
    return contains(withheldFiles(), name);
}

std::vector<std::string> AnswerGuard::questions() const
{
    std::vector<std::string> labels;
    for (const Quantity& q : all())
        addOnce(labels, quantityLabel(q));
    return labels;
}

} // namespace pipestep
