// Analytic patterns: Lissajous (plain and precessing "Lissajous-daisy") and
// pong with rounded turns. Shared smoothstep helpers.
#include <cmath>
#include <limits>
#include <numeric>
#include <sstream>

#include "src/common/format.hpp"
#include "src/common/error.hpp"
#include "src/common/units.hpp"
#include "src/scan/pattern.hpp"

namespace boresight::scan {

using units::kPi;
using units::radToDeg;

double Pattern::getMaxLength() const { return std::numeric_limits<double>::infinity(); }
double Pattern::calcLengthForRepetitions(double n) { return n * getRepetitionLength(); }

void calcSmoothstep7(double x, double& s, double& d1, double& d2, double& d3) {
    if (x <= 0 || x >= 1) {
        s = x <= 0 ? 0.0 : 1.0;
        d1 = d2 = d3 = 0;
        return;
    }
    const double x2 = x * x, x3 = x2 * x, x4 = x3 * x;
    s = x4 * (35 - 84 * x + 70 * x2 - 20 * x3);
    d1 = 140 * x3 * (1 - x) * (1 - x) * (1 - x);
    d2 = 420 * x2 - 1680 * x3 + 2100 * x4 - 840 * x4 * x;
    d3 = 840 * x - 5040 * x2 + 8400 * x3 - 4200 * x4;
}

double calcSmoothstep7Integral(double x) {
    if (x <= 0) return 0;
    if (x >= 1) return 0.5 + (x - 1);
    const double x5 = x * x * x * x * x;
    return x5 * (7 - 14 * x + 10 * x * x - 2.5 * x * x * x);
}

namespace {

std::string fmt(double v) { return formatGeneral(v, 4); }

/// (x, y) rotated by the angle jet a.
void rotate(const Jet3& a, Jet3& x, Jet3& y) {
    const Jet3 c = cos(a), s = sin(a);
    const Jet3 xr = c * x - s * y;
    y = s * x + c * y;
    x = xr;
}

/// Smallest k >= 1 with k * turn a whole number of revolutions, 0 if none up to 100000.
long long revolutionsToClose(double turnPerRepetition) {
    if (turnPerRepetition == 0) return 1;
    const double f = std::abs(turnPerRepetition) / (2 * kPi);
    for (long long k = 1; k <= 100000; ++k) {
        const double m = k * f;
        if (std::abs(m - std::round(m)) < 1e-9 * k) return k;
    }
    return 0;
}

class LissajousPattern : public Pattern {
public:
    LissajousPattern(const LissajousParams& p, bool daisy) : p_(p), daisy_(daisy) {
        if (!(p.amplitudeXel >= 0) || !(p.amplitudeEl >= 0) || p.amplitudeXel + p.amplitudeEl <= 0)
            throw InputError("", "", "Lissajous amplitudes must be >= 0 and not both zero");
        if (p.amplitudeXel >= kPi / 2 || p.amplitudeEl >= kPi / 2)
            throw InputError("", "", "Lissajous amplitudes must be below 90 deg");
        if (p.frequencyXel < 1 || p.frequencyEl < 1)
            throw InputError("", "", "Lissajous frequencies must be integers >= 1");
        repetition_ = 2 * kPi / std::gcd(p.frequencyXel, p.frequencyEl);
        const long long k = revolutionsToClose(daisy ? p.precession : 0.0);
        closure_ = k > 0 ? k * repetition_ : 0.0;
    }

