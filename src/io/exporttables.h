#pragma once

#include "trace.h"

#include <QByteArray>

#include <cstdint>
#include <vector>

namespace pipestep {

// vertices.csv: polygon,vertex,x,y,z in screen space, every polygon in file order.
QByteArray verticesCsv(const Trace& trace);

// polygons.csv: polygon,status,nx,ny,nz,cos[,cos2...],r,g,b,pixels_drawn,pixels_final with the
// unit normal; cosines and colour only where the polygon is visible; the pixel counts as of
// the exported step.
QByteArray polygonsCsv(const Trace& trace, const std::vector<uint32_t>& pixelsDrawn,
                       const std::vector<uint32_t>& pixelsOwned);

} // namespace pipestep
