// SPDX-License-Identifier: MIT
#pragma once

#include <vector>

class QPagedPaintDevice;
class QTextDocument;

namespace pipestep {

// Page breaks put into `doc` where printing it on `device` (as QTextDocument::print() lays a
// document out: 2 cm margins, the device's pages) would cut what belongs together: a question
// stays with its answer line, a table whole with the words that lead into it (a formula, a
// heading). Only what fits on one page is kept whole. Returns the numbers of the blocks a break
// went before, in order.
std::vector<int> keepTogether(QTextDocument& doc, QPagedPaintDevice& device);

} // namespace pipestep
