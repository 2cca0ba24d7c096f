#include "render/state/ratio_writer.h"

#include <algorithm>
#include <cmath>

#include "core/parallel.h"

namespace dlls {

void RatioWriter::plan(const ShadowLayer *fine, const PenumbraSampler *penumbra,
                       const ShadowLayer *coarse, const TileWindow &fp) {
    cv_ = {0, 0, 0, 0};
    cw_ = ci0_ = ci1_ = 0;
    rowLit_.clear();
    fine_ = fine ? &fine->shadows() : nullptr;
    fineLayer_ = fine;
    penumbra_ = penumbra;
    coarse_ = coarse ? &coarse->shadows() : nullptr;
    coarseLayer_ = coarse;
    planes_ = coarseLayer_ && coarseLayer_->tinted() ? 3 : 1;
    TileWindow touched = coarse_ ? coarse_->touched() : TileWindow{0, 0, 0, 0};
    for (int c = 1; coarse_ && c < planes_; ++c)
        touched = unite(touched, coarseLayer_->channel(c).touched());
    // The coarse visibility over its touched window, padded by one cell of edge values.
    if (!fine_ && coarse_ && !emptyWindow(touched)) {
        const TileWindow &t = touched, &r = coarse_->region();
        cv_ = {t.x0 - 1, t.y0 - 1, t.x1 + 1, t.y1 + 1};
        cw_ = cv_.x1 - cv_.x0;
        const size_t plane = size_t(cw_) * (cv_.y1 - cv_.y0);
        coarseRows_.resize(plane * planes_);
        for (int c = 0; c < planes_; ++c) {
            const HardShadows &passes = coarseLayer_->channel(c);
            for (int b = cv_.y0; b < cv_.y1; ++b)
                for (int a = cv_.x0; a < cv_.x1; ++a)
                    coarseRows_[c * plane + size_t(b - cv_.y0) * cw_ + (a - cv_.x0)] =
                        passes.visibility(std::clamp(a, r.x0, r.x1 - 1),
                                          std::clamp(b, r.y0, r.y1 - 1));
        }
    } else {
        coarse_ = nullptr;
    }
    // Per output column: its coarse taps (the same on every row); per coarse row: whether it is
    // lit throughout (two such rows make a row of output lit).
    if (coarse_) {
        const int f = coarseLayer_->factor();
        ci0_ = std::max(fp.x0, cv_.x0 * f + f / 2);
        ci1_ = std::max(ci0_, std::min(fp.x1, (cv_.x1 - 1) * f + f / 2));
        taps_ = coarseTaps(ci0_, ci1_, f, cv_.x0, cv_.x1);
        const size_t plane = size_t(cw_) * (cv_.y1 - cv_.y0);
        for (int b = cv_.y0; b < cv_.y1; ++b) {
            bool lit = true;
            for (int c = 0; c < planes_ && lit; ++c) {
                const float *row = &coarseRows_[c * plane + size_t(b - cv_.y0) * cw_];
                lit = std::all_of(row, row + cw_, [](float v) { return v == 1; });
            }
            rowLit_.push_back(lit);
        }
    }
}

void RatioWriter::writeRows(const RenderInputs &in, const UnshadowedImage *e0, const TileWindow &fp,
                            int y0, int y1, float *out, int64_t rowFloats) const {
    const TileWindow &win = in.window;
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
                if (fine_) {
                    const TileWindow &r = fine_->region();
                    // A tinted light's passes per channel (else the three are `fine`).
                    const HardShadows *channel[3] = {fine_, &fineLayer_->channel(1),
                                                     &fineLayer_->channel(2)};
                    const bool tinted = fineLayer_->tinted();
                    auto hardAt = [&](int i, float hard[3]) {
                        hard[0] = fine_->visibility(i, j);
                        hard[1] = tinted ? channel[1]->visibility(i, j) : hard[0];
                        hard[2] = tinted ? channel[2]->visibility(i, j) : hard[0];
                    };
                    const TileWindow &touched = penumbra_->window();
                    if (j < touched.y0 || j >= touched.y1) continue;
                    // Only where some pass found a shadow, or a penumbra was sampled, does the
                    // ratio differ from 1.
                    const int i0 = std::max(fp.x0, touched.x0), i1 = std::min(fp.x1, touched.x1);
                    const double passes = fine_->meanPasses();
                    // The row's slots, indexed by i - r.x0 (no pointer before the array).
                    const int32_t *slots = penumbra_->classified()
                                               ? penumbra_->slots(size_t(j - r.y0) * (r.x1 - r.x0))
                                               : nullptr;
                    for (int i = i0; i < i1; ++i) {
                        float *p = px + int64_t(i - fp.x0) * 3;
                        // Outside penumbrae, and in penumbra pixels with fewer than 8 samples
                        // (noisier than the passes; their sums start at their first visit),
                        // the passes' visibility.
                        const int32_t slot = slots ? slots[i - r.x0] : -1;
                        const double taken = slot >= 0 ? penumbra_->samplesIn(slot) : 0;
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
                        const PenumbraSums &s = penumbra_->sums(slot);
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
                } else if (coarse_) {
                    const int f = coarseLayer_->factor();
                    // Bilinear from the padded coarse visibility (no clamps in the loop); pixels
                    // whose four cells are not all in it are lit.
                    const double y = (j + 0.5) / f - 0.5;
                    const int b = int(std::floor(y));
                    if (b < cv_.y0 || b + 1 >= cv_.y1) continue;
                    const float fy = float(y - b);
                    if (rowLit_[size_t(b - cv_.y0)] && rowLit_[size_t(b + 1 - cv_.y0)]) continue;
                    const size_t plane = size_t(cw_) * (cv_.y1 - cv_.y0);
                    for (int q = 0; q < planes_; ++q) {
                        // One plane multiplies every channel, or (tinted) plane q channel q.
                        const int c0 = planes_ == 1 ? 0 : q, c1 = planes_ == 1 ? 3 : q + 1;
                        const float *r0 = &coarseRows_[q * plane + size_t(b - cv_.y0) * cw_];
                        const float *r1 = r0 + cw_;
                        for (int i = ci0_; i < ci1_; ++i) {
                            const int a = taps_.cell[size_t(i - ci0_)];
                            const float fx = taps_.weight[size_t(i - ci0_)];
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
