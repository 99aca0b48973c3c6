#pragma once
// Drive and sensor non-idealities of one axis (docs/control.md, "Drive
// non-idealities"): bearing friction, torque ripple and cogging, torque
// noise, encoder resolution and noise, motor-rate sensor noise. Pure
// functions of their inputs; the run applies them (src/sim/servo.cpp). All
// off by default.
#include <cstdint>
#include <vector>

namespace boresight::control {

/// Friction torque of the axis bearing, acting on the load side against the
/// axis rate w (rad/s):
///   tau_f(w) = -[F_c + (F_s - F_c) exp(-(w/w_s)^2)] tanh(w/w_e) - b w
/// F_c Coulomb, F_s breakaway (static) torque, w_s Stribeck velocity, b
/// viscous coefficient; tanh(w/w_e) is the smooth stand-in for sign(w) that
/// keeps the right-hand side differentiable for the integrator.
struct FrictionConfig {
    double coulombNm = 0;          // F_c >= 0
    double breakawayNm = 0;        // F_s >= F_c (the file's default: F_c, no Stribeck peak)
    double stribeckVelocity = 0;   // w_s, rad/s (> 0 when F_s > F_c)
    double viscous = 0;            // b, N m s/rad
    double smoothingVelocity = 0;  // w_e, rad/s (> 0 when F_c or F_s > 0)

    bool enabled() const { return coulombNm > 0 || breakawayNm > 0 || viscous > 0; }
};

/// The friction torque (N m, sign opposite to the rate).
double frictionTorque(const FrictionConfig& f, double rate);

/// The breakaway torque the regularised law actually has: the largest
/// Coulomb-plus-Stribeck torque over all rates, the viscous part aside (F_s
/// for w_e << w_s), by a scan of the curve.
double peakFrictionTorque(const FrictionConfig& f);

/// One torque-ripple or cogging term added to the drive torque:
///   (amplitude + fraction * tau) sin(phase(t) + phi)
/// with phase = cycles per motor revolution * motor angle (per_revolution)
/// or 2 pi f t (frequency_hz); tau the applied drive torque.
struct RippleConfig {
    double amplitudeNm = 0;   // cogging: independent of the torque
    double fraction = 0;      // ripple: a fraction of the applied torque
    double perRevolution = 0; // cycles per revolution of the motor angle (0: use frequencyHz)
    double frequencyHz = 0;   // fixed frequency (0: use perRevolution)
    double phase = 0;         // phi, rad
};

/// Sum of the ripple terms (N m) at motor angle `motorAngle` (rad, motor
/// side), time t and applied torque `torque`.
double rippleTorque(const std::vector<RippleConfig>& r, double motorAngle, double t, double torque);

/// Encoder and motor-rate sensor.
struct EncoderConfig {
    int bits = 0;          // resolution, bits per turn (0 = ideal)
    double noise = 0;      // rad RMS, white, added before quantisation
    double rateNoise = 0;  // rad/s RMS on the motor-side velocity sensor
};

/// Quantisation step of a `bits`-bit encoder: 2 pi / 2^bits (rad).
double encoderStep(int bits);

/// What a `bits`-bit encoder reads for `angle` (round to the nearest count;
/// bits = 0: the angle itself).
double quantise(double angle, int bits);

/// Standard normal number, a pure function of (seed, stream, index):
/// counter-based (SplitMix64 hash of the three, Box-Muller), so that a run
/// gives the same noise whatever else it does and a resumed run continues it.
double gaussian(std::uint64_t seed, std::uint64_t stream, std::int64_t index);

}  // namespace boresight::control
