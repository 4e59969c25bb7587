#pragma once

#include "trace.h"

#include <QByteArray>

#include <cstdint>
#include <vector>

namespace pipestep {

// vertices.csv: polygon,vertex,x,y,z in screen space, every polygon in file order; the
// coordinates from the Fit step on (empty before: there are no screen vertices yet).
QByteArray verticesCsv(const Trace& trace, int64_t step);

// polygons.csv: polygon,status,nx,ny,nz,cos[,cos2...],r,g,b,pixels_drawn,pixels_final with the
// unit normal, as known at `step`: status and normal from Cull on, cosines and colour from the
// polygon's Shade step on, the pixel counts as of the step.
QByteArray polygonsCsv(const Trace& trace, int64_t step, const std::vector<uint32_t>& pixelsDrawn,
                       const std::vector<uint32_t>& pixelsOwned);

} // namespace pipestep
