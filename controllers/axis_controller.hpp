#pragma once
// The discrete cascaded controller of one axis, sampled at period T.
//
// At sample k, with r the commanded position, y the encoder reading and w
// the motor-side velocity (load units):
//   e_p = r - y
//   v_d = kp_p e_p + ki_p xp + ff_v r'          (clamped to the rate limit)
//   e_v = v_d - w
//   u   = kp_v (e_v + ki_v xv)
//   tau = F(u) + ff_a (1 + e_J) J r''            (F: the filter chain; ff_a = 0
//                                                 with velocity_only)
//   tau clamped to the torque limit
//   xp += T e_p, xv += T e_v                     (forward Euler; held while a
//                                                 limit is active: anti-windup)
// With a command prefilter P (sections on the reference), r, r' and r'' are
// first replaced by P r, P r', P r''. The feedforward latency is the caller's:
// it passes r' and r'' of the trajectory at t - latency (sim/servo.cpp).
// The torque command then passes the drive stage (transport delay, first-order
// lag), which is part of the plant model, not of this class.
//
// linearModel() returns exactly the unsaturated difference equations as a
// discrete state-space model; tests check step() against it.
#include <Eigen/Dense>

#include <array>
#include <vector>

#include "controllers/control_config.hpp"
#include "src/lti/statespace.hpp"

namespace boresight::control {

/// Second-order section y = (b0 + b1 z^-1 + b2 z^-2)/(1 + a1 z^-1 + a2 z^-2) x.
struct Biquad {
    double b0 = 1, b1 = 0, b2 = 0, a1 = 0, a2 = 0;
};

/// Bilinear transform with prewarping at the filter frequency.
Biquad designFilter(const FilterConfig& f, double T);

struct AxisInputs {
    double command = 0;       // rad
    double commandRate = 0;   // rad/s
    double commandAcc = 0;    // rad/s^2
    double encoder = 0;       // rad
    double motorRate = 0;     // rad/s (load units)
    double ffInertia = 0;     // kg m^2: J of this sample for the feedforward (0 = the controller's own)
};

class AxisController {
public:
    /// torqueLimit: N m (0 = none); inertia: J for the acceleration feedforward.
    AxisController(const AxisConfig& config, double samplePeriod, double torqueLimit, double inertia);

    /// One sample: returns the torque command (N m, load side) and advances the state.
    double step(const AxisInputs& in);

    /// The same sample on a state held elsewhere (a run keeps it in the
    /// Simbody State): `x` has numStates() entries and is advanced in place;
    /// `saturated` (optional) gets whether the torque limit clipped. No heap
    /// allocation; the controller itself is not changed.
    double step(const AxisInputs& in, double* x, bool* saturated = nullptr) const;

    /// Set the prefilter states of a state held elsewhere to their steady
    /// state for constant references (a run starting at rest at `in`'s
    /// command); call after preloadTorque, which clears them.
    void preloadReference(const AxisInputs& in, double* x) const;

    /// Number of controller states: 2 integrators + 2 per filter section +
    /// 6 per prefilter section (position, rate and acceleration).
    int numStates() const { return static_cast<int>(x_.size()); }

    /// preloadTorque on a state held elsewhere (numStates() entries).
    bool preloadTorque(double torque, double* x) const;

    /// Preload the integrators so that the output equals `torque` with zero
    /// errors (start from a static equilibrium without a transient): the
    /// velocity integrator, or with a P velocity loop the position integrator.
    /// Returns false (states zero) when neither loop integrates: the axis
    /// then needs a steady position error to hold the torque and starts with
    /// a transient.
    bool preloadTorque(double torque);

    /// Controller states: [xp, xv, filter states...].
    const Eigen::VectorXd& state() const { return x_; }
    void setState(const Eigen::VectorXd& x) { x_ = x; }

    /// Inputs [command, commandRate, commandAcc, encoder, motorRate], output [torque].
    lti::StateSpace linearModel() const;

    bool saturated() const { return saturated_; }
    const AxisConfig& config() const { return cfg_; }
    double samplePeriod() const { return T_; }
    double torqueLimit() const { return torqueLimit_; }
    double inertia() const { return inertia_; }
    /// Effective acceleration-feedforward gain: ff_a, or 0 with velocity_only.
    double accelerationGain() const { return cfg_.ffVelocityOnly ? 0.0 : cfg_.ffAcceleration; }

private:
    /// linearModel() without the prefilter.
    lti::StateSpace coreLinearModel() const;

    AxisConfig cfg_;
    double T_, torqueLimit_, inertia_;
    std::vector<Biquad> filters_, prefilter_;
    Eigen::VectorXd x_;
    bool saturated_ = false;
};

}  // namespace boresight::control
