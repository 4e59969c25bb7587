// SPDX-License-Identifier: MIT
#pragma once

#include "edgelist.h"
#include "framebuffer.h"
#include "writelog.h"

#include <cstdint>
#include <limits>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace pipestep {

// Stage 4c for one row of a flat-shaded polygon, when nothing is logged write by write: the
// same depths and tests as the pixel loop, four pixel centres at a time (SSE2, which every
// x86-64 has). Each lane computes zL + (centre - xL) * dzdx in double and rounds it to a float,
// the very operations depthAlong does, so the z-buffer holds the same bits either way.
// When TracksOwners, `overwrite(previousOwner, pixels)` is told of the drawn pixels that change
// hands, a run of them with one owner at a time: a counter decremented at every pixel would
// wait for its own last store. Returns how many writes passed.
template <bool TracksOwners, class Overwrite>
uint32_t flatRow(int32_t polygon, const EdgeRow& row, PixelSpan covered, double dzdx,
                 FrameBuffer& buffers, Overwrite overwrite)
{
    int32_t lost = -1;
    uint32_t lostPixels = 0;
    auto take = [&](int32_t previousOwner, uint32_t pixels) {
        if (previousOwner != lost) {
            if (lostPixels)
                overwrite(lost, lostPixels);
            lost = previousOwner;
            lostPixels = 0;
        }
        lostPixels += pixels;
    };
    float* depth = buffers.depth.data() + buffers.rowStart(row.y);
    int32_t* owner = buffers.owner.data() + buffers.rowStart(row.y);
    const float empty = buffers.rule.empty;
    const bool farthest = buffers.rule.farthest;
    uint32_t drawn = 0;
    int x = covered.first;
    double centre = x + 0.5;
#if defined(__SSE2__)
    const __m128d xL = _mm_set1_pd(row.xL), zL = _mm_set1_pd(row.zL), slope = _mm_set1_pd(dzdx);
    const __m128d four = _mm_set1_pd(4.0);
    const __m128 infinity = _mm_set1_ps(empty);
    const __m128i mine = _mm_set1_epi32(polygon);
    __m128d centres01 = _mm_set_pd(centre + 1.0, centre);
    __m128d centres23 = _mm_set_pd(centre + 3.0, centre + 2.0);
    for (; x + 4 <= covered.end; x += 4, centre += 4.0) {
        const __m128d z01 = _mm_add_pd(zL, _mm_mul_pd(_mm_sub_pd(centres01, xL), slope));
        const __m128d z23 = _mm_add_pd(zL, _mm_mul_pd(_mm_sub_pd(centres23, xL), slope));
        centres01 = _mm_add_pd(centres01, four);
        centres23 = _mm_add_pd(centres23, four);
        const __m128 z = _mm_movelh_ps(_mm_cvtpd_ps(z01), _mm_cvtpd_ps(z23));
        const __m128 before = _mm_loadu_ps(depth + x);
        // Keep the nearest surface (a depth-reversed run the farthest).
        const __m128 passed = farthest ? _mm_cmplt_ps(before, z) : _mm_cmplt_ps(z, before);
        const int lanes = _mm_movemask_ps(passed);
        if (lanes == 0)
            continue;
        // Only a drawn pixel has an owner to lose.
        if constexpr (TracksOwners) {
            const int takenLanes =
                _mm_movemask_ps(_mm_and_ps(passed, _mm_cmpneq_ps(before, infinity)));
            if (takenLanes == 0xF && owner[x] == owner[x + 3] && owner[x] == owner[x + 1] &&
                owner[x] == owner[x + 2]) {
                take(owner[x], 4); // the usual case where a surface covers another
            } else if (takenLanes) {
                for (int lane = 0; lane < 4; ++lane)
                    if (takenLanes & (1 << lane))
                        take(owner[x + lane], 1);
            }
        }
        _mm_storeu_ps(depth + x, _mm_or_ps(_mm_and_ps(passed, z), _mm_andnot_ps(passed, before)));
        if (lanes == 0xF) {
            _mm_storeu_si128(reinterpret_cast<__m128i*>(owner + x), mine);
            drawn += 4;
        } else {
            const __m128i mask = _mm_castps_si128(passed);
            const __m128i old = _mm_loadu_si128(reinterpret_cast<const __m128i*>(owner + x));
            _mm_storeu_si128(reinterpret_cast<__m128i*>(owner + x),
                             _mm_or_si128(_mm_and_si128(mask, mine), _mm_andnot_si128(mask, old)));
            drawn += static_cast<uint32_t>(((lanes >> 0) & 1) + ((lanes >> 1) & 1) +
                                           ((lanes >> 2) & 1) + ((lanes >> 3) & 1));
        }
    }
#endif
    for (; x < covered.end; ++x, centre += 1.0) {
        const float z = depthAlong(row.xL, row.zL, dzdx, centre);
        const float before = depth[x];
        if (farthest ? before < z : z < before) {
            if (TracksOwners && before != empty)
                take(owner[x], 1);
            depth[x] = z;
            owner[x] = polygon;
            ++drawn;
        }
    }
    if (lostPixels)
        overwrite(lost, lostPixels);
    return drawn;
}

} // namespace pipestep
