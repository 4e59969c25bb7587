// SPDX-License-Identifier: MIT
#pragma once

#include "lesson.h"

#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace pipestep {

// What a lesson's unanswered questions ask for, and so what no view and no file may show until
// they are answered: the one open now hides every panel that shows or works out its kind of
// quantity; those further on in the same run hide only their own numbers (a polygon's cells, a
// pixel's readout, a light's label) and a panel while it shows their polygon or pixel.
// The window, its exports and the browser page all ask this one class.
class AnswerGuard {
public:
    // What the views show at the moment, which decides what the later questions hide.
    struct Shown {
        int polygon = -1;                         // the selected polygon
        std::optional<std::pair<int, int>> pixel; // the selected pixel, x and y
    };

    AnswerGuard() = default;
    AnswerGuard(std::optional<Quantity> open, std::vector<Quantity> later, Shown shown);

    // Whether any question is unanswered: there is nothing to withhold otherwise.
    bool empty() const { return !m_open && m_later.empty(); }
    bool hasOpenQuestion() const { return m_open.has_value(); }

    // The panels (as lessons name them) to cover, and whether for the open question.
    std::vector<std::string> coveredPanels() const;
    bool covers(std::string_view panel) const;
    bool coversForTheOpenQuestion(std::string_view panel) const;

    // The ledger's parts of a polygon's row to hide: QuantityShows ledger bits (polygons.csv
    // and the Polygons panel write them as "?").
    std::vector<std::pair<int, unsigned>> ledgerCells() const;
    // A pixel whose depth, colour and owner a question asks.
    bool hidesPixel(int x, int y) const;
    std::vector<std::pair<int, int>> hiddenPixels() const;
    // A light whose direction after V a question asks.
    bool hidesLight(int light) const; // from 0
    // A polygon whose normal a question asks.
    bool hidesNormal(int polygon) const;
    // Whether a question counts the polygons of a status, so that no view may tell them apart.
    bool hidesStatuses() const;
    // Whether a question asks which mistake a run is made with: nothing may name it.
    bool hidesMistakes() const;
    // Whether the counts of the Pipeline panel (polygons of each status, pixels drawn) are kept
    // back: a question covers that panel whole.
    bool hidesCounts() const;

    // The files of a snapshot (manifest.json's names) a question keeps back whole: those of a
    // panel it covers (matrix.json and vertices.csv are the Matrix panel's, polygons.csv the
    // ledger's, edges.csv the Edge list's, panel-NAME.png each panel's picture), and of a panel
    // a later question covers whenever it shows its polygon or pixel.
    std::vector<std::string> withheldFiles() const;
    bool withholdsFile(std::string_view name) const;

    // What the questions ask, in words ("n of polygon 2"): the open one first.
    std::vector<std::string> questions() const;

    // The panels that show, or work out, a kind of quantity (quantity.h's table).
    static std::vector<std::string> panelsShowing(QuantityKind kind);

private:
    std::vector<Quantity> all() const; // the open one first
    bool anyShows(unsigned shows) const;
    std::optional<Quantity> m_open;
    std::vector<Quantity> m_later;
    Shown m_shown;
};

} // namespace pipestep
