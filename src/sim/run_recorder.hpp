#pragma once
// What every solver records of a run, the same way: the channels of the time
// series (docs/case-format.md, "Outputs"), the samples of the pointing
// statistics (every control sample after settling, whatever the output rate),
// the body frames for rendering, the runaway checks, and the statistics at the
// end. The nonlinear runner (simulation.cpp) and the modal solver
// (modal_run.cpp) both record through it, so their outputs have one layout.
// In a wind case the channels also hold the wind at a reference point and
// the aerodynamic force and moment of every loaded body (docs/case-format.md,
// "timeseries.h5").
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "wind/aero.hpp"

#include "src/pointing/optics.hpp"
#include "src/sim/simulation.hpp"

namespace boresight::sim {

/// Divergence thresholds: far outside anything a working servo produces.
inline constexpr double kRunawayAxisError = 0.1;   // rad (5.7 deg) between command and encoder
inline constexpr double kRunawayPointing = 0.05;   // rad (2.9 deg) line of sight off the command

/// One control sample, SI units.
struct SampleValues {
    double t = 0;
    AxisCommands cmd;
    std::array<double, 2> encoder{{0, 0}}, motorRate{{0, 0}};   // rad, rad/s (load side)
    std::array<double, 2> torqueCommand{{0, 0}}, torque{{0, 0}};  // N m: controller output, applied
    pointing::SkyOffset pe;                                      // rad
    // Wind cases, for the aerodynamic load channels (one of the two, else NaN):
    const SimTK::State* state = nullptr;   // nonlinear runner: the state at t (realized to Velocity)
    const double* aeroLoads = nullptr;     // modal solver: fx fy fz mx my mz per load group (aeroGroups())
};

/// The site point whose wind a wind case records (docs/case-format.md): the
/// reference point of the model's first dish element (else of its first
/// dish, bluff or drag element; else the site origin) with every joint at
/// zero.
SimTK::Vec3 windReferencePointOf(const model::BuiltSystem& sys);

class RunRecorder {
public:
    /// Storage reserved for the run of `p` with `frameNq` coordinates per frame.
    RunRecorder(const PreparedCase& p, int frameNq);

    /// "" or why the sample is a runaway (axis or line of sight far off the
    /// command). `where` describes the structure for the message (may be empty).
    static std::string runawayReason(const SampleValues& v, const std::string& where = "");

    /// Record sample k (channels at the output rate, or always if `force`;
    /// statistics samples after settling unless `diverged`).
    void record(long k, const SampleValues& v, bool diverged);
    /// Whether record(k, ...) writes the channels (output rate).
    bool wantsChannels(long k) const { return k % outputEvery_ == 0; }
    /// Wind cases: the loaded bodies whose loads are recorded (AeroForce::loadGroups), else empty
    /// (also with output.aero_channels: false).
    const std::vector<std::string>& aeroGroups() const { return aeroGroups_; }
    /// The site point whose wind is recorded (wind cases).
    const SimTK::Vec3& windReferencePoint() const { return windPoint_; }
    bool wantsFrame(long k) const { return frameEvery_ > 0 && k % frameEvery_ == 0; }
    void addFrame(double t, const double* q);

    Recording& recording() { return result_.recording; }
    RunResult& result() { return result_; }
    const RunResult& result() const { return result_; }
    const std::vector<double>& statT() const { return statT_; }
    const std::array<std::vector<double>, 6>& statX() const { return statX_; }
    /// The pointing model at each statistics sample's commanded elevation (xel, el).
    const std::array<std::vector<double>, 2>& statModel() const { return statModel_; }
    /// Append saved statistics samples (a resumed run).
    void appendStats(const std::vector<double>& t, const std::array<std::vector<double>, 6>& x,
                     const std::array<std::vector<double>, 2>& model);

    /// The statistics over the window after settling into the result, which
    /// is handed over (call once).
    RunResult finish();

private:
    void recordWind(const SampleValues& v, std::vector<std::vector<double>>& channels);
    const PreparedCase& p_;
    const PointingModel& pointingModel_;   // of p_'s telescope
    long outputEvery_ = 1, frameEvery_ = 0;
    std::size_t baseChannels_ = 0;
    const wind::WindField* wind_ = nullptr;          // wind cases
    SimTK::Vec3 windPoint_{0};
    std::unique_ptr<wind::AeroInput> aeroInput_;
    std::unique_ptr<wind::AeroForce> aeroLoads_;    // evaluates the loads at a state (not in the system)
    std::vector<std::string> aeroGroups_;
    std::vector<SimTK::Vec3> groupForce_, groupMoment_;
    RunResult result_;
    std::vector<double> statT_;
    std::array<std::vector<double>, 6> statX_;
    std::array<std::vector<double>, 2> statModel_;
};

}  // namespace boresight::sim
