// field_lines.h: what the field passes (render/shadows/field_shadow_pass.h) share: an occluder's
// run along a line, a line being walked (its receivers, difference arrays and the samples met), and
// how a walked line becomes transmittances. Internal to the field passes.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <span>
#include <utility>
#include <vector>

#include "render/shadows/occluder_field.h"
#include "scene/occluders.h"

namespace dlls::field_lines {

// -log transmittance in integer units of 2^-40; below e^-40 an object counts as opaque.
inline constexpr double kLogUnit = 1099511627776.0;
inline constexpr double kOpaqueLog = 40;
inline constexpr int kBundle = 32;  // lines walked side by side

// What one occluder does to a ray in a pass.
struct RunOfOccluder {
    // Parallel rays: its heights' run along the line (min and max of z D).
    double near = 0, far = 0;
    // Converging rays (a ray at height z is at t (1 - z a) from the centre): the ray of
    // receiver t meets position t_c at a height in the run iff t in [t_c low, t_c high].
    double low = 1, high = 1;
    int64_t log = 0;  // quantized -log transmittance (partial occluders)
    bool opaque = false, casts = false;
    double bottom = 0, d = 0, a = 0;  // what a cell's own top needs (atTop)

    // The run of a profiled occluder's cell whose top is `top`.
    RunOfOccluder atTop(double top) const {
        RunOfOccluder r = *this;
        r.near = std::min(bottom * d, top * d);
        r.far = std::max(bottom * d, top * d);
        r.high = 1 / (1 - top * a);
        r.casts = casts && top > bottom;
        return r;
    }
};

// d: the receivers' position change per unit height (parallel rays); a: the convergence per
// unit height (converging rays; 0 for parallel ones).
inline std::vector<RunOfOccluder> runsOf(const OccluderSet &set, double d, double a) {
    std::vector<RunOfOccluder> runs(set.occluders().size());
    for (size_t o = 0; o < runs.size(); ++o) {
        const Occluder &oc = set.occluders()[o];
        RunOfOccluder &r = runs[o];
        const double bottom = std::max(oc.bottom, 0.0), top = oc.top;
        if (!(top > 0) || oc.transmittance() >= 1) continue;
        const double log = oc.transmittance() > 0 ? -std::log(oc.transmittance()) : kOpaqueLog + 1;
        r.opaque = log > kOpaqueLog;
        r.log = r.opaque ? 0 : std::llround(log * kLogUnit);
        if (!r.opaque && r.log == 0) continue;  // (transmits all but 2^-40)
        r.casts = true;
        r.bottom = bottom;
        r.d = d;
        r.a = a;
        r.near = std::min(bottom * d, top * d);
        r.far = std::max(bottom * d, top * d);
        r.low = 1 / (1 - bottom * a);
        r.high = 1 / (1 - top * a);
    }
    return runs;
}

// One line of a bundle: its receivers (in order along it), difference arrays, the run of
// cells of one resting opaque object being gathered, and the other occluders' samples met.
struct LineWalk {
    int k = 0, from = 1, to = 0;      // the line, and the cells it walks
    std::vector<double> pos;          // its receivers: position along it
    std::vector<uint32_t> receivers;  // and pixel index
    std::vector<int32_t> opaque;      // counts of opaque cover (difference array)
    std::vector<int64_t> partial;     // sums of quantized -log transmittance (likewise)
    uint32_t runObject = OccluderField::kNone;
    int runLo = 0, runHi = 0;
    bool any = false;
    struct Sample {
        int cell;
        uint32_t occluder;
        float top;  // a profiled occluder's top over the cell (NaN: its own top)
    };
    std::vector<Sample> others;  // in walk order

