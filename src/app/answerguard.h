// SPDX-License-Identifier: MIT
#pragma once

#include "lesson.h"

#include <QPoint>
#include <QStringList>

#include <optional>
#include <utility>
#include <vector>

namespace pipestep {

// What a lesson's unanswered questions ask for, and so what no view may show until they are
// answered: the one open now hides every panel that shows or works out its kind of quantity;
// those further on in the same run hide only their own numbers (a polygon's cells, a pixel's
// readout, a light's label) and a panel while it shows their polygon or pixel.
class AnswerGuard {
public:
    // What the views show at the moment, which decides what the later questions hide.
    struct Shown {
        int polygon = -1;            // the selected polygon
        std::optional<QPoint> pixel; // the selected pixel
    };

    AnswerGuard() = default;
    AnswerGuard(std::optional<Quantity> open, std::vector<Quantity> later, Shown shown);

    // The panels (as lessons name them) to cover, and whether for the open question.
    QStringList coveredPanels() const;
    bool coversForTheOpenQuestion(const QString& panel) const;

    // The ledger's parts of a polygon's row to hide: PolygonTableModel::Part bits.
    std::vector<std::pair<int, unsigned>> ledgerCells() const;
    // A pixel whose depth, colour and owner a question asks.
    bool hidesPixel(QPoint pixel) const;
    // A light whose direction after V a question asks.
    bool hidesLight(int light) const; // from 0
    // A polygon whose normal a question asks.
    bool hidesNormal(int polygon) const;
    // Whether a question counts the polygons of a status, so that no view may tell them apart.
    bool hidesStatuses() const;
    // Whether a question asks which mistake a run is made with: nothing may name it.
    bool hidesMistakes() const;

    // The panels that show, or work out, a kind of quantity (quantity.h's table).
    static QStringList panelsShowing(QuantityKind kind);

private:
    std::vector<Quantity> all() const; // the open one first
    std::optional<Quantity> m_open;
    std::vector<Quantity> m_later;
    Shown m_shown;
};

} // namespace pipestep
