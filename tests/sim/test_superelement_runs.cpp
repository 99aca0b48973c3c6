// A superelement in the time domain: a flexible 8 m dish (a Craig-Bampton
// superelement of ribs and hoops, 12 modes) on an elevation structure
// lighter than itself, under the servo loops with command steps, a command
// sine and a torque step, run by both solvers (`boresight verify`). The
// nonlinear run integrates the chain realisation of the superelement
// (docs/model-format.md, "How a superelement becomes bodies"); the modal
// solver uses the linear model at the pose: the two must agree.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <sstream>
#include <string>

#include "support/dish_model.hpp"
#include "support/test_util.hpp"

namespace boresight {
namespace {

constexpr double kPeTol = 0.005;        // dynamic PE and control, relative (measured: <= 0.07 %)
constexpr double kResidualTol = 0.02;   // dynamic residual, relative (measured: <= 0.4 %)

/// The dish of tests/support/dish_model.hpp (f1 = 4 m, D = 8 m, 8 ribs,
/// 4 rings, 7.5 t) on an elevation structure of 5 t, with drives and optics.
std::string dishModel() {
    testing::DishModelOptions o = testing::servoDishOptions();
    return testing::dishModel(o);
}

const char* const kCase = R"(name: dish-steps
model: dish.urdf
type: tracking
pose: {azimuth_deg: 0, elevation_deg: 45}
duration_s: 20
settling_s: 0.5
modal: {cutoff_hz: 1000}
excitation:
  - {type: command_step, axis: el, amplitude_arcsec: 10, time_s: 1}
  - {type: command_sine, axis: az, amplitude_arcsec: 5, frequency_hz: 0.7, start_s: 2}
  - {type: torque_step, link: el_structure, axis: [0, 0, 1], torque_nm: 2.0e4, time_s: 5}
)";

TEST(SuperelementRuns, NonlinearChainAgreesWithTheModalSolver) {
    testing::TempDir dir;
    dir.write("dish.urdf", dishModel());
    dir.write("control.yaml", testing::kDishControl);
    const auto casePath = dir.write("case.yaml", kCase);
    const testing::CliResult r = testing::runCli({"verify", casePath.string(), "--out", (dir / "v").string()});
    ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
    const nlohmann::json nl = nlohmann::json::parse(testing::readText(dir / "v" / "nonlinear" / "summary.json"));
    const nlohmann::json md = nlohmann::json::parse(testing::readText(dir / "v" / "modal" / "summary.json"));
    ASSERT_EQ(nl["status"], "ok");
    ASSERT_EQ(md["status"], "ok");
    for (const char* axis : {"xel", "el"}) {
        for (const char* what : {"pe_arcsec", "control_arcsec", "residual_arcsec"}) {
            const double a = nl[what][axis]["dynamic"].get<double>(), b = md[what][axis]["dynamic"].get<double>();
            std::cout << "[ measured ] " << what << " " << axis << " dynamic: nonlinear " << a << ", modal " << b << "\n";
            ASSERT_GT(a, 0) << what << " " << axis;
            const double tol = std::string(what) == "residual_arcsec" ? kResidualTol : kPeTol;
            EXPECT_NEAR(b / a, 1.0, tol) << what << " " << axis;
        }
    }
    // The dish deforms: the residual (structure between encoders and optics) is not zero.
    EXPECT_GT(nl["residual_arcsec"]["xel"]["dynamic"].get<double>(), 0.01);
}

}  // namespace
}  // namespace boresight
