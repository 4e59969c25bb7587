// SPDX-License-Identifier: MIT
#pragma once

#include <QImage>
#include <QRgb>

#include <cstdint>
#include <unordered_map>
#include <vector>

namespace pipestep {

// The 256 colours of an animation's GIF, chosen from the colours its frames show: every one of
// them when there are few enough (a flat-shaded run's polygons, the background, the captions),
// else a median cut of them, each box's colours weighted by how many pixels show them.
class GifPalette {
public:
    // A GIF has 256 indices; one is kept for "unchanged since the last frame".
    static constexpr int kMostColours = 255;

    // Counts the colours of a frame (RGB32), or of a colour known to appear `pixels` times.
    void add(const QImage& frame);
    void add(QRgb colour, uint64_t pixels);
    // A colour the palette holds exactly whatever else it cuts: the pictures' fixed ones (a
    // legend's white, the caption's greys, the marks), at most a quarter of the palette.
    void keep(QRgb colour);
    int distinctColours() const { return static_cast<int>(m_counts.size()); }
    bool exact() const { return distinctColours() <= kMostColours; }

    // The colours, at most kMostColours: all of them when exact.
    std::vector<QRgb> colours() const;

private:
    std::unordered_map<QRgb, uint64_t> m_counts; // 0xRRGGBB
    std::vector<QRgb> m_kept;
};

} // namespace pipestep
