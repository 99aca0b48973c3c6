#include "wind/wind_field.hpp"

#include <cmath>

#include "src/common/error.hpp"

namespace boresight::wind {

SeriesWind::SeriesWind(WindSeries series, const SeriesWindSettings& settings)
    : series_(std::move(series)), s_(settings) {
    profile_.law = s_.profile;
    profile_.shearExponent = s_.shearExponent;
    profile_.roughnessM = s_.roughnessM;
    profile_.referenceHeightM = s_.referenceHeightM;
    if (series_.size() < 2) throw RunError("wind series has fewer than two samples");
    double su = 0, sv = 0, sw = 0, mag = 0;
    std::size_t n = 0;
    for (std::size_t i = 0; i < series_.size(); ++i) {
        if (!std::isfinite(series_.u[i]) || !std::isfinite(series_.v[i]) || !std::isfinite(series_.w[i]))
            throw RunError("wind series has missing samples; select a gap-free block");
        su += series_.u[i];
        sv += series_.v[i];
        sw += series_.w[i];
        mag += std::hypot(series_.u[i], series_.v[i]);
        ++n;
    }
    su /= n;
    sv /= n;
    meanVertical_ = sw / n;
    meanSpeed_ = std::hypot(su, sv);
    if (!(meanSpeed_ > 1e-6)) {
        // No mean direction: keep the axes as they are, point the gust delays along x.
        rotation_ = 0;
        meanDir_ = SimTK::Vec3(1, 0, 0);
    } else {
        // Target direction of motion: away from fromAzimuth.
        const double target = s_.fromAzimuth + M_PI;
        rotation_ = target - std::atan2(sv, su);
        cosRotation_ = std::cos(rotation_);
        sinRotation_ = std::sin(rotation_);
        meanDir_ = SimTK::Vec3(std::cos(target), std::sin(target), 0);
    }
    // Along the mean direction every sample keeps its magnitude: the mean is that of |U_h|.
    if (!s_.measuredDirection) meanSpeed_ = mag / n;
}

SimTK::Vec3 SeriesWind::velocity(const SimTK::Vec3& p, double t) const {
    double delay = 0;
    if (s_.frozenTurbulence && meanSpeed_ > 0.1) delay = (~p * meanDir_) / meanSpeed_;
    const double tEnd = series_.t.back();
    const double ts = std::min(tEnd, std::max(0.0, t - delay));
    return at(ts, calcShear(p), t);
}

double SeriesWind::calcShear(const SimTK::Vec3& p) const { return calcProfileFactor(profile_, p[2] - s_.groundZ); }

SimTK::Vec3 SeriesWind::at(double ts, double shear, double t) const {
    const Eigen::Vector3d w = calcWindAt(series_, ts);
    const double c = cosRotation_, s = sinRotation_;
    SimTK::Vec3 v(c * w(0) - s * w(1), s * w(0) + c * w(1), w(2));
    if (!s_.measuredDirection) {
        const double h = std::hypot(w(0), w(1));
        v = SimTK::Vec3(h * meanDir_[0], h * meanDir_[1], w(2));
    }
    double scale = 1;
    if (s_.shearFluctuations) scale = shear;
    else v += (shear - 1) * (meanSpeed_ * meanDir_ + SimTK::Vec3(0, 0, meanVertical_));
    if (s_.rampS > 0 && t < s_.rampS) {
        const double x = std::max(0.0, t / s_.rampS);
        scale *= x * x * (3 - 2 * x);
    }
    return scale * v;
}

namespace {

class PointSampler : public WindSampler {
public:
    PointSampler(const WindField& field, std::vector<SimTK::Vec3> points) : field_(field), points_(std::move(points)) {}
    void sample(double t, SimTK::Vec3* out) const override {
        for (std::size_t i = 0; i < points_.size(); ++i) out[i] = field_.velocity(points_[i], t);
    }

private:
    const WindField& field_;
    std::vector<SimTK::Vec3> points_;
};

}  // namespace

std::unique_ptr<WindSampler> WindField::makeSampler(std::vector<SimTK::Vec3> points) const {
    return std::make_unique<PointSampler>(*this, std::move(points));
}

class SeriesWind::Sampler : public WindSampler {
public:
    Sampler(const SeriesWind& w, const std::vector<SimTK::Vec3>& points) : w_(w) {
        for (const SimTK::Vec3& p : points) {
            double delay = 0;
            if (w.s_.frozenTurbulence && w.meanSpeed_ > 0.1) delay = (~p * w.meanDir_) / w.meanSpeed_;
            delay_.push_back(delay);
            shear_.push_back(w.calcShear(p));
        }
    }
    void sample(double t, SimTK::Vec3* out) const override {
        const double tEnd = w_.series_.t.back();
        for (std::size_t i = 0; i < delay_.size(); ++i)
            out[i] = w_.at(std::min(tEnd, std::max(0.0, t - delay_[i])), shear_[i], t);
    }

private:
    const SeriesWind& w_;
    std::vector<double> delay_, shear_;
};

std::unique_ptr<WindSampler> SeriesWind::makeSampler(std::vector<SimTK::Vec3> points) const {
    return std::make_unique<Sampler>(*this, points);
}

SimTK::Vec3 SeriesWind::meanVelocity(const SimTK::Vec3& p) const {
    const double scale = calcShear(p);
    return scale * (meanSpeed_ * meanDir_ + SimTK::Vec3(0, 0, meanVertical_));
}

}  // namespace boresight::wind
