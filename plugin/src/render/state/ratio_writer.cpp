#include "render/state/ratio_writer.h"

#include <algorithm>
#include <cmath>

#include "core/parallel.h"

namespace dlls {

void RatioWriter::plan(const ShadowLayer *fineLayer, const PenumbraSampler *penumbra,
                       const ShadowLayer *coarseLayer, const TileWindow &fp) {
    RatioWriter &plan = *this;  // (its buffers keep their capacity from the last write)
    plan.cv = {0, 0, 0, 0};
    plan.cw = plan.ci0 = plan.ci1 = 0;
    plan.rowLit.clear();
    plan.fine = fineLayer ? &fineLayer->shadows() : nullptr;
    plan.fineLayer = fineLayer;
    plan.penumbra = penumbra;
    plan.coarse = coarseLayer ? &coarseLayer->shadows() : nullptr;
    plan.coarseLayer = coarseLayer;
    const HardShadows *fine = plan.fine, *coarse = plan.coarse;
    TileWindow &cv = plan.cv;
    std::vector<float> &coarseRows = plan.coarseRows;
    int &cw = plan.cw;
    plan.planes = coarseLayer && coarseLayer->tinted() ? 3 : 1;
    TileWindow touched = coarse ? coarse->touched() : TileWindow{0, 0, 0, 0};
    for (int c = 1; coarse && c < plan.planes; ++c)
        touched = unite(touched, coarseLayer->channel(c).touched());
    // The coarse visibility over its touched window, padded by one cell of edge values.
    if (!fine && coarse && !emptyWindow(touched)) {
        const TileWindow &t = touched, &r = coarse->region();
        cv = {t.x0 - 1, t.y0 - 1, t.x1 + 1, t.y1 + 1};
        cw = cv.x1 - cv.x0;
        const size_t plane = size_t(cw) * (cv.y1 - cv.y0);
        coarseRows.resize(plane * plan.planes);
        for (int c = 0; c < plan.planes; ++c) {
            const HardShadows &passes = coarseLayer->channel(c);
            for (int b = cv.y0; b < cv.y1; ++b)
                for (int a = cv.x0; a < cv.x1; ++a)
                    coarseRows[c * plane + size_t(b - cv.y0) * cw + (a - cv.x0)] =
                        passes.visibility(std::clamp(a, r.x0, r.x1 - 1),
                                          std::clamp(b, r.y0, r.y1 - 1));
        }
    } else {
        plan.coarse = coarse = nullptr;
    }
    // Per output column: its coarse taps (the same on every row); per coarse row: whether it is
    // lit throughout (two such rows make a row of output lit).
    CoarseTaps &taps = plan.taps;
    std::vector<uint8_t> &rowLit = plan.rowLit;
    int &ci0 = plan.ci0, &ci1 = plan.ci1;
    if (coarse) {
        const int f = coarseLayer->factor();
        ci0 = std::max(fp.x0, cv.x0 * f + f / 2);
        ci1 = std::max(ci0, std::min(fp.x1, (cv.x1 - 1) * f + f / 2));
        taps = coarseTaps(ci0, ci1, f, cv.x0, cv.x1);
        const size_t plane = size_t(cw) * (cv.y1 - cv.y0);
        for (int b = cv.y0; b < cv.y1; ++b) {
            bool lit = true;
            for (int c = 0; c < plan.planes && lit; ++c) {
                const float *row = &coarseRows[c * plane + size_t(b - cv.y0) * cw];
                lit = std::all_of(row, row + cw, [](float v) { return v == 1; });
            }
            rowLit.push_back(lit);
        }
    }
}

void RatioWriter::writeRows(const RenderInputs &in, const UnshadowedImage *e0, const TileWindow &fp,
                            int y0, int y1, float *out, int64_t rowFloats) const {
    const RatioWriter &plan = *this;
    const TileWindow &win = in.window;
    const HardShadows *fine = plan.fine, *coarse = plan.coarse;
    const TileWindow &cv = plan.cv;
    const std::vector<float> &coarseRows = plan.coarseRows;
    const int cw = plan.cw, ci0 = plan.ci0, ci1 = plan.ci1;
    const CoarseTaps &taps = plan.taps;
    const std::vector<uint8_t> &rowLit = plan.rowLit;
    parallelTiles(
        {0, std::max(y0, win.y0), 1, std::min(y1, win.y1)}, 8, in.threads,
        [&](const TileWindow &t) {
            for (int j = t.y0; j < t.y1; ++j) {
                float *row = out + int64_t(j - win.y0) * rowFloats;
                const bool dark = j < fp.y0 || j >= fp.y1 || fp.x0 >= fp.x1;
                if (dark) {
                    if (e0) std::fill(row, row + int64_t(win.x1 - win.x0) * 3, 0.0f);
                    continue;
                }
                float *px = row + int64_t(fp.x0 - win.x0) * 3;
                if (e0) {
                    // Beside the footprint: exactly dark.
                    std::fill(row, row + int64_t(fp.x0 - win.x0) * 3, 0.0f);
                    std::fill(row + int64_t(fp.x1 - win.x0) * 3, row + int64_t(win.x1 - win.x0) * 3,
                              0.0f);
                    e0->row(j, px);
                }
                if (fine) {
                    const TileWindow &r = fine->region();
                    // A tinted light's passes per channel (else the three are `fine`).
                    const HardShadows *channel[3] = {fine, &plan.fineLayer->channel(1),
                                                     &plan.fineLayer->channel(2)};
                    const bool tinted = plan.fineLayer->tinted();
                    auto hardAt = [&](int i, float hard[3]) {
                        hard[0] = fine->visibility(i, j);
                        hard[1] = tinted ? channel[1]->visibility(i, j) : hard[0];
                        hard[2] = tinted ? channel[2]->visibility(i, j) : hard[0];
                    };
                    const PenumbraSampler &penumbra_ = *plan.penumbra;
                    const TileWindow &touched = penumbra_.window();
                    if (j < touched.y0 || j >= touched.y1) continue;
                    // Only where some pass found a shadow, or a penumbra was sampled, does the
                    // ratio differ from 1.
                    const int i0 = std::max(fp.x0, touched.x0), i1 = std::min(fp.x1, touched.x1);
                    const double passes = fine->meanPasses();
                    // The row's slots, indexed by i - r.x0 (no pointer before the array).
                    const int32_t *slots = penumbra_.classified()
                                               ? penumbra_.slots(size_t(j - r.y0) * (r.x1 - r.x0))
                                               : nullptr;
                    for (int i = i0; i < i1; ++i) {
                        float *p = px + int64_t(i - fp.x0) * 3;
                        // Outside penumbrae, and in penumbra pixels with fewer than 8 samples
                        // (noisier than the passes; their sums start at their first visit),
                        // the passes' visibility.
                        const int32_t slot = slots ? slots[i - r.x0] : -1;
                        const double taken = slot >= 0 ? penumbra_.samplesIn(slot) : 0;
                        float hard[3];
                        hardAt(i, hard);
                        if (taken < 8) {
                            for (int c = 0; c < 3; ++c)
                                if (hard[c] != 1) p[c] *= hard[c];
                            continue;
                        }
                        // The sampled ratio, with the K hard passes as a prior worth K samples
                        // fading to none at 2K samples: the first samples cannot make the
                        // estimate worse than the passes, and from 2K on the estimate is the
                        // sampled ratio alone (unbiased).
                        const PenumbraSums &s = penumbra_.sums(slot);
                        if (taken >= 2 * passes) {
                            for (int c = 0; c < 3; ++c) {
                                const double den = s.weight(c);
                                p[c] *= float(den > 0 ? s.visibleWeight(c) / den : hard[c]);
                            }
                            continue;
                        }
                        const double prior = passes - taken / 2;
                        const double norm = 1 / (prior + taken);
                        for (int c = 0; c < 3; ++c) {
                            const double den = s.weight(c);
                            const double mc = den > 0 ? s.visibleWeight(c) / den : hard[c];
                            p[c] *= float((prior * double(hard[c]) + taken * mc) * norm);
                        }
                    }
                } else if (coarse) {
                    const int f = plan.coarseLayer->factor();
                    // Bilinear from the padded coarse visibility (no clamps in the loop); pixels
                    // whose four cells are not all in it are lit.
                    const double y = (j + 0.5) / f - 0.5;
                    const int b = int(std::floor(y));
                    if (b < cv.y0 || b + 1 >= cv.y1) continue;
                    const float fy = float(y - b);
                    if (rowLit[size_t(b - cv.y0)] && rowLit[size_t(b + 1 - cv.y0)]) continue;
                    const size_t plane = size_t(cw) * (cv.y1 - cv.y0);
                    for (int q = 0; q < plan.planes; ++q) {
                        // One plane multiplies every channel, or (tinted) plane q channel q.
                        const int c0 = plan.planes == 1 ? 0 : q, c1 = plan.planes == 1 ? 3 : q + 1;
                        const float *r0 = &coarseRows[q * plane + size_t(b - cv.y0) * cw];
                        const float *r1 = r0 + cw;
                        for (int i = ci0; i < ci1; ++i) {
                            const int a = taps.cell[size_t(i - ci0)];
                            const float fx = taps.weight[size_t(i - ci0)];
                            const float top = r0[a] + (r0[a + 1] - r0[a]) * fx;
                            const float v = top + (r1[a] + (r1[a + 1] - r1[a]) * fx - top) * fy;
                            if (v == 1) continue;
                            float *p = px + int64_t(i - fp.x0) * 3;
                            for (int c = c0; c < c1; ++c) p[c] *= v;
                        }
                    }
                }
            }
        },
        nullptr);
}

}  // namespace dlls
