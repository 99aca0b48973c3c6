#pragma once
// A spatially coherent, height-dependent synthetic 3-component wind field
// (docs/wind-loads.md, "Wind field"; formulas in docs/wind-data.md, 6.6):
// u', v', w' generated on points of the plane normal to the mean wind by the
// spectral method of Veers (1988) (per frequency a Cholesky factor of the
// cross-spectral matrix sqrt(S_i S_j) Coh_ij), with the mean profile,
// sigma_u and the length scales as functions of height and roughness after
// EN 1991-1-4, and the exponential coherence of IEC 61400-1 Ed. 3 (B.15)
// with settable decays. CoherentWind convects such a field, generated on a
// regular lateral x height grid, with Taylor's frozen turbulence.
#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "wind/wind_field.hpp"
#include "wind/wind_synth.hpp"

namespace boresight::wind {

struct CoherenceSettings {
    /// Decay a_k of Coh_k(r, f) = exp(-a_k sqrt((f r / U_ref)^2 + (0.12 r / L_c)^2)), k = u, v, w; >= 0.
    double decay[3] = {12.0, 12.0, 12.0};
    /// Coherence scale L_c, m (> 0); 0: IEC 61400-1 default 8.1 * 0.7 * min(z_ref, 60 m).
    double scaleM = 0;
};

struct CoherentOptions {
    /// speedMs: RMS horizontal speed at the reference height heightM (the
    /// mean speed there is solved as in synthesizeWind, no rescaling after);
    /// turbulenceIntensity: sigma_u / U at the reference height (default
    /// EN 1991-1-4 1 / ln(z_ref / z0)); lengthScaleM: xLu at the reference
    /// height (default from lengthLaw), scaled with height like the law;
    /// durationS, rateHz, kind, roughnessM, lengthLaw, seed as for one point.
    /// directionRad is not used (CoherentWind orients the field).
    SynthOptions synth;
    ProfileLaw profile = ProfileLaw::Log;  ///< mean profile; the log law uses synth.roughnessM
    double shearExponent = 0.15;           ///< power law only
    CoherenceSettings coherence;
};

/// Check the options (InputError naming the option: non-finite or negative
/// decay, non-positive coherence scale, and everything resolveSpectrumModel checks).
void checkCoherentOptions(const CoherentOptions& options);

/// The profile of the options (reference height = synth.heightM).
ProfileSettings calcProfileSettings(const CoherentOptions& options);

/// The spectrum model at height z (m above ground): mean speed U(z) from the
/// profile, sigma_k constant with height (EN 1991-1-4 (4.4): sigma_u = I_ref
/// U_ref; sigma_v, sigma_w by the ratios of the spectrum kind), length
/// scales L_k(z) = L_k(z_ref) * L_law(z) / L_law(z_ref) (Davenport: L_D constant).
SpectrumModel resolveModelAtHeight(const CoherentOptions& options, double heightM);

/// Target coherence of component c between two points r metres apart (in
/// the plane normal to the mean wind) at f Hz; uRefMs is the mean speed at
/// the reference height.
double calcTargetCoherence(const CoherentOptions& options, double uRefMs, int component, double rM, double fHz);

/// The coherence scale L_c actually used (the default resolved).
double calcCoherenceScale(const CoherentOptions& options);

struct CoherentSeries {
    std::size_t samples = 0;   ///< N = round(duration * rate)
    double rateHz = 0;
    double meanSpeedRefMs = 0;                 ///< U(z_ref)
    std::vector<std::array<double, 2>> points; ///< (lateral y, height z above ground), m
    std::vector<SpectrumModel> models;         ///< per point
    /// Fluctuations in the mean-wind frame, component-major: values[c][i * samples + n].
    std::vector<double> values[3];
    std::size_t fftLength = 0;
    double independentAboveHz[3] = {0, 0, 0};  ///< above this every coherence is below 1e-12 (no Cholesky)
    double fluct(int c, std::size_t i, std::size_t n) const { return values[c][i * samples + n]; }
};

/// Generate u', v', w' (zero-mean fluctuations, m/s, mean-wind frame) at the
/// points (lateral, height). Deterministic for a given seed: the phases are
/// drawn as in synthesizeWind, component by component (u, v, w), frequency by
/// frequency, point by point. Throws InputError for coincident points or a
/// point at or below the roughness length.
CoherentSeries synthesizeCoherent(const CoherentOptions& options, const std::vector<std::array<double, 2>>& points);

/// An output series of synthesizeCoherentOutputs: the fluctuations of
/// generation point `node` delayed by delayS (x(t - delayS), applied exactly
/// as a phase per frequency; Taylor's frozen turbulence for a point delayS * U
/// downwind of the generation plane).
struct CoherentOutput {
    std::size_t node = 0;
    double delayS = 0;
};
/// As synthesizeCoherent, but values[c] holds one series per output (in
/// their order) instead of one per point; points[] and models[] stay per point.
CoherentSeries synthesizeCoherentOutputs(const CoherentOptions& options, const std::vector<std::array<double, 2>>& points,
                                         const std::vector<CoherentOutput>& outputs);

/// Load points for `wind synth --points`: CSV with the header line `x,y,z`
/// (site frame, m; z above the ground), one point per line; '#' lines and
/// blank lines are skipped. InputError(path, "line N", ...) for a malformed
/// row, a non-finite value, z <= 0; InputError(path, "", ...) for a missing
/// file or header, no rows, or more than 2000 rows.
std::vector<SimTK::Vec3> readPointsFile(const std::string& path);

/// The field at explicit points (site frame, wind from directionRad as in
/// SynthOptions: clockwise from north, x = east, y = north): per point the
/// east/north/up velocity U(z) along + fluctuations, the fluctuations
/// generated on the distinct (lateral, height) positions and delayed by
/// x_along / U_ref.
struct PointsField {
    std::vector<SimTK::Vec3> points;
    CoherentSeries series;                 ///< values per point (outputs), fluctuations in the mean-wind frame
    std::vector<std::size_t> node;         ///< generation point of each point
    std::vector<double> delayS;            ///< per point
    std::vector<double> meanSpeedMs;       ///< U(z) per point
    SimTK::Vec3 along{1, 0, 0}, lateral{0, 1, 0};
};
PointsField synthesizeAtPoints(const CoherentOptions& options, const std::vector<SimTK::Vec3>& points);

/// One line of the field check: achieved against target.
struct BandCheck {
    std::size_t point = 0;
    int component = 0;
    double lowHz = 0, highHz = 0;
    std::size_t bins = 0;
    double achieved = 0, target = 0;  ///< mean PSD over the band, (m/s)^2/Hz
};
struct CoherenceCheck {
    std::size_t a = 0, b = 0;
    int component = 0;
    double separationM = 0;   ///< in the plane normal to the wind
    double fHz = 0;
    std::size_t bins = 0;
    double achieved = 0, target = 0;  ///< co-coherence with the frozen-turbulence delay removed
};
struct FieldCheck {
    std::vector<BandCheck> bands;
    std::vector<CoherenceCheck> coherence;
};
/// Periodograms of the whole series of each point (fluctuations, mean
/// removed): PSD averaged over octave bands from 0.01 Hz (the last band ends
/// at the Nyquist frequency / 2), target = calcModelPsd averaged over the same
/// bins; co-coherence Re(S_ab e^{i 2 pi f (tau_a - tau_b)}) / sqrt(S_aa S_bb)
/// summed over the bins within +-10 % of each frequency, for every pair of
/// points (at most maxPairs, in order), target = the coherence weighted by the PSD.
FieldCheck calcFieldCheck(const CoherentOptions& options, const PointsField& field, const std::vector<double>& freqsHz,
                          std::size_t maxPairs = 100);

struct CoherentWindSettings {
    double fromAzimuth = 0;   ///< site azimuth the mean wind comes from (counter-clockwise from x), rad
    double groundZ = 0;       ///< site z of the ground, m
    bool frozenTurbulence = true;
    double rampS = 5;
    /// The grid in the plane normal to the mean wind through the site origin:
    /// lateral y in [-widthM/2, widthM/2], heights [bottomM, topM] above ground,
    /// nodes every spacingM (the last one on the edge; at least 2 per axis).
    double widthM = 80, bottomM = 2, topM = 70, spacingM = 10;
};

/// The coherent field over the grid, convected downwind at U(z_ref):
/// V(p, t) = s(t) (U(z_p) e + R (u', v', w')(y_p, z_p, t - x_p / U_ref)),
/// bilinear in (y, z) between nodes (clamped to the grid), linear in time
/// (clamped to the series), x_p, y_p along and across the mean wind.
class CoherentWind : public WindField {
public:
    CoherentWind(const CoherentOptions& options, const CoherentWindSettings& settings);
    SimTK::Vec3 velocity(const SimTK::Vec3& p_G, double t) const override;
    SimTK::Vec3 meanVelocity(const SimTK::Vec3& p_G) const override;
    std::unique_ptr<WindSampler> makeSampler(std::vector<SimTK::Vec3> points) const override;
    double meanSpeedRef() const { return series_.meanSpeedRefMs; }
    const SimTK::Vec3& meanDirection() const { return along_; }  ///< unit, where the air moves
    const CoherentSeries& series() const { return series_; }
    std::size_t gridColumns() const { return ny_; }
    std::size_t gridRows() const { return nz_; }
    double durationS() const { return double(series_.samples - 1) / series_.rateHz; }
    /// sqrt(mean(u^2 + v^2)) of the field at p over the whole series, without the fade-in.
    double calcRmsHorizontalSpeed(const SimTK::Vec3& p_G) const;

private:
    struct Where {  // what velocity() needs of a point
        double delayS = 0, meanMs = 0;
        std::size_t iy = 0, iz = 0;
        double fy = 0, fz = 0;
    };
    Where locate(const SimTK::Vec3& p_G) const;
    SimTK::Vec3 at(const Where& w, double t) const;
    class Sampler;
    CoherentOptions o_;
    CoherentWindSettings s_;
    ProfileSettings profile_;
    CoherentSeries series_;
    std::vector<double> ys_, zs_;
    std::size_t ny_ = 0, nz_ = 0;
    SimTK::Vec3 along_{1, 0, 0}, lateral_{0, 1, 0};
};

}  // namespace boresight::wind
