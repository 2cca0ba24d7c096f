// quadrature.h: adaptive Gauss-Kronrod (7-15) integration of smooth, non-negative integrands.
//
// Used to normalize the light exactly (a 1e-9-relative centre irradiance), where the integrand
// can be a narrow peak in a wide interval (a blur ellipse much wider than the gel height):
// integrateAroundPeak() puts geometrically growing break points around the peak so that no
// Gauss-Kronrod panel can step over it.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

namespace dlls {

struct GaussKronrod15 {
    // Nodes on [-1, 1] (positive half, descending, last is 0) and weights (QUADPACK qk15).
    static constexpr double nodes[8] = {
        0.991455371120812639206854697526329, 0.949107912342758524526189684047851,
        0.864864423359769072789712788640926, 0.741531185599394439863864773280788,
        0.586087235467691130294144845693013, 0.405845151377397166906606412076961,
        0.207784955007898467600689403773245, 0.0};
    static constexpr double kronrodWeights[8] = {
        0.022935322010529224963732008058970, 0.063092092629978553290700663189204,
        0.104790010322250183839876322541518, 0.140653259715525918745189590510238,
        0.169004726639267902826583426598550, 0.190350578064785409913256402421014,
        0.204432940075298892414161999234649, 0.209482141084727828012999174891714};
    // Gauss weights for nodes[1], nodes[3], nodes[5], nodes[7].
    static constexpr double gaussWeights[4] = {
        0.129484966168869693270611432679082, 0.279705391489276667901467771423780,
        0.381830050505118944950369775488975, 0.417959183673469387755102040816327};

    struct Estimate {
        double kronrod, gauss;
    };

    template <class F>
    static Estimate apply(F &&f, double a, double b) {
        const double half = 0.5 * (b - a), mid = 0.5 * (a + b);
        const double fc = f(mid);
        double k = kronrodWeights[7] * fc, g = gaussWeights[3] * fc;
        for (int i = 0; i < 7; ++i) {
            const double dx = half * nodes[i];
            const double sum = f(mid - dx) + f(mid + dx);
            k += kronrodWeights[i] * sum;
            if (i % 2 == 1) g += gaussWeights[i / 2] * sum;
        }
        return {k * half, g * half};
    }
};

// Integrates f over [a, b], bisecting until every panel's Kronrod and Gauss estimates agree to
// relTol (relative to the panel) or absTol. maxDepth and maxPanels bound the work on
// pathological input (panels beyond the budget keep their estimate).
template <class F>
double integrateAdaptive(F &&f, double a, double b, double relTol, double absTol = 0.0,
                         int maxDepth = 40, int maxPanels = 1 << 16) {
    struct Panel {
        double a, b;
        int depth;
    };
    std::vector<Panel> stack{{a, b, 0}};
    double total = 0.0;
    int panels = 0;
    while (!stack.empty()) {
        const Panel panel = stack.back();
        stack.pop_back();
        const auto est = GaussKronrod15::apply(f, panel.a, panel.b);
        const double error = std::abs(est.kronrod - est.gauss);
        if (error <= std::max(relTol * std::abs(est.kronrod), absTol) || panel.depth >= maxDepth ||
            ++panels > maxPanels) {
            total += est.kronrod;
            continue;
        }
        const double mid = 0.5 * (panel.a + panel.b);
        stack.push_back({panel.a, mid, panel.depth + 1});
        stack.push_back({mid, panel.b, panel.depth + 1});
    }
    return total;
}

// Integrates over [a, b] an f with a peak of the given width at `peak` (which may lie outside
// [a, b]): break points at peak +- width * 4^j keep every panel within a few peak widths of
// its distance to the peak.
template <class F>
double integrateAroundPeak(F &&f, double a, double b, double peak, double width, double relTol) {
    std::vector<double> breaks{a, b};
    if (width > 0 && width < (b - a)) {
        if (peak > a && peak < b) breaks.push_back(peak);
        for (double offset = width; offset < 2 * (b - a); offset *= 4) {
            for (double x : {peak - offset, peak + offset})
                if (x > a && x < b) breaks.push_back(x);
        }
        std::sort(breaks.begin(), breaks.end());
    }
    double total = 0.0;
    for (size_t i = 0; i + 1 < breaks.size(); ++i)
        if (breaks[i + 1] > breaks[i])
            total += integrateAdaptive(f, breaks[i], breaks[i + 1], relTol);
    return total;
}

}  // namespace dlls
