// SCUBA-2 constant-velocity (CV) daisy.
//
// Construction after "CV Daisy - JCMT small area scanning pattern" (JCMT
// TCS/UN/005; Kackley et al. 2010, SPIE 7740, 77401Z; Holland et al. 2013,
// MNRAS 430, 2513): the boresight moves at constant speed; inside the radius
// R0 it goes straight; on leaving R0 it turns towards the centre on a circle
// of radius Rt until its straight line would pass the centre at the
// avoidance radius Ra, then goes straight again. The JCMT pattern switches
// the curvature abruptly (an acceleration step of v^2/Rt); here the curvature
// ramps between 0 and 1/Rt over a path length Lc with a quintic smoothstep,
// so acceleration and jerk are continuous. The phase u is the path length.
//
// Geometry is a list of segments (straight, clothoid-like ramp up, arc, ramp
// down) built on demand; straight and arc positions are closed form, ramp
// positions are integrals of the exact heading by 16-point Gauss-Legendre
// quadrature (exact to rounding: the heading is a degree-6 polynomial that
// turns by at most Lc/(2 Rt)).
#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>

#include "src/common/format.hpp"
#include "src/common/error.hpp"
#include "src/common/units.hpp"
#include "src/scan/pattern.hpp"

namespace boresight::scan {
namespace {

using units::kPi;
using units::radToDeg;

constexpr int kGaussPoints = 16;

/// Gauss-Legendre nodes and weights on [-1, 1] (Newton on P_n).
struct GaussLegendre {
    std::array<double, kGaussPoints> x{}, w{};
    GaussLegendre() {
        const int n = kGaussPoints;
        for (int i = 0; i < n; ++i) {
            double z = std::cos(kPi * (i + 0.75) / (n + 0.5)), dp = 0;
            for (int it = 0; it < 100; ++it) {
                double p0 = 1, p1 = z;
                for (int k = 2; k <= n; ++k) {
                    const double p2 = ((2 * k - 1) * z * p1 - (k - 1) * p0) / k;
                    p0 = p1, p1 = p2;
                }
                dp = n * (z * p1 - p0) / (z * z - 1);
                const double dz = p1 / dp;
                z -= dz;
                if (std::abs(dz) < 1e-16) break;
            }
            x[i] = z;
            w[i] = 2 / ((1 - z * z) * dp * dp);
        }
    }
};

const GaussLegendre& gauss() {
    static const GaussLegendre g;
    return g;
}

/// Quintic smoothstep S5 = 10x^3 - 15x^4 + 6x^5, its derivative and integral.
double s5(double x) { return x * x * x * (10 - 15 * x + 6 * x * x); }
double s5d(double x) { return 30 * x * x * (1 - x) * (1 - x); }
double s5i(double x) { return x * x * x * x * (2.5 - 3 * x + x * x); }

std::string fmt(double v) { return formatGeneral(v, 4); }

class CvDaisyPattern : public Pattern {
public:
    explicit CvDaisyPattern(const CvDaisyParams& p) : p_(p) {
        if (!(p.radius > 0) || !(p.turnRadius > 0))
            throw InputError("", "", "cv_daisy radius and turn radius must be > 0");
        if (!(p.avoidanceRadius >= 0) || p.avoidanceRadius >= p.radius)
            throw InputError("", "", "cv_daisy avoidance radius must be >= 0 and below the radius");
        if (!(p.transition > 0) || p.transition > kPi / 2 * p.turnRadius)
            throw InputError("", "", "cv_daisy transition must be > 0 and at most pi/2 times the turn radius");
        if (p.radius + 2 * p.turnRadius >= kPi / 2)
            throw InputError("", "", "cv_daisy radius + 2 turn radius must stay below 90 deg");
        buildStep();
        buildStep();
    }

