#include "src/linear/loop_analysis.hpp"

#include "src/common/error.hpp"

namespace boresight::linear {

LoopAnalysis analyzeAxisLoop(const model::BuiltSystem& sys, const control::ControlConfig& control,
                             const AxisPose& pose, const std::string& axis, const LoopAnalysisOptions& opt) {
    if (axis != "az" && axis != "el") throw InputError("", "--axis", "unknown axis '" + axis + "' (az or el)");
    LoopAnalysis a = analyzeAxisLoop(sys, buildServoPlant(sys, control, pose), control, axis, opt);
    a.pose = pose;
    return a;
}

std::complex<double> VelocityLoopModel::L(double fHz, double kp, double ki) const {
    const std::complex<double> z = std::exp(std::complex<double>(0, 2 * M_PI * fHz * samplePeriod));
    return (kp + ki * samplePeriod / (z - 1.0)) * Gv(fHz);
}

VelocityLoopModel buildVelocityLoop(const model::BuiltSystem& sys, const ServoPlant& plant,
                                    const control::ControlConfig& control, const std::string& axis) {
    if (axis != "az" && axis != "el") throw InputError("", "--axis", "unknown axis '" + axis + "' (az or el)");
    // Position controller of this axis removed: v_d = 1 * command_rate.
    control::ControlConfig c = control;
    control::AxisConfig& a = c.updAxis(axis);
    a.positionKp = 0;
    a.positionKi = 0;
    a.ffVelocity = 1;
    a.ffAcceleration = 0;
    a.rateLimit = 0;
    a.prefilter.clear();  // the command shaper is outside the loop: not part of G_v

    const ServoModel m = closeServo(sys, plant, c, axis);
    VelocityLoopModel v;
    v.axis = axis;
    v.samplePeriod = control.samplePeriod();
    // Stable apart from the position itself, an integrator of the axis rate
    // (an eigenvalue at z = 1, slightly off with gravity acting on an
    // imperfectly balanced axis).
    v.stable = true;
    const Eigen::VectorXcd ev = lti::eigenvalues(m.closedLoop);
    for (int i = 0; i < ev.size(); ++i) {
        const bool integrator = std::abs(ev(i) - 1.0) < 1e-4;
        if (integrator ? std::abs(ev(i)) > 1.0 + 1e-6 : std::abs(ev(i)) >= 1.0) v.stable = false;
    }
    v.input = m.input(axis + ".command_rate");
    v.output = m.output(axis + ".encoder");
    v.responder = std::make_shared<lti::FrequencyResponder>(m.closedLoop);
    return v;
}

LoopAnalysis analyzeLoop(const VelocityLoopModel& v, double kp, double ki, const LoopAnalysisOptions& opt) {
    LoopAnalysis a;
    a.axis = v.axis;
    const double fMax = opt.fMaxHz > 0 ? opt.fMaxHz : 0.98 * 0.5 / v.samplePeriod;
    auto L = [&](double f) { return v.L(f, kp, ki); };
    auto T = [&](double f) {
        const std::complex<double> l = L(f);
        return l / (1.0 + l);
    };
    a.margins = computeMargins(L, opt.fMinHz, fMax, 6000);
    a.bandwidthHz = bandwidthHz(T, opt.fMinHz, fMax, 6000);
    a.frequencyHz = lti::logspace(opt.fMinHz, fMax, opt.points);
    for (double f : a.frequencyHz) {
        a.openLoop.push_back(L(f));
        a.closedLoop.push_back(T(f));
    }
    return a;
}

LoopAnalysis analyzeAxisLoop(const model::BuiltSystem& sys, const ServoPlant& plant,
                             const control::ControlConfig& control, const std::string& axis,
                             const LoopAnalysisOptions& opt) {
    const VelocityLoopModel v = buildVelocityLoop(sys, plant, control, axis);
    const control::AxisConfig& cfg = control.axis(axis);
    LoopAnalysis a = analyzeLoop(v, cfg.positionKp, cfg.positionKi, opt);
    a.open = closeServo(sys, plant, control, axis);
    a.closed = closeServo(sys, plant, control, "");
    return a;
}

AxisLoopModel calcAxisLoopModel(const model::BuiltSystem& sys, const control::ControlConfig& control,
                                const AxisPose& pose, const std::string& axis, bool openLoop) {
    const ServoPlant plant = buildServoPlant(sys, control, pose);
    const ServoModel m = closeServo(sys, plant, control, openLoop ? axis : "");
    AxisLoopModel r;
    if (openLoop) {
        // L = -(encoder / loop_input): exported with the sign folded in, so that
        // L is the return ratio (margins from its frequency response, e.g.
        // freqresp/bode in Octave; Octave's margin() is unreliable on a
        // 76-state discrete model: docs/control.md).
        r.system = lti::select(m.closedLoop, {m.input(axis + ".loop_input")}, {m.output(axis + ".encoder")});
        r.system.C *= -1;
        r.system.D *= -1;
        r.input = axis + ".loop_input";
        r.output = "-" + axis + ".encoder";
    } else {
        r.system = lti::select(m.closedLoop, {m.input(axis + ".command")}, {m.output(axis + ".encoder")});
        r.input = axis + ".command";
        r.output = axis + ".encoder";
    }
    return r;
}

}  // namespace boresight::linear
