#pragma once
// Checks shared by the controller tests (header-only: GoogleTest assertions):
// a controller file that parses, parsing a text as "ctl.yaml", the message of
// a refused file, and an axis controller's steps against its own
// state-space form.
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include "controllers/axis_controller.hpp"
#include "controllers/control_config.hpp"
#include "src/common/error.hpp"

namespace boresight::testing {

/// A valid controller file: both axes, a notch on EL, feedforward, torque limit.
inline const char* const kValidControlFile = R"(sample_rate_hz: 200
axes:
  az:
    position: {kp: 3.0, ki: 1.0}
    velocity: {kp: 9.0e9, ki: 5.0}
    drive: {lag_s: 0.003, delay_s: 0.001}
  el:
    position: {kp: 3.0}
    velocity: {kp: 4.0e9, ki: 5.0}
    filters:
      - {type: notch, frequency_hz: 4.5, width_hz: 2, depth_db: 20}
    feedforward: {velocity: 1, acceleration: 1, inertia_kgm2: auto}
    drive: {lag_s: 0.003, delay_s: 0.001, torque_limit_nm: 1.0e7}
)";

/// A controller file text parsed as the file "ctl.yaml".
inline control::ControlConfig parseControl(const std::string& text) {
    return control::parseControlConfig(YamlNode::loadString(text, "ctl.yaml"));
}

/// `s` with the first `from` replaced by `to` (a variant of a valid file).
inline std::string replaceFirst(std::string s, const std::string& from, const std::string& to) {
    s.replace(s.find(from), from.size(), to);
    return s;
}

/// `text` is refused with a message naming ctl.yaml, `key` and `reason`.
inline void expectControlError(const std::string& text, const std::string& key, const std::string& reason) {
    try {
        parseControl(text);
        FAIL() << "expected an error about " << key;
    } catch (const InputError& e) {
        const std::string msg = e.what();
        EXPECT_NE(msg.find("ctl.yaml"), std::string::npos) << msg;
        EXPECT_NE(msg.find(key), std::string::npos) << msg;
        EXPECT_NE(msg.find(reason), std::string::npos) << msg;
    }
}

/// `samples` steps of `ctl` from rest with random small inputs (seed `seed`)
/// equal its linear model's output and state within `tolRel`.
inline void expectStepsMatchLinearModel(control::AxisController& ctl, unsigned seed, int samples, double tolRel) {
    const lti::StateSpace lin = ctl.linearModel();
    ASSERT_EQ(lin.states(), ctl.numStates());
    Eigen::VectorXd x = Eigen::VectorXd::Zero(lin.states());
    std::mt19937_64 g(seed);
    std::normal_distribution<double> N(0, 1);
    for (int k = 0; k < samples; ++k) {
        control::AxisInputs in{1e-4 * N(g), 1e-3 * N(g), 1e-2 * N(g), 1e-4 * N(g), 1e-3 * N(g)};
        Eigen::VectorXd u(5);
        u << in.command, in.commandRate, in.commandAcc, in.encoder, in.motorRate;
        const double yLin = (lin.C * x + lin.D * u)(0);
        const double y = ctl.step(in);
        x = lin.A * x + lin.B * u;
        EXPECT_NEAR(y, yLin, tolRel * std::max(1.0, std::abs(y))) << "sample " << k;
        EXPECT_NEAR((ctl.state() - x).norm(), 0, tolRel * std::max(1.0, x.norm()));
    }
}

}  // namespace boresight::testing
