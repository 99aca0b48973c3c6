#include "src/linear/margins.hpp"

#include <cmath>

#include "src/lti/statespace.hpp"

namespace boresight::linear {
namespace {

/// Bisection on a sign change of g between a and b (log-frequency).
double refine(const std::function<double(double)>& g, double a, double b, double ga) {
    for (int i = 0; i < 60; ++i) {
        const double m = std::sqrt(a * b);
        const double gm = g(m);
        if ((gm > 0) == (ga > 0)) {
            a = m;
            ga = gm;
        } else {
            b = m;
        }
        if (b / a - 1 < 1e-12) break;
    }
    return std::sqrt(a * b);
}

double wrapPhaseMargin(std::complex<double> l) {
    // 180 + angle(L) with angle in (-180, 180]: distance of L from -1 in phase.
    double pm = 180.0 + std::arg(l) * 180.0 / M_PI;
    if (pm > 180.0) pm -= 360.0;
    return pm;
}

}  // namespace

Margins computeMargins(const FrequencyFunction& L, double f0, double f1, int points) {
    Margins m;
    const std::vector<double> f = lti::logspace(f0, f1, points);
    std::vector<std::complex<double>> l(f.size());
    for (std::size_t i = 0; i < f.size(); ++i) l[i] = L(f[i]);

    auto logMag = [&](double fr) { return std::log(std::abs(L(fr))); };
    // The negative real axis is crossed where Im L changes sign with Re L < 0.
    auto imag = [&](double fr) { return L(fr).imag(); };

    for (std::size_t i = 0; i + 1 < f.size(); ++i) {
        const double a = std::log(std::abs(l[i])), b = std::log(std::abs(l[i + 1]));
        if ((a > 0) != (b > 0)) {
            const double fc = refine(logMag, f[i], f[i + 1], a);
            m.gainCrossovers.push_back({fc, wrapPhaseMargin(L(fc))});
        }
        const double ia = l[i].imag(), ib = l[i + 1].imag();
        if ((ia > 0) != (ib > 0) && (l[i].real() < 0 || l[i + 1].real() < 0)) {
            const double fc = refine(imag, f[i], f[i + 1], ia);
            const std::complex<double> lc = L(fc);
            if (lc.real() < 0) m.phaseCrossovers.push_back({fc, -20.0 * std::log10(std::abs(lc))});
        }
    }
    for (const auto& c : m.gainCrossovers)
        if (c.value < m.phaseMarginDeg) {
            m.phaseMarginDeg = c.value;
            m.gainCrossoverHz = c.frequencyHz;
        }
    for (const auto& c : m.phaseCrossovers)
        if (std::abs(c.value) < std::abs(m.gainMarginDb)) {
            m.gainMarginDb = c.value;
            m.phaseCrossoverHz = c.frequencyHz;
        }
    return m;
}

double bandwidthHz(const FrequencyFunction& T, double f0, double f1, int points) {
    const double dc = std::abs(T(f0));
    const double threshold = std::log(dc) - 3.0 / 20.0 * std::log(10.0);
    auto g = [&](double fr) { return std::log(std::abs(T(fr))) - threshold; };
    const std::vector<double> f = lti::logspace(f0, f1, points);
    double prev = g(f[0]);
    for (std::size_t i = 1; i < f.size(); ++i) {
        const double cur = g(f[i]);
        if (prev > 0 && cur <= 0) return refine(g, f[i - 1], f[i], prev);
        prev = cur;
    }
    return std::numeric_limits<double>::infinity();
}

}  // namespace boresight::linear
