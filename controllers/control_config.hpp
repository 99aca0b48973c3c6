#pragma once
// Controller parameters of the cascaded main-axis loops, read from a YAML file
// next to the model (models/atlast50/control.yaml). Format: docs/control.md.
#include <optional>
#include <string>
#include <vector>

#include "controllers/drive_effects.hpp"
#include "src/common/yaml_util.hpp"

namespace boresight::control {

enum class FilterType { LowPass, Notch };

/// A second-order filter on the torque command, discretised by the bilinear
/// transform with prewarping at its frequency.
struct FilterConfig {
    FilterType type = FilterType::LowPass;
    double frequencyHz = 0;
    double damping = 0.7;     // low-pass: damping ratio
    double widthHz = 0;       // notch: -3 dB width
    double depthDb = 0;       // notch: attenuation at the centre frequency
};

struct AxisConfig {
    std::string axis;         // "az" / "el"
    // Position loop: velocity demand = kp e + ki int(e) [+ feedforward]
    double positionKp = 0;    // 1/s
    double positionKi = 0;    // 1/s^2
    double rateLimit = 0;     // rad/s, 0 = none (clamp of the velocity demand)
    // Velocity loop (motor-side velocity): torque = kp (e + ki int(e))
    double velocityKp = 0;    // N m s/rad
    double velocityKi = 0;    // 1/s
    std::vector<FilterConfig> filters;
    // Feedforward gains (0 = off): velocity demand += ffVelocity * commanded rate;
    // torque += ffAcceleration * J * commanded acceleration.
    double ffVelocity = 0;
    double ffAcceleration = 0;
    std::optional<double> inertia;  // J for the acceleration feedforward; empty = from the model
    // Feedforward as implemented (docs/control.md, "Feedforward"): the
    // acceleration feedforward uses (1 + ffInertiaError) J; the rate and
    // acceleration are taken from the trajectory ffLatencyS earlier; with
    // ffVelocityOnly the acceleration term is off whatever ffAcceleration
    // says (also when a case switches feedforward on); with
    // ffInertiaFollowsElevation (azimuth) J follows the commanded elevation.
    double ffInertiaError = 0;      // fraction, in [-0.9, 1]
    double ffLatencyS = 0;          // s, >= 0
    bool ffVelocityOnly = false;
    bool ffInertiaFollowsElevation = false;
    /// Command shaper: second-order sections applied to the position, rate
    /// and acceleration reference alike, before the loops and feedforward.
    std::vector<FilterConfig> prefilter;
    // Drive torque stage.
    double lagS = 0;          // first-order lag time constant, s (0 = none)
    double delayS = 0;        // transport delay, s
    std::optional<double> torqueLimit;  // N m; empty = the model's bs:drive torque_limit
    // Drive and sensor non-idealities (docs/control.md, "Drive non-idealities"), all off by default.
    FrictionConfig friction;            // bearing friction on the axis
    std::vector<RippleConfig> ripple;   // torque ripple and cogging
    double torqueNoiseNm = 0;           // white torque noise, RMS, held over each sample
    EncoderConfig encoder;              // resolution and noise; motor-rate sensor noise

    /// Any of the non-idealities that act as forces on the structure
    /// (friction, ripple): the nonlinear solver only.
    bool hasDriveForces() const { return friction.enabled() || !ripple.empty(); }
};

struct ControlConfig {
    std::string file;
    double sampleRateHz = 200;
    AxisConfig az, el;

    const AxisConfig& axis(const std::string& name) const;
    AxisConfig& updAxis(const std::string& name);
    double samplePeriod() const { return 1.0 / sampleRateHz; }
};

/// Parse and validate; every error names the file, the key and the reason.
ControlConfig loadControlConfig(const std::string& path);
ControlConfig parseControlConfig(const YamlNode& root);

/// YAML text of a configuration (what `boresight tune` prints).
std::string toYaml(const ControlConfig& c);

/// The default controller file of a model: control.yaml in the model's folder.
std::string defaultControlPath(const std::string& modelPath);

}  // namespace boresight::control
