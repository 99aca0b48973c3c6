#pragma once
// Wind velocity at any point of the site and time (docs/wind-loads.md).
#include <Simbody.h>

#include <memory>
#include <vector>

#include "wind/wind_series.hpp"
#include "wind/wind_synth.hpp"

namespace boresight::wind {

/// The wind at a fixed set of points, sampled in time (linear models, whose
/// load points do not move). sample() fills one velocity per point, equal to
/// WindField::velocity() at that point, and allocates nothing.
class WindSampler {
public:
    virtual ~WindSampler() = default;
    virtual void sample(double t, SimTK::Vec3* velocities) const = 0;
};

/// Air velocity (m/s, site frame G) at a point (site frame) and time (s).
class WindField {
public:
    virtual ~WindField() = default;
    virtual SimTK::Vec3 velocity(const SimTK::Vec3& p_G, double t) const = 0;
    /// Mean air velocity at a point (m/s, site frame): the time average the
    /// fluctuations are taken about, after any fade-in (linear models
    /// linearise the aerodynamic damping about it).
    virtual SimTK::Vec3 meanVelocity(const SimTK::Vec3& p_G) const = 0;
    /// A sampler of the field at `points` (site frame). The default calls
    /// velocity() per point; fields override it to precompute what depends
    /// on the point only. The sampler refers to the field: keep the field.
    virtual std::unique_ptr<WindSampler> makeSampler(std::vector<SimTK::Vec3> points) const;
};

/// The same velocity everywhere, always (tests, steady cases).
class UniformWind : public WindField {
public:
    explicit UniformWind(const SimTK::Vec3& v) : v_(v) {}
    SimTK::Vec3 velocity(const SimTK::Vec3&, double) const override { return v_; }
    SimTK::Vec3 meanVelocity(const SimTK::Vec3&) const override { return v_; }

private:
    SimTK::Vec3 v_;
};

struct SeriesWindSettings {
    /// Azimuth (site frame, rad, counter-clockwise from site x) the mean wind
    /// comes FROM. Cases set it to telescope azimuth + angle of attack, so an
    /// angle of attack of 0 blows into the aperture at low elevation.
    double fromAzimuth = 0;
    double referenceHeightM = 10;   // height of the series above the ground, m
    double groundZ = 0;             // site z of the ground, m
    double shearExponent = 0.15;    // power law U(z) = U_ref (z / z_ref)^alpha
    ProfileLaw profile = ProfileLaw::Power;  // or the log law ln(z / z0) / ln(z_ref / z0)
    double roughnessM = 0.01;       // z0 of the log law, m
    /// true (historical): the profile factor multiplies the whole vector,
    /// fluctuations included; false: it scales the mean only (the
    /// fluctuations keep the series' amplitude at every height, as
    /// sigma_u is constant with height in EN 1991-1-4 (4.4)).
    bool shearFluctuations = true;
    /// true (default): the block is turned as a whole, so the instantaneous
    /// direction (the angle of attack of the loads) follows the measured
    /// direction about its mean; false: every sample's horizontal velocity is
    /// put along the mean direction with its magnitude (fixed angle of
    /// attack, speed fluctuations kept).
    bool measuredDirection = true;
    bool frozenTurbulence = true;   // gusts travel downwind at the mean speed
    double rampS = 5;               // the wind is faded in over this time (smoothstep), s
};

/// Wind from a time series at a reference point (the azimuth axis at the
/// reference height): rotated so its mean horizontal direction comes from
/// `fromAzimuth` (the fluctuations of direction are kept), scaled with height
/// by a power law, and delayed by x/U at a point x metres downwind of the
/// reference (Taylor's frozen turbulence), so a 50 m dish is not hit
/// everywhere at once.
class SeriesWind : public WindField {
public:
    SeriesWind(WindSeries series, const SeriesWindSettings& settings);
    SimTK::Vec3 velocity(const SimTK::Vec3& p_G, double t) const override;
    /// Mean horizontal speed along meanDirection() and mean vertical speed,
    /// scaled to the height of p_G by the shear law.
    SimTK::Vec3 meanVelocity(const SimTK::Vec3& p_G) const override;
    /// Delays and shear factors precomputed per point; the same numbers as velocity().
    std::unique_ptr<WindSampler> makeSampler(std::vector<SimTK::Vec3> points) const override;
    double meanSpeed() const { return meanSpeed_; }
    const SimTK::Vec3& meanDirection() const { return meanDir_; }  // unit, where the air moves
    const WindSeries& series() const { return series_; }

private:
    class Sampler;
    /// The rotated, sheared, faded-in series value at series time ts.
    SimTK::Vec3 at(double ts, double shear, double t) const;
    double calcShear(const SimTK::Vec3& p_G) const;
    ProfileSettings profile_;
    WindSeries series_;
    SeriesWindSettings s_;
    double rotation_ = 0;     // applied to the horizontal components
    double cosRotation_ = 1, sinRotation_ = 0;
    double meanSpeed_ = 0;
    double meanVertical_ = 0;
    SimTK::Vec3 meanDir_{1, 0, 0};
};

}  // namespace boresight::wind
