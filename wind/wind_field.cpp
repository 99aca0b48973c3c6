#include "wind/wind_field.hpp"

#include <cmath>

#include "src/common/error.hpp"

namespace boresight::wind {

SeriesWind::SeriesWind(WindSeries series, const SeriesWindSettings& settings)
    : series_(std::move(series)), s_(settings) {
    if (series_.size() < 2) throw RunError("wind series has fewer than two samples");
    double su = 0, sv = 0, sw = 0;
    std::size_t n = 0;
    for (std::size_t i = 0; i < series_.size(); ++i) {
        if (!std::isfinite(series_.u[i]) || !std::isfinite(series_.v[i]) || !std::isfinite(series_.w[i]))
            throw RunError("wind series has missing samples; select a gap-free block");
        su += series_.u[i];
        sv += series_.v[i];
        sw += series_.w[i];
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
        return;
    }
    // Target direction of motion: away from fromAzimuth.
    const double target = s_.fromAzimuth + M_PI;
    rotation_ = target - std::atan2(sv, su);
    meanDir_ = SimTK::Vec3(std::cos(target), std::sin(target), 0);
}

SimTK::Vec3 SeriesWind::velocity(const SimTK::Vec3& p, double t) const {
    double delay = 0;
    if (s_.frozenTurbulence && meanSpeed_ > 0.1) delay = (~p * meanDir_) / meanSpeed_;
    const double tEnd = series_.t.back();
    const double ts = std::min(tEnd, std::max(0.0, t - delay));
    const Eigen::Vector3d w = calcWindAt(series_, ts);
    const double c = std::cos(rotation_), s = std::sin(rotation_);
    SimTK::Vec3 v(c * w(0) - s * w(1), s * w(0) + c * w(1), w(2));
    const double z = std::max(1.0, p[2] - s_.groundZ);
    double scale = std::pow(z / s_.referenceHeightM, s_.shearExponent);
    if (s_.rampS > 0 && t < s_.rampS) {
        const double x = std::max(0.0, t / s_.rampS);
        scale *= x * x * (3 - 2 * x);
    }
    return scale * v;
}

SimTK::Vec3 SeriesWind::meanVelocity(const SimTK::Vec3& p) const {
    const double z = std::max(1.0, p[2] - s_.groundZ);
    const double scale = std::pow(z / s_.referenceHeightM, s_.shearExponent);
    return scale * (meanSpeed_ * meanDir_ + SimTK::Vec3(0, 0, meanVertical_));
}

}  // namespace boresight::wind