    void evaluate(const Jet3& u, Jet3& x, Jet3& y) const override {
        if (u.v[0] > built_ * (1 + 1e-12) + 1e-12)
            throw RunError("cv_daisy evaluated beyond its prepared length (call prepare first)");
        const double s = std::clamp(u.v[0], 0.0, built_);
        auto it = std::upper_bound(segs_.begin(), segs_.end(), s,
                                   [](double v, const Segment& g) { return v < g.s0; });
        const Segment& g = *(it == segs_.begin() ? it : it - 1);
        double px, py, th, k, dk;
        evalLocal(g, s - g.s0, px, py, th, k, dk);
        const double c = std::cos(th), sn = std::sin(th);
        // d/ds of position: tangent, curvature times normal, and its derivative.
        const Jet3 xs = compose(u, px, c, -k * sn, -dk * sn - k * k * c);
        const Jet3 ys = compose(u, py, sn, k * c, dk * c - k * k * sn);
        const double ca = std::cos(p_.angle), sa = std::sin(p_.angle);
        x = ca * xs - sa * ys;
        y = sa * xs + ca * ys;
    }
    double getRepetitionLength() const override { return closest_.at(1); }
    double getClosureLength() const override { return 0; }
    double getSampleStep() const override { return std::min(p_.transition, p_.turnRadius) / 40; }
    std::string getName() const override { return "cv_daisy"; }
    std::string describe() const override {
        return "cv_daisy: radius " + fmt(radToDeg(p_.radius)) + " deg, turn radius " +
               fmt(radToDeg(p_.turnRadius)) + " deg, avoidance radius " + fmt(radToDeg(p_.avoidanceRadius)) +
               " deg, curvature transition " + fmt(radToDeg(p_.transition)) + " deg, first leg at " +
               fmt(radToDeg(p_.angle)) + " deg";
    }
    void prepare(double uMax) override {
        while (built_ < uMax) buildStep();
    }
    double calcLengthForRepetitions(double n) override {
        const auto k = static_cast<std::size_t>(std::llround(n));
        while (closest_.size() <= k) buildStep();
        return closest_[k];
    }

private:
    enum class Kind { Straight, RampUp, Arc, RampDown };
    struct Segment {
        Kind kind;
        double s0, length, x0, y0, th0, kappa;
    };

    /// Heading and curvature (and its derivative) at local path length sg.
    void headingAt(const Segment& g, double sg, double& th, double& k, double& dk) const {
        const double lc = p_.transition;
        switch (g.kind) {
            case Kind::Straight: th = g.th0, k = 0, dk = 0; return;
            case Kind::Arc: th = g.th0 + g.kappa * sg, k = g.kappa, dk = 0; return;
            case Kind::RampUp: {
                const double xi = sg / lc;
                th = g.th0 + g.kappa * lc * s5i(xi), k = g.kappa * s5(xi), dk = g.kappa * s5d(xi) / lc;
                return;
            }
            case Kind::RampDown: {
                const double xi = sg / lc;
                th = g.th0 + g.kappa * (sg - lc * s5i(xi)), k = g.kappa * (1 - s5(xi)), dk = -g.kappa * s5d(xi) / lc;
                return;
            }
        }
    }

    void evalLocal(const Segment& g, double sg, double& x, double& y, double& th, double& k, double& dk) const {
        headingAt(g, sg, th, k, dk);
        if (g.kind == Kind::Straight) {
            x = g.x0 + sg * std::cos(g.th0), y = g.y0 + sg * std::sin(g.th0);
        } else if (g.kind == Kind::Arc) {
            x = g.x0 + (std::sin(th) - std::sin(g.th0)) / g.kappa;
            y = g.y0 - (std::cos(th) - std::cos(g.th0)) / g.kappa;
        } else {
            double ix = 0, iy = 0, t, kk, dkk;
            for (int i = 0; i < kGaussPoints; ++i) {
                const double si = 0.5 * sg * (gauss().x[i] + 1);
                headingAt(g, si, t, kk, dkk);
                ix += gauss().w[i] * std::cos(t);
                iy += gauss().w[i] * std::sin(t);
            }
            x = g.x0 + 0.5 * sg * ix, y = g.y0 + 0.5 * sg * iy;
        }
    }

