// SPDX-License-Identifier: MIT
#pragma once

#include "folderupdate.h"
#include "quantity.h"
#include "step.h"
#include "trace.h"

#include <QByteArray>

#include <cstdint>
#include <utility>
#include <vector>

namespace pipestep {

// vertices.csv: polygon,vertex,x,y,z in screen space, every polygon in file order; the
// coordinates from the Fit step on (empty before: there are no screen vertices yet).
// Written into `sink` a piece at a time (false if it refused one), or made whole.
bool writeVerticesCsv(const Trace& trace, int64_t step, const WriteSink& sink);
QByteArray verticesCsv(const Trace& trace, int64_t step);

// edges.csv: polygon,y,xL,zL,xR,zR for every row of the edge list of every visible polygon
// drawn up to `step` (the one being drawn, its rows up to the step's scanline), in the
// convention in force, for a spreadsheet beside a student's own edge lists.
bool writeEdgesCsv(const Trace& trace, const Step& step, const WriteSink& sink);
QByteArray edgesCsv(const Trace& trace, const Step& step);

// polygons.csv: polygon,status,nx,ny,nz,cos[,cos2...],r,g,b,pixels_drawn,pixels_final with the
// unit normal, as known at `step`: status and normal from Cull on, cosines and colour from the
// polygon's Shade step on, the pixel counts as of the step.
// The ledger's Copy as CSV writes the same table, for the rows it shows: `polygons` in their
// order (empty: every polygon in file order), and what a lesson's question still keeps back
// written as "?" (`withheld`: a polygon and its PolygonsCsvPart bits).
// (The bits of the ledger's cells an AnswerGuard keeps back.)
enum PolygonsCsvPart : unsigned {
    CsvNormal = ShowsLedgerNormal,
    CsvCosine = ShowsLedgerCosine,
    CsvColour = ShowsLedgerColour,
    CsvDrawn = ShowsLedgerDrawn,
    CsvKept = ShowsLedgerKept,
};
struct PolygonsCsvRows {
    std::vector<int> polygons;
    std::vector<std::pair<int, unsigned>> withheld;
};
bool writePolygonsCsv(const Trace& trace, int64_t step, const std::vector<uint32_t>& pixelsDrawn,
                      const std::vector<uint32_t>& pixelsOwned, const PolygonsCsvRows& rows,
                      const WriteSink& sink);
QByteArray polygonsCsv(const Trace& trace, int64_t step, const std::vector<uint32_t>& pixelsDrawn,
                       const std::vector<uint32_t>& pixelsOwned, const PolygonsCsvRows& rows = {});

} // namespace pipestep
