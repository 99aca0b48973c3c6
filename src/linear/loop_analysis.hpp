#pragma once
// Position-loop analysis of one axis: open-loop transfer (loop broken at the
// position feedback, other axis closed), margins, closed-loop
// reference-to-encoder response and its -3 dB bandwidth.
#include <complex>
#include <memory>
#include <string>
#include <vector>

#include "src/linear/margins.hpp"
#include "src/linear/servo_model.hpp"

namespace boresight::linear {

struct LoopAnalysis {
    std::string axis;
    AxisPose pose;
    Margins margins;
    double bandwidthHz = 0;
    std::vector<double> frequencyHz;
    std::vector<std::complex<double>> openLoop, closedLoop;  // L, T at frequencyHz
    ServoModel open, closed;
};

/// The loop of one axis with its position controller removed: the transfer
/// Gv(z) from the velocity demand to the encoder (velocity loop and the other
/// axis closed). The open position loop is L(z) = Cp(z) Gv(z) with
/// Cp(z) = kp + ki T / (z - 1) (the controller's forward-Euler integral), so
/// position gains can be changed without a new model.
struct VelocityLoopModel {
    std::string axis;
    double samplePeriod = 0;
    bool stable = false;       // velocity loops and the other axis stable
    std::shared_ptr<lti::FrequencyResponder> responder;
    int input = 0, output = 0;
    std::complex<double> Gv(double fHz) const { return (*responder)(input, output, fHz); }
    std::complex<double> L(double fHz, double kp, double ki) const;
};

VelocityLoopModel buildVelocityLoop(const model::BuiltSystem& sys, const ServoPlant& plant,
                                    const control::ControlConfig& control, const std::string& axis);

struct LoopAnalysisOptions {
    double fMinHz = 0.01;
    double fMaxHz = 0;     // 0: 0.98 x Nyquist
    int points = 2000;     // for the returned curves (margins use a denser internal grid)
};

/// Builds the plant at the pose and analyses the loop of `axis`.
LoopAnalysis analyzeAxisLoop(const model::BuiltSystem& sys, const control::ControlConfig& control,
                             const AxisPose& pose, const std::string& axis, const LoopAnalysisOptions& opt = {});

/// Position-loop margins and bandwidth from a velocity-loop model and position gains (cheap).
LoopAnalysis analyzeLoop(const VelocityLoopModel& v, double kp, double ki, const LoopAnalysisOptions& opt = {});

/// Same with a plant built beforehand (for gain searches: only the loops are closed anew).
LoopAnalysis analyzeAxisLoop(const model::BuiltSystem& sys, const ServoPlant& plant,
                             const control::ControlConfig& control, const std::string& axis,
                             const LoopAnalysisOptions& opt = {});

/// One axis's SISO discrete state-space model for other tools (`boresight
/// linearize`, the Python module). Open: L(z), the return ratio with the
/// position loop of `axis` broken, from `<axis>.loop_input` to the encoder
/// with the sign folded in (output "-<axis>.encoder"), so that its frequency
/// response gives the margins. Closed: T(z) from `<axis>.command` to
/// `<axis>.encoder`. Input and output in rad; signals: docs/control.md.
struct AxisLoopModel {
    lti::StateSpace system;     ///< discrete (dt = the control sample period)
    std::string input, output;  ///< signal names as above
};
AxisLoopModel calcAxisLoopModel(const model::BuiltSystem& sys, const control::ControlConfig& control,
                                const AxisPose& pose, const std::string& axis, bool openLoop);

}  // namespace boresight::linear