    void evaluate(const Jet3& u, Jet3& x, Jet3& y) const override {
        x = p_.amplitudeXel * sin(p_.frequencyXel * u + p_.phase);
        y = p_.amplitudeEl * sin(p_.frequencyEl * u);
        const double rate = daisy_ ? p_.precession / repetition_ : 0.0;
        rotate(rate * u + p_.angle, x, y);
    }
    double getRepetitionLength() const override { return repetition_; }
    double getClosureLength() const override { return closure_; }
    double getSampleStep() const override {
        return 2 * kPi / (400.0 * std::max(p_.frequencyXel, p_.frequencyEl));
    }
    std::string getName() const override { return daisy_ ? "lissajous_daisy" : "lissajous"; }
    std::string describe() const override {
        std::string s = getName() + ": amplitudes XEL " + fmt(radToDeg(p_.amplitudeXel)) + " deg, EL " +
                        fmt(radToDeg(p_.amplitudeEl)) + " deg, frequencies " + std::to_string(p_.frequencyXel) +
                        ":" + std::to_string(p_.frequencyEl) + ", phase " + fmt(radToDeg(p_.phase)) +
                        " deg, angle " + fmt(radToDeg(p_.angle)) + " deg";
        if (daisy_) s += ", precession " + fmt(radToDeg(p_.precession)) + " deg/rep";
        return s;
    }

private:
    LissajousParams p_;
    bool daisy_;
    double repetition_ = 0, closure_ = 0;
};

/// Triangle wave of amplitude amp and speed c (period 4 amp / c), rising from
/// 0 at u = 0, with each reversal spread over a phase length tau by the
/// septic smoothstep on the velocity. out = value and three derivatives.
void calcRoundedTriangle(double u, double amp, double c, double tau, double out[4]) {
    const double period = 4 * amp / c, q = period / 4, h = tau / 2;
    double w = std::fmod(u, period);
    if (w < 0) w += period;
    double s, s1, s2, s3;
    if (w < q - h) {
        out[0] = c * w, out[1] = c, out[2] = 0, out[3] = 0;
    } else if (w < q + h) {
        const double xi = (w - (q - h)) / tau;
        calcSmoothstep7(xi, s, s1, s2, s3);
        out[0] = c * (q - h) + c * tau * (xi - 2 * calcSmoothstep7Integral(xi));
        out[1] = c * (1 - 2 * s);
        out[2] = -2 * c * s1 / tau;
        out[3] = -2 * c * s2 / (tau * tau);
    } else if (w < 3 * q - h) {
        out[0] = c * (q - h) - c * (w - (q + h)), out[1] = -c, out[2] = 0, out[3] = 0;
    } else if (w < 3 * q + h) {
        const double xi = (w - (3 * q - h)) / tau;
        calcSmoothstep7(xi, s, s1, s2, s3);
        out[0] = -c * (q - h) - c * tau * (xi - 2 * calcSmoothstep7Integral(xi));
        out[1] = -c * (1 - 2 * s);
        out[2] = 2 * c * s1 / tau;
        out[3] = 2 * c * s2 / (tau * tau);
    } else {
        out[0] = -c * (q - h) + c * (w - (3 * q + h)), out[1] = c, out[2] = 0, out[3] = 0;
    }
}

class PongPattern : public Pattern {
public:
    explicit PongPattern(const PongParams& p) : p_(p) {
        if (!(p.width > 0) || !(p.height > 0) || !(p.spacing > 0))
            throw InputError("", "", "pong width, height and spacing must be > 0");
        if (!(p.turn > 0)) throw InputError("", "", "pong turn must be > 0");
        grid_ = std::sqrt(2.0) * p.spacing;
        chooseGrid();
        ampX_ = nx_ * grid_ / 2;
        ampY_ = ny_ * grid_ / 2;
        if (ampX_ >= kPi / 2 || ampY_ >= kPi / 2) throw InputError("", "", "pong box must be below 180 deg wide");
        if (p.turn > std::min(ampX_, ampY_))
            throw InputError("", "", "pong turn (" + fmt(radToDeg(p.turn)) +
                                         " deg) must not exceed half the smaller box side (" +
                                         fmt(radToDeg(std::min(ampX_, ampY_))) + " deg)");
        tau_ = p.turn / kAxisSpeed;
        period_ = 2 * grid_ / kAxisSpeed * nx_ * ny_;
    }

    void evaluate(const Jet3& u, Jet3& x, Jet3& y) const override {
        double a[4], b[4];
        calcRoundedTriangle(u.v[0], ampX_, kAxisSpeed, tau_, a);
        calcRoundedTriangle(u.v[0], ampY_, kAxisSpeed, tau_, b);
        x = compose(u, a[0], a[1], a[2], a[3]);
        y = compose(u, b[0], b[1], b[2], b[3]);
        rotate(p_.precession / period_ * u + p_.angle, x, y);
    }
    double getRepetitionLength() const override { return period_; }
    double getClosureLength() const override {
        const long long k = revolutionsToClose(p_.precession);
        return k > 0 ? k * period_ : 0.0;
    }
    double getSampleStep() const override { return std::min(tau_ / 40, 4 * std::min(ampX_, ampY_) / kAxisSpeed / 400); }
    std::string getName() const override { return "pong"; }
    std::string describe() const override {
        return "pong: box " + fmt(radToDeg(2 * ampX_)) + " x " + fmt(radToDeg(2 * ampY_)) + " deg (" +
               std::to_string(nx_) + " x " + std::to_string(ny_) + " steps of " + fmt(radToDeg(grid_)) +
               " deg), spacing " + fmt(radToDeg(p_.spacing)) + " deg, turn " + fmt(radToDeg(p_.turn)) +
               " deg, angle " + fmt(radToDeg(p_.angle)) + " deg, precession " + fmt(radToDeg(p_.precession)) +
               " deg/rep";
    }

private:
    static constexpr double kAxisSpeed = 0.70710678118654752440;  // per-axis speed at unit sky speed

    /// Grid counts nearest to the requested box with gcd 1 and an odd
    /// difference (evenly spaced, non-retracing legs).
    void chooseGrid() {
        const int bx = std::max(1, static_cast<int>(std::lround(p_.width / grid_)));
        const int by = std::max(1, static_cast<int>(std::lround(p_.height / grid_)));
        double best = std::numeric_limits<double>::infinity();
        for (int r = 1; r <= 4 && !std::isfinite(best); ++r)
            for (int i = std::max(1, bx - r); i <= bx + r; ++i)
                for (int j = std::max(1, by - r); j <= by + r; ++j) {
                    if (std::gcd(i, j) != 1 || (i - j) % 2 == 0) continue;
                    const double cost = std::abs(i * grid_ - p_.width) / p_.width +
                                        std::abs(j * grid_ - p_.height) / p_.height;
                    if (cost < best) best = cost, nx_ = i, ny_ = j;
                }
    }

    PongParams p_;
    double grid_ = 0, ampX_ = 0, ampY_ = 0, tau_ = 0, period_ = 0;
    int nx_ = 1, ny_ = 2;
};

}  // namespace

std::unique_ptr<Pattern> makeLissajousPattern(const LissajousParams& p, bool daisy) {
    return std::make_unique<LissajousPattern>(p, daisy);
}

std::unique_ptr<Pattern> makePongPattern(const PongParams& p) { return std::make_unique<PongPattern>(p); }

}  // namespace boresight::scan