    void addSegment(Kind kind, double length, double kappa) {
        Segment g{kind, built_, length, ex_, ey_, eth_, kappa};
        double k, dk;
        evalLocal(g, length, ex_, ey_, eth_, k, dk);
        segs_.push_back(g);
        built_ += length;
    }

    /// One straight leg through the centre region out to R0, then one turn.
    void buildStep() {
        if (segs_.size() > 4000000) throw RunError("cv_daisy: pattern geometry grew beyond 1e6 petals");
        const double r0 = p_.radius, rt = p_.turnRadius, ra = p_.avoidanceRadius, lc = p_.transition;
        double tx = std::cos(eth_), ty = std::sin(eth_);
        const double pt = ex_ * tx + ey_ * ty, pp = ex_ * ex_ + ey_ * ey_;
        const double disc = pt * pt - pp + r0 * r0;
        if (disc <= 0) throw RunError("cv_daisy: a straight leg misses the pattern radius (internal error)");
        closest_.push_back(built_ + std::max(-pt, 0.0));
        addSegment(Kind::Straight, -pt + std::sqrt(disc), 0.0);

        // Turn towards the side of the centre (JCMT rule; a line through the centre turns left).
        tx = std::cos(eth_), ty = std::sin(eth_);
        const double sign = (ex_ * ty - ey_ * tx) >= 0 ? 1.0 : -1.0;
        const double kappa = sign / rt;
        addSegment(Kind::RampUp, lc, kappa);

        // Ramp-down displacement in the heading frame at its start.
        Segment down{Kind::RampDown, 0, lc, 0, 0, 0, kappa};
        double dx, dy, dth, k, dk;
        evalLocal(down, lc, dx, dy, dth, k, dk);
        const double x0 = ex_, y0 = ey_, th0 = eth_;
        // Signed miss distance minus Ra of the line after an arc of length L and the ramp down.
        auto miss = [&](double L, bool& inward) {
            const double thc = th0 + kappa * L;
            const double xc = x0 + (std::sin(thc) - std::sin(th0)) / kappa;
            const double yc = y0 - (std::cos(thc) - std::cos(th0)) / kappa;
            const double c = std::cos(thc), s = std::sin(thc);
            const double xd = xc + c * dx - s * dy, yd = yc + s * dx + c * dy, thd = thc + dth;
            const double ux = std::cos(thd), uy = std::sin(thd);
            inward = xd * ux + yd * uy < 0;
            return sign * (xd * uy - yd * ux) - ra;
        };
        const double step = rt * 0.01, lmax = 2 * kPi * rt;
        bool inward = false;
        double prev = miss(0, inward), lo = -1, hi = -1;
        if (prev <= 0 && inward) lo = hi = 0;
        for (double L = step; lo < 0 && L <= lmax + step; L += step) {
            const double g = miss(L, inward);
            if (g <= 0 && inward && prev > 0) lo = L - step, hi = L;
            prev = g;
        }
        if (hi < 0)
            throw InputError("", "", "cv_daisy: no turn of radius " + fmt(radToDeg(rt)) +
                                         " deg aims the path within the avoidance radius; use a smaller turn "
                                         "radius or a larger avoidance radius");
        for (int i = 0; i < 200 && hi - lo > 1e-15 * rt; ++i) {
            const double mid = 0.5 * (lo + hi);
            (miss(mid, inward) > 0 ? lo : hi) = mid;
        }
        addSegment(Kind::Arc, hi, kappa);
        addSegment(Kind::RampDown, lc, kappa);
    }

    CvDaisyParams p_;
    std::vector<Segment> segs_;
    std::vector<double> closest_;  // path length of each closest approach to the centre
    double built_ = 0, ex_ = 0, ey_ = 0, eth_ = 0;
};

}  // namespace

std::unique_ptr<Pattern> makeCvDaisyPattern(const CvDaisyParams& p) { return std::make_unique<CvDaisyPattern>(p); }

}  // namespace boresight::scan