    void clear(int line) {
        k = line;
        pos.clear();
        receivers.clear();
        others.clear();
        runObject = OccluderField::kNone;
        any = false;
        from = 1, to = 0;
    }
    // Receivers with position in [lo, hi] (closed) or [lo, hi) (open).
    void range(double lo, double hi, bool open, int &r0, int &r1) const {
        r0 = int(std::lower_bound(pos.begin(), pos.end(), lo) - pos.begin());
        r1 = int((open ? std::lower_bound(pos.begin(), pos.end(), hi)
                       : std::upper_bound(pos.begin(), pos.end(), hi)) -
                 pos.begin()) -
             1;
    }
    void addOpaque(int r0, int r1) {
        any = true;
        ++opaque[size_t(r0)];
        --opaque[size_t(r1) + 1];
    }
};

// Per thread: a bundle's lines, and each object's coverage so far on the line being finished.
struct LineScratch {
    std::vector<LineWalk> bundle;
    std::vector<uint64_t> line;  // per occluder: the last line it touched
    std::vector<int32_t> edge;   // per occluder: where its coverage on that line ends (begins)
    uint64_t lines = 0;
};

// Casts w's run of cells (hidden(w, run, lo, hi, r0, r1): the receivers cells [lo, hi] of the
// run's object hide).
template <class Hidden>
void flushRun(LineWalk &w, const std::vector<RunOfOccluder> &runs, Hidden &&hidden) {
    if (w.runObject == OccluderField::kNone) return;
    const RunOfOccluder &r = runs[w.runObject];
    w.runObject = OccluderField::kNone;
    if (!r.casts) return;
    int r0, r1;
    hidden(w, r, w.runLo, w.runHi, r0, r1);
    if (r0 <= r1) w.addOpaque(r0, r1);
}

// Moves cell `cell`'s resting opaque occluder `tallest` into w's run, casting the run it ends.
template <class Hidden>
void gather(LineWalk &w, const std::vector<RunOfOccluder> &runs, uint32_t tallest, int cell,
            Hidden &&hidden) {
    if (tallest != w.runObject || tallest == OccluderField::kNone) {
        flushRun(w, runs, hidden);
        w.runObject = tallest;
        w.runLo = w.runHi = cell;
    } else {
        w.runLo = std::min(w.runLo, cell);
        w.runHi = std::max(w.runHi, cell);
    }
}

// One step of w's walk: the cell (i, j) of the field, the `cell`-th of the walk (outside the
// field's box when !inside): its resting opaque occluder joins the run, the others are noted.
template <class Hidden>
void visitCell(LineWalk &w, const std::vector<RunOfOccluder> &runs, const OccluderField &field,
               bool inside, int i, int j, int cell, bool anyOthers, Hidden &&hidden) {
    if (!inside) {
        flushRun(w, runs, hidden);
        return;
    }
    gather(w, runs, field.tallestOpaque(i, j), cell, hidden);
    if (!anyOthers) return;
    const std::span<const uint32_t> others = field.others(i, j);
    const std::span<const float> tops = field.otherTops(i, j);
    for (size_t k = 0; k < others.size(); ++k)
        w.others.push_back(
            {cell, others[k], tops.empty() ? std::numeric_limits<float>::quiet_NaN() : tops[k]});
}

// Casts w's other samples (each object once per ray: walked toward the light, an object's
// intervals move one way, `forward` in receiver order or against it), then writes the
// transmittance of every covered receiver into v.
template <class Hidden>
void finishLine(LineWalk &w, const std::vector<RunOfOccluder> &runs, LineScratch &s, bool forward,
                Hidden &&hidden, float *v) {
    const int n = int(w.pos.size());
    if (n == 0) return;
    flushRun(w, runs, hidden);
    const uint64_t line = ++s.lines;
    for (const auto &[cell, o, top] : w.others) {
        const RunOfOccluder r = std::isnan(top) ? runs[o] : runs[o].atTop(top);
        if (!r.casts) continue;
        int r0, r1;
        hidden(w, r, cell, cell, r0, r1);
        if (r0 > r1) continue;
        if (r.opaque) {
            w.addOpaque(r0, r1);
            continue;
        }
        if (s.line[o] != line) {
            s.line[o] = line;
            s.edge[o] = forward ? r1 + 1 : r0;
        } else if (forward) {
            r0 = std::max(r0, s.edge[o]);
            if (r0 > r1) continue;
            s.edge[o] = std::max(s.edge[o], r1 + 1);
        } else {
            r1 = std::min(r1, s.edge[o] - 1);
            if (r0 > r1) continue;
            s.edge[o] = std::min(s.edge[o], r0);
        }
        w.any = true;
        w.partial[size_t(r0)] += r.log;
        w.partial[size_t(r1) + 1] -= r.log;
    }
    if (!w.any) return;
    int32_t covered = 0;
    int64_t log = 0;
    for (int r = 0; r < n; ++r) {
        covered += w.opaque[size_t(r)];
        log += w.partial[size_t(r)];
        if (covered == 0 && log == 0) continue;
        v[w.receivers[size_t(r)]] = covered > 0 ? 0.0f : float(std::exp(-double(log) / kLogUnit));
    }
}

// Sizes the per-thread scratch for `occluders` and `lines` lines.
inline void prepare(LineScratch &s, size_t occluders, int lines) {
    if (s.line.size() < occluders) {
        s.line.assign(occluders, 0);
        s.edge.assign(occluders, 0);
    }
    if (s.bundle.size() < size_t(lines)) s.bundle.resize(size_t(lines));
}

// Zeroes w's difference arrays for its receivers.
inline void startLine(LineWalk &w) {
    w.opaque.assign(w.pos.size() + 1, 0);
    w.partial.assign(w.pos.size() + 1, 0);
}

}  // namespace dlls::field_lines
