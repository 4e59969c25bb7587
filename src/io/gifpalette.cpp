// SPDX-License-Identifier: MIT
#include "gifpalette.h"

#include <algorithm>
#include <array>

namespace pipestep {

void GifPalette::add(const QImage& frame)
{
    // A run of one colour counted at once: frames are mostly long runs.
    for (int y = 0; y < frame.height(); ++y) {
        const auto* line = reinterpret_cast<const QRgb*>(frame.constScanLine(y));
        int x = 0;
        while (x < frame.width()) {
            const QRgb colour = line[x] & 0xffffff;
            int end = x + 1;
            while (end < frame.width() && (line[end] & 0xffffff) == colour)
                ++end;
            m_counts[colour] += end - x;
            x = end;
        }
    }
}

void GifPalette::add(QRgb colour, uint64_t pixels)
{
    m_counts[colour & 0xffffff] += std::max<uint64_t>(1, pixels);
}

namespace {
struct Counted {
    QRgb colour;
    uint64_t pixels;
};
int channel(QRgb colour, int c)
{
    return (colour >> (16 - 8 * c)) & 0xff;
}

// A box of colours, cut at its weighted median along its widest channel.
struct Box {
    size_t begin, end; // in the colours' vector
    int widest = 0;    // channel, 0 red .. 2 blue
    int range = 0;

    void measure(const std::vector<Counted>& colours)
    {
        std::array<int, 3> low{255, 255, 255}, high{0, 0, 0};
        for (size_t i = begin; i < end; ++i)
            for (int c = 0; c < 3; ++c) {
                low[c] = std::min(low[c], channel(colours[i].colour, c));
                high[c] = std::max(high[c], channel(colours[i].colour, c));
            }
        range = -1;
        for (int c = 0; c < 3; ++c)
            if (high[c] - low[c] > range) {
                range = high[c] - low[c];
                widest = c;
            }
    }
};
} // namespace

void GifPalette::keep(QRgb colour)
{
    colour &= 0xffffff;
    if (std::find(m_kept.begin(), m_kept.end(), colour) == m_kept.end() &&
        static_cast<int>(m_kept.size()) < kMostColours / 4)
        m_kept.push_back(colour);
}

std::vector<QRgb> GifPalette::colours() const
{
    std::vector<Counted> colours;
    colours.reserve(m_counts.size());
    for (const auto& [colour, pixels] : m_counts)
        if (exact() || std::find(m_kept.begin(), m_kept.end(), colour) == m_kept.end())
            colours.push_back({colour, pixels});
    // In one order whatever the hash's, so that the same frames make the same file.
    std::sort(colours.begin(), colours.end(),
              [](const Counted& a, const Counted& b) { return a.colour < b.colour; });
    std::vector<QRgb> palette;
    if (exact()) {
        for (const Counted& c : colours)
            palette.push_back(0xff000000 | c.colour);
        return palette;
    }

    // The kept colours first, as they are; the others cut into the rest of the palette.
    for (QRgb colour : m_kept)
        palette.push_back(0xff000000 | colour);
    const int room = kMostColours - static_cast<int>(m_kept.size());
    if (colours.empty())
        return palette;
    std::vector<Box> boxes{{0, colours.size()}};
    boxes[0].measure(colours);
    while (static_cast<int>(boxes.size()) < room) {
        // The box with the widest spread of colours is cut next.
        auto widest = std::max_element(boxes.begin(), boxes.end(), [](const Box& a, const Box& b) {
            return a.range < b.range;
        });
        if (widest->range <= 0)
            break;
        Box& box = *widest;
        const int c = box.widest;
        std::sort(colours.begin() + box.begin, colours.begin() + box.end,
                  [c](const Counted& a, const Counted& b) {
                      return channel(a.colour, c) < channel(b.colour, c);
                  });
        uint64_t total = 0;
        for (size_t i = box.begin; i < box.end; ++i)
            total += colours[i].pixels;
        uint64_t below = 0;
        size_t cut = box.begin;
        while (cut + 1 < box.end && below + colours[cut].pixels <= total / 2)
            below += colours[cut++].pixels;
        cut = std::clamp(cut, box.begin + 1, box.end - 1);
        // Never between two colours with the same value on that channel.
        while (cut > box.begin + 1 &&
               channel(colours[cut - 1].colour, c) == channel(colours[cut].colour, c))
            --cut;
        while (cut < box.end - 1 &&
               channel(colours[cut - 1].colour, c) == channel(colours[cut].colour, c))
            ++cut;
        Box upper{cut, box.end};
        box.end = cut;
        box.measure(colours);
        upper.measure(colours);
        boxes.push_back(upper);
    }
    for (const Box& box : boxes) {
        std::array<double, 3> sum{};
        double weight = 0;
        for (size_t i = box.begin; i < box.end; ++i) {
            for (int c = 0; c < 3; ++c)
                sum[c] += static_cast<double>(colours[i].pixels) * channel(colours[i].colour, c);
            weight += static_cast<double>(colours[i].pixels);
        }
        palette.push_back(qRgb(static_cast<int>(sum[0] / weight + 0.5),
                               static_cast<int>(sum[1] / weight + 0.5),
                               static_cast<int>(sum[2] / weight + 0.5)));
    }
    return palette;
}

} // namespace pipestep
