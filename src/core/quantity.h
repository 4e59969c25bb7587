// SPDX-License-Identifier: MIT
#pragma once

#include "cursor.h"
#include "lesson.h"

#include <string>
#include <string_view>
#include <vector>

namespace pipestep {

// A quantity's value in a run at the cursor's step, and how the lecture works it out with the
// run's own numbers. `error` says why when there is no such value (a culled polygon has no
// cosine; polygon 99 does not exist).
struct QuantityValue {
    std::vector<double> values;
    std::string worked; // plain text, one line per step of the working
    std::string error;

    bool ok() const { return error.empty(); }
};

QuantityValue evaluate(const Quantity& quantity, const Cursor& cursor);

// What a quantity is, in words: "v1 of polygon 2 on the screen", "n of polygon 112",
// "the depth at pixel (6, 7)"; for one component, "its z" after it.
std::string quantityLabel(const Quantity& quantity);

// The fields a quantity needs, as bits.
enum QuantityField : unsigned {
    PolygonField = 1,
    VertexField = 2,
    LightField = 4,
    RowField = 8,
    ColumnField = 16,
    StatusField = 32,
    ScanlineField = 64,
    XField = 128,
    YField = 256,
    ChoicesField = 512,
};

// Where else than its panels a quantity can be read: the ledger's cells of its polygon, and
// the viewport's marks (a light's arrow, a polygon's normal, a pixel's readout, the statuses
// the wireframe draws).
enum QuantityShows : unsigned {
    ShowsLedgerNormal = 1,
    ShowsLedgerCosine = 2,
    ShowsLedgerColour = 4,
    ShowsLedgerDrawn = 8,
    ShowsLedgerKept = 16,
    ShowsViewLight = 32,
    ShowsViewNormal = 64,
    ShowsPixel = 128,
    ShowsStatuses = 256,
    ShowsMistakes = 512, // the status bar's settings, which name a run's mistakes
};

// How the panels show a question still to come: always, or while they show its polygon or
// its pixel.
enum class QuantityScope { All, ThePolygon, ThePixel };

// One quantity a lesson may ask for: the one place its name, fields, parts, the panels that
// reveal it and its evaluation are written. The lesson reader, the Lesson panel's "Predict
// first" covers, the handouts and the CLI read this table.
struct QuantityInfo {
    QuantityKind kind;
    const char* name;         // as lesson files write it: "screen-vertex"
    unsigned fields;          // QuantityField bits it needs
    const char* parts;        // its numbers' names, "x y z", "xL zL xR zR"; "" for one number
    const char* panels;       // the panels that show it, as lessons name them, space separated
    const char* laterPanels;  // those covered for a question still to come...
    QuantityScope laterScope; // ...always, or while they show its polygon or pixel
    unsigned shows;           // QuantityShows bits: what else is withheld while it is asked
    bool drawnOnly;           // only a visible polygon has it
    QuantityValue (*evaluate)(const Quantity&, const Cursor&);
};
const std::vector<QuantityInfo>& quantityTable(); // in QuantityKind's order
const QuantityInfo& quantityInfo(QuantityKind kind);
const QuantityInfo* quantityNamed(std::string_view name); // null when there is none
std::vector<std::string> fieldNames(unsigned fields);     // {"polygon", "vertex"}

// A field a quantity may need: its bit, its name in lesson files and the member it fills (none
// for status and choices, which are not numbers). The one list of them.
struct QuantityFieldInfo {
    unsigned bit;
    const char* name;
    int Quantity::*member;
};
const std::vector<QuantityFieldInfo>& quantityFieldTable();
// The member a number field of that name fills, or null.
int* quantityFieldMember(Quantity& quantity, std::string_view name);

// What each of a quantity's `count` numbers is called, for a student's feedback: x, y, z of a
// vector, r, g, b of a colour, xL, zL, xR, zR of an edge row; "part k" otherwise.
std::vector<std::string> partNames(const Quantity& quantity, size_t count);

} // namespace pipestep
