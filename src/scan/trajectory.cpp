#include "src/scan/trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <sstream>

#include "src/common/format.hpp"
#include "src/common/error.hpp"
#include "src/common/units.hpp"
#include "src/scan/projection.hpp"

namespace boresight::scan {

using units::degToRad;
using units::kPi;
using units::radToDeg;

namespace {

constexpr double kLimitTolerance = 1e-9;  // relative slack on every limit check
constexpr double kAtCentre = 1e-12;       // [rad] a pattern start/end this close to the centre needs no window
constexpr int kGoldenIterations = 32;
constexpr std::size_t kMaxRefined = 24;   // refined local maxima per quantity

std::string fmtNum(double v, int precision = 4) { return formatFixed(v, precision); }

/// Maximise f on [a, b] (unimodal near the sample), return the best value and where.
double refineMax(const std::function<double(double)>& f, double a, double b, double& where) {
    const double g = 0.5 * (std::sqrt(5.0) - 1);
    double c = b - g * (b - a), d = a + g * (b - a);
    double fc = f(c), fd = f(d);
    for (int i = 0; i < kGoldenIterations; ++i) {
        if (fc >= fd) {
            b = d, d = c, fd = fc;
            c = b - g * (b - a), fc = f(c);
        } else {
            a = c, c = d, fc = fd;
            d = a + g * (b - a), fd = f(d);
        }
    }
    where = fc >= fd ? c : d;
    return std::max(fc, fd);
}

/// Indices of the largest local maxima of samples f (strict on the left),
/// within rel of the overall maximum, best first, at most kMaxRefined.
std::vector<std::size_t> findCandidates(const std::vector<double>& f, double rel) {
    double m = -std::numeric_limits<double>::infinity();
    for (double v : f) m = std::max(m, v);
    std::vector<std::size_t> c;
    const double floor = m - rel * std::max(std::abs(m), 1e-300);
    for (std::size_t i = 0; i < f.size(); ++i) {
        const bool left = i == 0 || f[i] > f[i - 1];
        const bool right = i + 1 == f.size() || f[i] >= f[i + 1];
        if (left && right && f[i] >= floor) c.push_back(i);
    }
    std::sort(c.begin(), c.end(), [&](std::size_t a, std::size_t b) { return f[a] > f[b]; });
    if (c.size() > kMaxRefined) c.resize(kMaxRefined);
    return c;
}

/// Max over [a, b] of f sampled every `step` and refined.
Peak findPeak(const std::function<double(double)>& f, double a, double b, double step) {
    const auto n = static_cast<std::size_t>(std::ceil((b - a) / step)) + 1;
    std::vector<double> ts(n), fs(n);
    for (std::size_t i = 0; i < n; ++i) {
        ts[i] = i + 1 == n ? b : a + (b - a) * static_cast<double>(i) / static_cast<double>(n - 1);
        fs[i] = f(ts[i]);
    }
    Peak p{-std::numeric_limits<double>::infinity(), a};
    for (std::size_t i = 0; i < n; ++i)
        if (!(fs[i] <= p.value)) p = {fs[i], ts[i]};  // NaN propagates
    if (std::isnan(p.value)) return p;
    for (std::size_t i : findCandidates(fs, 1e-3)) {
        double where = ts[i];
        const double lo = ts[i > 0 ? i - 1 : 0], hi = ts[std::min(i + 1, n - 1)];
        const double v = refineMax(f, lo, hi, where);
        if (v > p.value) p = {v, where};
    }
    return p;
}

/// The smallest time scale meeting the sky limits for pattern phases [0, range].
double calcTimeScale(const Pattern& pattern, double range, const SkyLimits& limits, double& unitSpeed,
                     double& unitAcc) {
    auto motion = [&](double u) {
        Jet3 x, y;
        pattern.evaluate(Jet3::variable(u), x, y);
        return calcSkyMotion(x, y);
    };
    const double step = pattern.getSampleStep();
    unitSpeed = findPeak([&](double u) { return motion(u).speed; }, 0, range, step).value;
    unitAcc = findPeak([&](double u) { return motion(u).acceleration; }, 0, range, step).value;
    if (!(unitSpeed > 0) || !std::isfinite(unitAcc))
        throw InputError("", "", "the pattern does not move (zero speed) or is not finite");
    return std::max(unitSpeed / limits.speed, std::sqrt(unitAcc / limits.acceleration));
}

std::string deg(double rad, int precision = 3) { return fmtNum(radToDeg(rad), precision); }

}  // namespace

AxisLimits makePlaceholderAxisLimits() {
    AxisLimits l;
    l.azRate = degToRad(4.5);
    l.azAcc = degToRad(2.0);
    l.elRate = degToRad(3.0);
    l.elAcc = degToRad(1.5);
    l.elMin = degToRad(0.0);
    l.elMax = degToRad(90.0);
    return l;
}

Trajectory::Trajectory(std::shared_ptr<const Pattern> pattern, double sigma, double rampTime, double length,
                       double centreAz, double centreEl)
    : pattern_(std::move(pattern)),
      sigma_(sigma),
      ramp_(rampTime),
      length_(length),
      duration_(sigma * length + rampTime),
      az0_(centreAz),
      el0_(centreEl) {
    if (!(sigma > 0) || !(rampTime > 0) || !(length > 0))
        throw RunError("scan trajectory: time scale, ramp time and pattern length must be > 0");
    Jet3 x, y;
    pattern_->evaluate(Jet3::constant(0), x, y);
    windowStart_ = std::hypot(x.v[0], y.v[0]) > kAtCentre;
    pattern_->evaluate(Jet3::constant(length), x, y);
    windowEnd_ = std::hypot(x.v[0], y.v[0]) > kAtCentre;
}

Trajectory Trajectory::withCentre(double centreAz, double centreEl) const {
    Trajectory t = *this;
    t.az0_ = centreAz;
    t.el0_ = centreEl;
    return t;
}

void Trajectory::evaluateOffsets(double t, Jet3& x, Jet3& y) const {
    t = std::clamp(t, 0.0, duration_);
    const bool atRest = t <= 0 || t >= duration_;
    // Phase u(t): dot u = S7(t/Tr)/sigma in the ramp-in, 1/sigma, then S7((T-t)/Tr)/sigma.
    Jet3 u;
    double s, s1, s2, s3;
    if (t < ramp_) {
        const double xi = t / ramp_;
        calcSmoothstep7(xi, s, s1, s2, s3);
        u = Jet3(ramp_ / sigma_ * calcSmoothstep7Integral(xi), s / sigma_, s1 / (sigma_ * ramp_),
                 s2 / (sigma_ * ramp_ * ramp_));
    } else if (t <= duration_ - ramp_) {
        u = Jet3(0.5 * ramp_ / sigma_ + (t - ramp_) / sigma_, 1 / sigma_, 0, 0);
    } else {
        const double xi = (duration_ - t) / ramp_;
        calcSmoothstep7(xi, s, s1, s2, s3);
        u = Jet3(length_ - ramp_ / sigma_ * calcSmoothstep7Integral(xi), s / sigma_, -s1 / (sigma_ * ramp_),
                 s2 / (sigma_ * ramp_ * ramp_));
    }
    if (atRest) u = Jet3::constant(t <= 0 ? 0.0 : length_);
    pattern_->evaluate(u, x, y);
    // Window from/to the centre when the pattern does not start/end there.
    if (windowStart_ && t < ramp_) {
        calcSmoothstep7(t / ramp_, s, s1, s2, s3);
        const Jet3 w(s, s1 / ramp_, s2 / (ramp_ * ramp_), s3 / (ramp_ * ramp_ * ramp_));
        x = w * x, y = w * y;
    }
    if (windowEnd_ && t > duration_ - ramp_) {
        calcSmoothstep7((duration_ - t) / ramp_, s, s1, s2, s3);
        const Jet3 w(s, -s1 / ramp_, s2 / (ramp_ * ramp_), -s3 / (ramp_ * ramp_ * ramp_));
        x = w * x, y = w * y;
    }
    if (atRest) {
        x = Jet3::constant(x.v[0]);
        y = Jet3::constant(y.v[0]);
    }
}

AxisCommand Trajectory::at(double t) const {
    Jet3 x, y, az, el;
    evaluateOffsets(t, x, y);
    calcAzElFromOffsets(az0_, el0_, x, y, az, el);
    const SkyMotion m = calcSkyMotion(x, y);
    AxisCommand c;
    c.az = az.v[0], c.azRate = az.v[1], c.azAcc = az.v[2], c.azJerk = az.v[3];
    c.el = el.v[0], c.elRate = el.v[1], c.elAcc = el.v[2], c.elJerk = el.v[3];
    c.xel = x.v[0], c.xelRate = x.v[1], c.xelAcc = x.v[2], c.xelJerk = x.v[3];
    c.elOffset = y.v[0], c.elOffsetRate = y.v[1], c.elOffsetAcc = y.v[2], c.elOffsetJerk = y.v[3];
    c.skySpeed = m.speed, c.skyAcc = m.acceleration, c.skyJerk = m.jerk;
    c.elevationAngle = el0_ + y.v[0];
    return c;
}

namespace {

/// The quantities whose peaks are tracked, in TrajectoryPeaks order.
enum Quantity { kSkySpeed, kSkyAcc, kSkyJerk, kAzRate, kAzAcc, kAzJerk, kElRate, kElAcc, kElJerk, kElMax, kElMinNeg,
                kElevationAngle, kCoverage, kAzMax, kAzMinNeg, kQuantities };

double quantity(const AxisCommand& c, int q) {
    switch (q) {
        case kSkySpeed: return c.skySpeed;
        case kSkyAcc: return c.skyAcc;
        case kSkyJerk: return c.skyJerk;
        case kAzRate: return std::abs(c.azRate);
        case kAzAcc: return std::abs(c.azAcc);
        case kAzJerk: return std::abs(c.azJerk);
        case kElRate: return std::abs(c.elRate);
        case kElAcc: return std::abs(c.elAcc);
        case kElJerk: return std::abs(c.elJerk);
        case kElMax: return c.el;
        case kElMinNeg: return -c.el;
        case kElevationAngle: return c.elevationAngle;
        case kAzMax: return c.az;
        case kAzMinNeg: return -c.az;
        default: return std::acos(std::clamp(std::cos(c.xel) * std::cos(c.elOffset), -1.0, 1.0));
    }
}

TrajectoryPeaks calcPeaks(const Trajectory& traj, double t0, double t1, double step, bool axesOnly) {
    if (t1 < 0) t1 = traj.getDuration();
    t0 = std::clamp(t0, 0.0, traj.getDuration());
    t1 = std::clamp(t1, t0, traj.getDuration());
    if (step <= 0) step = std::min(traj.getTimeScale() * traj.getPattern().getSampleStep(), traj.getRampTime() / 200);
    step = std::min(step, std::max((t1 - t0) / 8, 1e-9));
    const auto n = t1 > t0 ? static_cast<std::size_t>(std::ceil((t1 - t0) / step)) + 1 : 1;
    std::vector<double> ts(n);
    std::vector<AxisCommand> cs(n);
    for (std::size_t i = 0; i < n; ++i) {
        ts[i] = n == 1 ? t0 : (i + 1 == n ? t1 : t0 + (t1 - t0) * static_cast<double>(i) / static_cast<double>(n - 1));
        cs[i] = traj.at(ts[i]);
    }
    Peak out[kQuantities];
    std::vector<double> fs(n);
    for (int q = 0; q < kQuantities; ++q) {
        const bool sky = q == kSkySpeed || q == kSkyAcc || q == kSkyJerk || q == kCoverage;
        if (axesOnly && sky) continue;
        for (std::size_t i = 0; i < n; ++i) fs[i] = quantity(cs[i], q);
        Peak p{-std::numeric_limits<double>::infinity(), t0};
        for (std::size_t i = 0; i < n; ++i)
            if (!(fs[i] <= p.value)) p = {fs[i], ts[i]};  // NaN propagates
        if (!std::isnan(p.value) && n > 1)
            for (std::size_t i : findCandidates(fs, 1e-3)) {
                double where = ts[i];
                const double v = refineMax([&](double t) { return quantity(traj.at(t), q); }, ts[i > 0 ? i - 1 : 0],
                                           ts[std::min(i + 1, n - 1)], where);
                if (v > p.value) p = {v, where};
            }
        out[q] = p;
    }
    TrajectoryPeaks p;
    p.skySpeed = out[kSkySpeed], p.skyAcc = out[kSkyAcc], p.skyJerk = out[kSkyJerk];
    p.azRate = out[kAzRate], p.azAcc = out[kAzAcc], p.azJerk = out[kAzJerk];
    p.elRate = out[kElRate], p.elAcc = out[kElAcc], p.elJerk = out[kElJerk];
    p.elMax = out[kElMax];
    p.elMin = {-out[kElMinNeg].value, out[kElMinNeg].time};
    p.elevationAngleMax = out[kElevationAngle];
    p.coverageRadius = out[kCoverage];
    p.azMax = out[kAzMax];
    p.azMin = {-out[kAzMinNeg].value, out[kAzMinNeg].time};
    return p;
}

}  // namespace

TrajectoryPeaks calcTrajectoryPeaks(const Trajectory& traj, double t0, double t1, double step) {
    return calcPeaks(traj, t0, t1, step, false);
}

std::string formatViolation(const LimitViolation& v) {
    std::ostringstream ss;
    const double excess = v.elevationTooLow ? v.limit - v.required : v.required - v.limit;
    ss << v.quantity << " " << fmtNum(v.required, 3) << " " << v.unit
       << (v.elevationTooLow ? " is below the limit " : " exceeds the limit ") << fmtNum(v.limit, 3) << " "
       << v.unit << " by " << fmtNum(excess, 3) << " " << v.unit;
    if (v.limit != 0) ss << " (" << fmtNum(100 * excess / std::abs(v.limit), 1) << " %)";
    ss << " at t = " << fmtNum(v.time, 2) << " s";
    return ss.str();
}

namespace {

void checkOne(std::vector<LimitViolation>& out, const std::string& name, const Peak& p, double limit,
              double toDisplay, const std::string& unit) {
    if (!(limit > 0)) return;
    if (!std::isfinite(p.value) || p.value > limit * (1 + kLimitTolerance))
        out.push_back({name, p.value * toDisplay, limit * toDisplay, unit, p.time, false});
}

}  // namespace

std::vector<LimitViolation> findAxisViolations(const TrajectoryPeaks& p, const AxisLimits& l) {
    std::vector<LimitViolation> v;
    const double d = radToDeg(1.0);
    checkOne(v, "azimuth rate", p.azRate, l.azRate, d, "deg/s");
    checkOne(v, "azimuth acceleration", p.azAcc, l.azAcc, d, "deg/s^2");
    checkOne(v, "azimuth jerk", p.azJerk, l.azJerk, d, "deg/s^3");
    checkOne(v, "elevation rate", p.elRate, l.elRate, d, "deg/s");
    checkOne(v, "elevation acceleration", p.elAcc, l.elAcc, d, "deg/s^2");
    checkOne(v, "elevation jerk", p.elJerk, l.elJerk, d, "deg/s^3");
    const double top = std::min(l.elMax, degToRad(90.0));
    if (!std::isfinite(p.elMax.value) || p.elMax.value > top + 1e-12)
        v.push_back({"elevation", p.elMax.value * d, top * d, "deg", p.elMax.time, false});
    if (!std::isfinite(p.elevationAngleMax.value) || p.elevationAngleMax.value >= degToRad(90.0))
        v.push_back({"elevation along the vertical circle (the pattern passes the zenith)",
                     p.elevationAngleMax.value * d, 90.0, "deg", p.elevationAngleMax.time, false});
    if (!std::isfinite(p.elMin.value) || p.elMin.value < l.elMin - 1e-12)
        v.push_back({"elevation", p.elMin.value * d, l.elMin * d, "deg", p.elMin.time, true});
    // Worst first.
    std::stable_sort(v.begin(), v.end(), [](const LimitViolation& a, const LimitViolation& b) {
        auto r = [](const LimitViolation& x) {
            return x.limit != 0 ? std::abs(x.required - x.limit) / std::abs(x.limit) : 0.0;
        };
        return r(a) > r(b);
    });
    return v;
}

std::vector<LimitViolation> findSkyViolations(const TrajectoryPeaks& p, const SkyLimits& l) {
    std::vector<LimitViolation> v;
    const double d = radToDeg(1.0);
    checkOne(v, "on-sky speed", p.skySpeed, l.speed, d, "deg/s");
    checkOne(v, "on-sky acceleration", p.skyAcc, l.acceleration, d, "deg/s^2");
    return v;
}

ElevationRange findFeasibleElevations(const Trajectory& traj, const AxisLimits& limits) {
    const double az = traj.getCentreAz();
    auto feasible = [&](double el) {
        return findAxisViolations(calcPeaks(traj.withCentre(az, el), 0, -1, 0, true), limits).empty();
    };
    const double lo = limits.elMin, hi = std::min(limits.elMax, degToRad(90.0 - 1e-3));
    const double grid = degToRad(2.5), tol = degToRad(1e-4);
    std::vector<double> els;
    for (double e = lo; e < hi; e += grid) els.push_back(e);
    els.push_back(hi);
    std::vector<bool> ok(els.size());
    for (std::size_t i = 0; i < els.size(); ++i) ok[i] = feasible(els[i]);
    ElevationRange r;
    std::size_t first = els.size(), last = 0;
    for (std::size_t i = 0; i < els.size(); ++i)
        if (ok[i]) first = std::min(first, i), last = i, r.any = true;
    if (!r.any) return r;
    auto bisect = [&](double good, double bad) {
        while (std::abs(bad - good) > tol) {
            const double mid = 0.5 * (good + bad);
            (feasible(mid) ? good : bad) = mid;
        }
        return good;
    };
    r.lowest = first == 0 ? els[0] : bisect(els[first], els[first - 1]);
    r.highest = last + 1 == els.size() ? els[last] : bisect(els[last], els[last + 1]);
    return r;
}

namespace {

std::unique_ptr<Trajectory> buildTrajectoryImpl(const ScanSpec& spec, double az0, double el0);

/// Pattern, time scale, phase length and ramp: everything but the axis checks.
/// Pattern errors without a location get the scan section's.
std::unique_ptr<Trajectory> buildTrajectory(const ScanSpec& spec, double az0, double el0) {
    try {
        return buildTrajectoryImpl(spec, az0, el0);
    } catch (const InputError& e) {
        if (!e.file().empty()) throw;
        throw InputError(spec.sourceFile, spec.where, e.reason());
    }
}

std::unique_ptr<Trajectory> buildTrajectoryImpl(const ScanSpec& spec, double az0, double el0) {
    const std::string& file = spec.sourceFile;
    const std::string& where = spec.where;
    double azc, elc;
    calcAzElFromOffsets(az0, el0, spec.centreXel, spec.centreEl, azc, elc);
    std::shared_ptr<Pattern> pattern;
    switch (spec.pattern) {
        case PatternKind::LissajousDaisy: pattern = makeLissajousPattern(spec.lissajous, true); break;
        case PatternKind::Lissajous: pattern = makeLissajousPattern(spec.lissajous, false); break;
        case PatternKind::CvDaisy: pattern = makeCvDaisyPattern(spec.cvDaisy); break;
        case PatternKind::Pong: pattern = makePongPattern(spec.pong); break;
        case PatternKind::File: pattern = makeFilePattern(spec.file, azc, elc); break;
    }

    // Time scale and phase length.
    const bool fixedTime = pattern->hasFixedTimeBase();
    double length = 0, range = 0, sigma = 1, unitSpeed = 0, unitAcc = 0;
    if (fixedTime) {
        length = range = pattern->getMaxLength();
    } else if (spec.duration) {
        const double rep = pattern->getRepetitionLength();
        pattern->prepare(rep);
        const double sigmaRep = calcTimeScale(*pattern, rep, spec.skyLimits, unitSpeed, unitAcc);
        range = std::max(rep, *spec.duration / sigmaRep);
    } else {
        length = range = pattern->calcLengthForRepetitions(spec.repetitions.value_or(1.0));
    }
    pattern->prepare(range);
    const double fitted = calcTimeScale(*pattern, range, spec.skyLimits, unitSpeed, unitAcc);
    if (!fixedTime || spec.fitFileToLimits) sigma = fitted;

    // A time base fixed by a file is checked before any ramp is chosen.
    const double tol = 1 + kLimitTolerance;
    if (fixedTime && !spec.fitFileToLimits &&
        (unitSpeed > spec.skyLimits.speed * tol || unitAcc > spec.skyLimits.acceleration * tol)) {
        const bool fast = unitSpeed > spec.skyLimits.speed * tol;
        throw InputError(file, where,
                         "scan refused: the file's on-sky " + std::string(fast ? "speed " : "acceleration ") +
                             fmtNum(radToDeg(fast ? unitSpeed : unitAcc), 3) + (fast ? " deg/s" : " deg/s^2") +
                             " exceeds the limit " +
                             fmtNum(radToDeg(fast ? spec.skyLimits.speed : spec.skyLimits.acceleration), 3) +
                             (fast ? " deg/s" : " deg/s^2") +
                             "; the file's time base is used as given (set fit_to_limits: true to rescale it)");
    }
    // The ramps may take at most the whole steady part: T_r <= sigma * U.
    const double maxRamp = spec.duration ? 0.5 * *spec.duration : sigma * length;
    auto lengthFor = [&](double ramp) {
        if (!spec.duration) return length;
        const double l = (*spec.duration - ramp) / sigma;
        if (!(l > 0))
            throw InputError(file, where, "duration_s = " + fmtNum(*spec.duration, 2) +
                                              " s leaves no time for the pattern after the ramps of " +
                                              fmtNum(ramp, 2) + " s");
        pattern->prepare(l);
        return l;
    };
    auto rampViolations = [&](double ramp) {
        const Trajectory t(pattern, sigma, ramp, lengthFor(ramp), azc, elc);
        auto a = findSkyViolations(calcTrajectoryPeaks(t, 0, ramp), spec.skyLimits);
        auto b = findSkyViolations(calcTrajectoryPeaks(t, t.getDuration() - ramp, t.getDuration()), spec.skyLimits);
        a.insert(a.end(), b.begin(), b.end());
        return a;
    };
    // Automatic ramp: the shortest in a geometric search (factor 1.15, then
    // bisection to 1 %) whose ramp-in and ramp-out stay within the sky limits.
    auto autoRamp = [&]() {
        const double peakSpeed = std::min(spec.skyLimits.speed, unitSpeed / sigma);
        double bad = 0, good = std::max(0.5, 2.1875 * peakSpeed / spec.skyLimits.acceleration);
        good = std::min(good, maxRamp);
        while (!rampViolations(good).empty()) {
            if (good >= maxRamp)
                throw InputError(file, where, "no ramp up to " + fmtNum(maxRamp, 2) +
                                                  " s (the length of the pattern) keeps the ramps within the "
                                                  "on-sky limits; scan for longer");
            bad = good, good = std::min(good * 1.15, maxRamp);
        }
        if (bad > 0)
            while (good - bad > 0.01 * good) {
                const double mid = 0.5 * (good + bad);
                (rampViolations(mid).empty() ? good : bad) = mid;
            }
        return good;
    };
    double ramp = 0;
    if (spec.rampTime) {
        ramp = *spec.rampTime;
        if (ramp > maxRamp)
            throw InputError(file, where, "ramp_s = " + fmtNum(ramp, 2) + " s is longer than the pattern allows (" +
                                              fmtNum(maxRamp, 2) + " s: ramp-in and ramp-out must not overlap)");
        const auto v = rampViolations(ramp);
        if (!v.empty()) {
            std::string hint;
            try {
                hint = "the automatic ramp (ramp_s: auto) would take " + fmtNum(autoRamp(), 2) + " s";
            } catch (const InputError& e) {
                hint = "no automatic ramp fits either (" + e.reason() + ")";
            }
            throw InputError(file, where,
                             "ramp_s = " + fmtNum(ramp, 2) + " s is too short: " + formatViolation(v[0]) + "; " + hint);
        }
    } else {
        ramp = autoRamp();
    }
    auto traj = std::make_unique<Trajectory>(pattern, sigma, ramp, lengthFor(ramp), azc, elc);

    // The whole trajectory within the sky limits (fixed-time files, rounding).
    const auto sky = findSkyViolations(calcTrajectoryPeaks(*traj), spec.skyLimits);
    if (!sky.empty()) {
        throw InputError(file, where, "scan refused: " + formatViolation(sky[0]));
    }
    return traj;
}

}  // namespace

std::unique_ptr<Trajectory> makeTrajectoryUnchecked(const ScanSpec& spec, double az0, double el0) {
    return buildTrajectory(spec, az0, el0);
}

std::unique_ptr<Trajectory> makeTrajectory(const ScanSpec& spec, double az0, double el0, const AxisLimits& limits) {
    auto traj = buildTrajectory(spec, az0, el0);
    const auto v = findAxisViolations(calcTrajectoryPeaks(*traj), limits);
    if (v.empty()) return traj;
    std::string msg = "scan refused at centre elevation " + deg(traj->getCentreEl()) + " deg: " + formatViolation(v[0]);
    for (std::size_t i = 1; i < v.size(); ++i) msg += "; " + formatViolation(v[i]);
    msg += ". ";
    if (spec.pattern == PatternKind::File && spec.file.frame == FileTrajectoryData::Frame::AxisAngles) {
        msg += "The file gives axis angles, so no other elevation is considered.";
    } else {
        const ElevationRange r = findFeasibleElevations(*traj, limits);
        const bool low = std::all_of(v.begin(), v.end(), [](const LimitViolation& x) { return x.elevationTooLow; });
        if (!r.any)
            msg += "No centre elevation between " + deg(limits.elMin, 1) + " and " + deg(limits.elMax, 1) +
                   " deg is feasible for this pattern with these limits.";
        else if (low || traj->getCentreEl() < r.lowest)
            msg += "Lowest feasible centre elevation for this pattern with these limits: " + deg(r.lowest) + " deg.";
        else
            msg += "Highest feasible centre elevation for this pattern with these limits: " + deg(r.highest) +
                   " deg.";
    }
    throw InputError(spec.sourceFile, spec.where, msg);
}

}  // namespace boresight::scan
