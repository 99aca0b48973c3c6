#include "controllers/axis_controller.hpp"

#include <algorithm>
#include <cmath>

namespace boresight::control {

Biquad designFilter(const FilterConfig& f, double T) {
    // Analog prototype H(s) = (n2 s^2 + n1 s + n0) / (s^2 + d1 s + d0), with the
    // frequency prewarped so the digital filter matches at f.
    const double w = 2.0 / T * std::tan(M_PI * f.frequencyHz * T);
    double n2, n1, n0, d1, d0 = w * w;
    if (f.type == FilterType::LowPass) {
        n2 = 0;
        n1 = 0;
        n0 = w * w;
        d1 = 2 * f.damping * w;
    } else {
        const double zp = f.widthHz / (2 * f.frequencyHz);           // pole damping from the -3 dB width
        const double zz = zp * std::pow(10.0, -f.depthDb / 20.0);    // depth = zz/zp at the centre
        n2 = 1;
        n1 = 2 * zz * w;
        n0 = w * w;
        d1 = 2 * zp * w;
    }
    const double c = 2.0 / T, c2 = c * c;
    const double a0 = c2 + d1 * c + d0;
    Biquad b;
    b.b0 = (n2 * c2 + n1 * c + n0) / a0;
    b.b1 = (2 * n0 - 2 * n2 * c2) / a0;
    b.b2 = (n2 * c2 - n1 * c + n0) / a0;
    b.a1 = (2 * d0 - 2 * c2) / a0;
    b.a2 = (c2 - d1 * c + d0) / a0;
    return b;
}

namespace {

/// One sample of a biquad in direct form II transposed, states (s1, s2)
/// updated in place (s1 uses the old s2, so s1 first).
inline double biquadStep(const Biquad& b, double v, double* sec) {
    const double y = b.b0 * v + sec[0];
    sec[0] = b.b1 * v - b.a1 * y + sec[1];
    sec[1] = b.b2 * v - b.a2 * y;
    return y;
}

inline double dcGain(const Biquad& b) { return (b.b0 + b.b1 + b.b2) / (1 + b.a1 + b.a2); }

/// Steady state of a biquad for a constant input v; returns the output.
inline double biquadSteady(const Biquad& b, double v, double* sec) {
    const double y = dcGain(b) * v;
    sec[1] = b.b2 * v - b.a2 * y;
    sec[0] = b.b1 * v - b.a1 * y + sec[1];
    return y;
}

}  // namespace

AxisController::AxisController(const AxisConfig& config, double T, double torqueLimit, double inertia)
    : cfg_(config), T_(T), torqueLimit_(torqueLimit), inertia_(inertia) {
    for (const auto& f : cfg_.filters) filters_.push_back(designFilter(f, T));
    for (const auto& f : cfg_.prefilter) prefilter_.push_back(designFilter(f, T));
    x_ = Eigen::VectorXd::Zero(2 + 2 * static_cast<int>(filters_.size()) + 6 * static_cast<int>(prefilter_.size()));
}

void AxisController::preloadReference(const AxisInputs& in, double* x) const {
    double* pf = x + 2 + 2 * filters_.size();
    std::array<double, 3> v{{in.command, in.commandRate, in.commandAcc}};
    for (std::size_t i = 0; i < prefilter_.size(); ++i)
        for (int j = 0; j < 3; ++j) v[j] = biquadSteady(prefilter_[i], v[j], pf + 6 * i + 2 * j);
}

double AxisController::step(const AxisInputs& in) {
    return step(in, x_.data(), &saturated_);
}

double AxisController::step(const AxisInputs& in, double* x, bool* saturatedOut) const {
    // Command shaper on the reference (position, rate and acceleration alike).
    double r = in.command, rd = in.commandRate, rdd = in.commandAcc;
    double* pf = x + 2 + 2 * filters_.size();
    for (std::size_t i = 0; i < prefilter_.size(); ++i) {
        r = biquadStep(prefilter_[i], r, pf + 6 * i);
        rd = biquadStep(prefilter_[i], rd, pf + 6 * i + 2);
        rdd = biquadStep(prefilter_[i], rdd, pf + 6 * i + 4);
    }
    const double ep = r - in.encoder;
    double vd = cfg_.positionKp * ep + cfg_.positionKi * x[0] + cfg_.ffVelocity * rd;
    bool rateClamped = false;
    if (cfg_.rateLimit > 0 && std::abs(vd) > cfg_.rateLimit) {
        vd = std::copysign(cfg_.rateLimit, vd);
        rateClamped = true;
    }
    const double ev = vd - in.motorRate;
    const double u = cfg_.velocityKp * (ev + cfg_.velocityKi * x[1]);
    // Filter chain, direct form II transposed, states (s1, s2) per section,
    // updated in place (s1 uses the old s2, so s1 first).
    double v = u;
    for (std::size_t i = 0; i < filters_.size(); ++i) v = biquadStep(filters_[i], v, x + 2 + 2 * i);
    const double J = (in.ffInertia > 0 ? in.ffInertia : inertia_) * (1 + cfg_.ffInertiaError);
    double tau = v + accelerationGain() * J * rdd;
    bool saturated = false;
    if (torqueLimit_ > 0 && std::abs(tau) > torqueLimit_) {
        tau = std::copysign(torqueLimit_, tau);
        saturated = true;
    }
    // Conditional integration: no integration that would push further into a limit.
    const bool holdV = saturated && ev * tau > 0;
    const bool holdP = (rateClamped && ep * vd > 0) || holdV;
    x[0] += holdP ? 0.0 : T_ * ep;
    x[1] += holdV ? 0.0 : T_ * ev;
    if (saturatedOut) *saturatedOut = saturated;
    return tau;
}

bool AxisController::preloadTorque(double torque) { return preloadTorque(torque, x_.data()); }

bool AxisController::preloadTorque(double torque, double* x) const {
    std::fill(x, x + numStates(), 0.0);
    // Steady state of each filter for a constant input u: output = DC gain * u.
    double dc = 1.0;
    for (const auto& b : filters_) dc *= dcGain(b);
    if (torque == 0) return true;
    if (cfg_.velocityKp <= 0 || dc == 0) return false;
    const double u = torque / dc;
    if (cfg_.velocityKi > 0) x[1] = u / (cfg_.velocityKp * cfg_.velocityKi);
    else if (cfg_.positionKi > 0) x[0] = u / (cfg_.velocityKp * cfg_.positionKi);  // vd = u / Kv at rest
    else return false;
    double v = u;
    for (std::size_t i = 0; i < filters_.size(); ++i) v = biquadSteady(filters_[i], v, x + 2 + 2 * i);
    return true;
}

lti::StateSpace AxisController::linearModel() const {
    const lti::StateSpace core = coreLinearModel();
    const int np = static_cast<int>(prefilter_.size());
    if (np == 0) return core;
    // Prefilter chains on the three reference inputs (states 6 i + 2 j, j =
    // position, rate, acceleration), in series before the core's inputs 0-2.
    const int nc = core.states(), npre = 6 * np;
    Eigen::MatrixXd Ap = Eigen::MatrixXd::Zero(npre, npre), Bp = Eigen::MatrixXd::Zero(npre, 3);
    Eigen::MatrixXd Cp = Eigen::MatrixXd::Zero(3, npre), Dp = Eigen::MatrixXd::Zero(3, 3);
    for (int j = 0; j < 3; ++j) {
        Eigen::RowVectorXd cv = Eigen::RowVectorXd::Zero(npre), dv = Eigen::RowVectorXd::Zero(3);
        dv(j) = 1;
        for (int i = 0; i < np; ++i) {
            const Biquad& b = prefilter_[i];
            const int k = 6 * i + 2 * j;
            Eigen::RowVectorXd cy = b.b0 * cv, dy = b.b0 * dv;
            cy(k) += 1;
            Ap.row(k) = b.b1 * cv - b.a1 * cy;
            Ap(k, k + 1) += 1;
            Bp.row(k) = b.b1 * dv - b.a1 * dy;
            Ap.row(k + 1) = b.b2 * cv - b.a2 * cy;
            Bp.row(k + 1) = b.b2 * dv - b.a2 * dy;
            cv = cy;
            dv = dy;
        }
        Cp.row(j) = cv;
        Dp.row(j) = dv;
    }
    lti::StateSpace s = core;
    const int n = nc + npre;
    s.A = Eigen::MatrixXd::Zero(n, n);
    s.B = Eigen::MatrixXd::Zero(n, 5);
    s.C = Eigen::MatrixXd::Zero(1, n);
    s.D = Eigen::MatrixXd::Zero(1, 5);
    s.A.topLeftCorner(nc, nc) = core.A;
    s.A.topRightCorner(nc, npre) = core.B.leftCols(3) * Cp;
    s.A.bottomRightCorner(npre, npre) = Ap;
    s.B.topLeftCorner(nc, 3) = core.B.leftCols(3) * Dp;
    s.B.topRightCorner(nc, 2) = core.B.rightCols(2);
    s.B.bottomLeftCorner(npre, 3) = Bp;
    s.C.leftCols(nc) = core.C;
    s.C.rightCols(npre) = core.D.leftCols(3) * Cp;
    s.D.leftCols(3) = core.D.leftCols(3) * Dp;
    s.D.rightCols(2) = core.D.rightCols(2);
    return s;
}

lti::StateSpace AxisController::coreLinearModel() const {
    const int nf = static_cast<int>(filters_.size());
    const int n = 2 + 2 * nf;
    lti::StateSpace s;
    s.dt = T_;
    s.inputs = {cfg_.axis + ".command", cfg_.axis + ".command_rate", cfg_.axis + ".command_acc",
                cfg_.axis + ".encoder", cfg_.axis + ".motor_rate"};
    s.outputs = {cfg_.axis + ".torque_command"};
    s.A = Eigen::MatrixXd::Zero(n, n);
    s.B = Eigen::MatrixXd::Zero(n, 5);
    s.C = Eigen::MatrixXd::Zero(1, n);
    s.D = Eigen::MatrixXd::Zero(1, 5);
    // u = kv*(vd - w) + kv*kvi*xv, vd = kp*(r - y) + ki*xp + ffv*r'
    // Write u = cu * x + du * inputs.
    Eigen::RowVectorXd cu = Eigen::RowVectorXd::Zero(n), du = Eigen::RowVectorXd::Zero(5);
    const double kv = cfg_.velocityKp;
    cu(0) = kv * cfg_.positionKi;
    cu(1) = kv * cfg_.velocityKi;
    du(0) = kv * cfg_.positionKp;
    du(1) = kv * cfg_.ffVelocity;
    du(3) = -kv * cfg_.positionKp;
    du(4) = -kv;
    // Integrators.
    s.A(0, 0) = 1;
    s.B(0, 0) = T_;
    s.B(0, 3) = -T_;
    // xv' = xv + T*(vd - w)
    s.A(1, 1) = 1;
    s.A(1, 0) = T_ * cfg_.positionKi;
    s.B(1, 0) = T_ * cfg_.positionKp;
    s.B(1, 1) = T_ * cfg_.ffVelocity;
    s.B(1, 3) = -T_ * cfg_.positionKp;
    s.B(1, 4) = -T_;
    // Filter chain: section input v_i = cv * x + dv * inputs; output y_i = b0 v_i + s1.
    Eigen::RowVectorXd cv = cu, dv = du;
    for (int i = 0; i < nf; ++i) {
        const Biquad& b = filters_[i];
        const int k = 2 + 2 * i;
        Eigen::RowVectorXd cy = b.b0 * cv, dy = b.b0 * dv;
        cy(k) += 1;
        // s1' = b1 v - a1 y + s2
        s.A.row(k) = b.b1 * cv - b.a1 * cy;
        s.A(k, k + 1) += 1;
        s.B.row(k) = b.b1 * dv - b.a1 * dy;
        // s2' = b2 v - a2 y
        s.A.row(k + 1) = b.b2 * cv - b.a2 * cy;
        s.B.row(k + 1) = b.b2 * dv - b.a2 * dy;
        cv = cy;
        dv = dy;
    }
    s.C.row(0) = cv;
    s.D.row(0) = dv;
    s.D(0, 2) += accelerationGain() * inertia_ * (1 + cfg_.ffInertiaError);
    return s;
}

}  // namespace boresight::control
