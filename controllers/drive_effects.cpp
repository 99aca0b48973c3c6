#include "controllers/drive_effects.hpp"

#include <algorithm>
#include <cmath>

namespace boresight::control {

double frictionTorque(const FrictionConfig& f, double w) {
    double level = f.coulombNm;
    if (f.breakawayNm > f.coulombNm && f.stribeckVelocity > 0) {
        const double r = w / f.stribeckVelocity;
        level += (f.breakawayNm - f.coulombNm) * std::exp(-r * r);
    }
    const double sign = level > 0 && f.smoothingVelocity > 0 ? std::tanh(w / f.smoothingVelocity) : 0.0;
    return -level * sign - f.viscous * w;
}

double peakFrictionTorque(const FrictionConfig& f0) {
    // The Coulomb and Stribeck part only (the viscous term grows without
    // bound). It rises over a few w_e and falls over w_s: scan log-spaced
    // rates from 1e-3 w_e to 1e3 max(w_e, w_s), then refine by golden section.
    FrictionConfig f = f0;
    f.viscous = 0;
    const double lo = 1e-3 * std::max(f.smoothingVelocity, 1e-30);
    const double hi = 1e3 * std::max({f.smoothingVelocity, f.stribeckVelocity, 1e-30});
    const int n = 4000;
    double best = 0, bestW = lo;
    for (int i = 0; i <= n; ++i) {
        const double w = lo * std::pow(hi / lo, static_cast<double>(i) / n);
        const double t = -frictionTorque(f, w);
        if (t > best) best = t, bestW = w;
    }
    double a = bestW * std::pow(hi / lo, -1.0 / n), b = bestW * std::pow(hi / lo, 1.0 / n);
    const double g = 0.5 * (std::sqrt(5.0) - 1);
    for (int i = 0; i < 100; ++i) {
        const double c = b - g * (b - a), d = a + g * (b - a);
        if (-frictionTorque(f, c) > -frictionTorque(f, d)) b = d;
        else a = c;
    }
    return std::max(best, -frictionTorque(f, 0.5 * (a + b)));
}

double rippleTorque(const std::vector<RippleConfig>& r, double motorAngle, double t, double torque) {
    double sum = 0;
    for (const RippleConfig& c : r) {
        const double phase = c.perRevolution > 0 ? c.perRevolution * motorAngle : 2 * M_PI * c.frequencyHz * t;
        sum += (c.amplitudeNm + c.fraction * torque) * std::sin(phase + c.phase);
    }
    return sum;
}

double encoderStep(int bits) { return 2 * M_PI / std::ldexp(1.0, bits); }

double quantise(double angle, int bits) {
    if (bits <= 0) return angle;
    const double q = encoderStep(bits);
    return q * std::nearbyint(angle / q);
}

namespace {
std::uint64_t splitmix64(std::uint64_t x) {
    x += 0x9e3779b97f4a7c15ULL;
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
    return x ^ (x >> 31);
}
/// Uniform in (0, 1): 53 bits, never 0.
double unit(std::uint64_t h) { return (static_cast<double>(h >> 11) + 0.5) * 0x1.0p-53; }
}  // namespace

double gaussian(std::uint64_t seed, std::uint64_t stream, std::int64_t index) {
    const std::uint64_t h = splitmix64(splitmix64(splitmix64(seed) ^ stream) ^ static_cast<std::uint64_t>(index));
    const double u1 = unit(h), u2 = unit(splitmix64(h));
    return std::sqrt(-2 * std::log(u1)) * std::cos(2 * M_PI * u2);
}

}  // namespace boresight::control
