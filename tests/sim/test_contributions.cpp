// Per-mode contributions (src/sim/contributions): the variance decomposition
// rule on a two-mode system with known modal gains under a sinusoidal load
// (analytic shares and cross terms from the modes' frequency responses), and
// on runs of the mini model with the modal solver: the parts add up to the
// recorded pointing error, the variance matches the dynamic PE; the command.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <complex>
#include <filesystem>

#include "src/common/units.hpp"
#include "src/linear/discrete_modal.hpp"
#include "src/sim/contributions.hpp"
#include "support/test_util.hpp"

namespace fs = std::filesystem;
using namespace boresight;
using boresight::testing::sourcePath;

namespace {

constexpr double kAnalyticShare = 0.01;   // issue 17: analytic shares within 1 %
constexpr double kSumOfShares = 1e-9;     // the rule: shares add up to 1 exactly
// The sample variance against the time integral of the statistics (two
// quadratures of the same samples): 0.28 % measured on the mini torque step.
constexpr double kVarianceVsStatistics = 5e-3;

}  // namespace

TEST(Contributions, TwoModesWithKnownGainsGiveTheAnalyticShares) {
    // eta_i'' + 2 zeta_i w_i eta_i' + w_i^2 eta_i = b_i u, u = sin(W t);
    // PE = c_1 eta_1 + c_2 eta_2 (channel 0), PE' = c_1 eta_1 - c_2 eta_2
    // (channel 1). Steady state: P_i = c_i b_i / (w_i^2 - W^2 + 2 j zeta_i w_i W),
    // share_i = Re(P_i conj(P)) / |P|^2, own_i = |P_i|^2 / |P|^2.
    const double f[2] = {1.8, 3.0}, zeta[2] = {0.02, 0.03}, b[2] = {1.0, 1.5}, c[2] = {1.0, 0.7};
    const double fLoad = 2.3, T = 1e-3;
    linear::ModalPlant plant;
    plant.omega2.resize(2);
    plant.damping.resize(2);
    plant.rigidBody = {false, false};
    plant.Phi = Eigen::MatrixXd::Identity(2, 2);
    plant.Bm.resize(2, 1);
    plant.Cqm.resize(2, 2);
    plant.Cvm = Eigen::MatrixXd::Zero(2, 2);
    plant.Dstatic = Eigen::MatrixXd::Zero(2, 1);
    plant.residualPositions = Eigen::MatrixXd::Zero(2, 1);
    plant.y0 = Eigen::VectorXd::Zero(2);
    plant.inputs = {"u"};
    plant.outputs = {"pe", "pe2"};
    for (int i = 0; i < 2; ++i) {
        const double w = 2 * units::kPi * f[i];
        plant.omega2(i) = w * w;
        plant.damping(i) = 2 * zeta[i] * w;
        plant.Bm(i, 0) = b[i];
        plant.Cqm(0, i) = c[i];
        plant.Cqm(1, i) = i == 0 ? c[i] : -c[i];
    }
    linear::ModalStepper stepper(linear::discretizeModal(plant, T));
    // 60 s of transient (the slowest decays as exp(-zeta w t): 1e-6 after 60 s),
    // then 23 whole load periods... 100 s = 230 periods.
    const double W = 2 * units::kPi * fLoad;
    const long settle = static_cast<long>(60 / T), window = static_cast<long>(100 / T);
    sim::ContributionAccumulator acc(2);
    Eigen::VectorXd u(1);
    double part[2 * sim::kSpectrumChannels] = {0}, total[sim::kSpectrumChannels] = {0};
    for (long k = 0; k < settle + window; ++k) {
        u(0) = std::sin(W * (k + 0.5) * T);   // held over the period: its mid value
        const Eigen::VectorXd& y = stepper.step(u);
        if (k + 1 < settle) continue;
        const Eigen::VectorXd& x = stepper.getState();
        for (int i = 0; i < 2; ++i) {
            part[i * sim::kSpectrumChannels + 0] = plant.Cqm(0, i) * x(2 * i);
            part[i * sim::kSpectrumChannels + 1] = plant.Cqm(1, i) * x(2 * i);
        }
        total[0] = y(0);
        total[1] = y(1);
        acc.add(part, total);
    }
    for (int ch = 0; ch < 2; ++ch) {
        std::complex<double> P[2], sum = 0;
        for (int i = 0; i < 2; ++i) {
            const double w = 2 * units::kPi * f[i];
            P[i] = plant.Cqm(ch, i) * b[i] / std::complex<double>(w * w - W * W, 2 * zeta[i] * w * W);
            sum += P[i];
        }
        EXPECT_NEAR(acc.variance(ch) / (std::norm(sum) / 2), 1.0, kAnalyticShare) << "channel " << ch;
        for (int i = 0; i < 2; ++i) {
            const double share = std::real(P[i] * std::conj(sum)) / std::norm(sum);
            const double own = std::norm(P[i]) / std::norm(sum);
            EXPECT_NEAR(acc.share(i, ch), share, kAnalyticShare * std::abs(share)) << "channel " << ch << " mode " << i;
            EXPECT_NEAR(acc.ownShare(i, ch), own, kAnalyticShare * own) << "channel " << ch << " mode " << i;
        }
        EXPECT_NEAR(acc.share(0, ch) + acc.share(1, ch), 1.0, kSumOfShares);
    }
    // Between the modes the two responses are out of phase on channel 0
    // (cross terms cancel: own shares add to more than 1), in phase with the
    // sign flip on channel 1.
    EXPECT_GT(acc.ownShare(0, 0) + acc.ownShare(1, 0), 1.0);
    EXPECT_LT(acc.ownShare(0, 1) + acc.ownShare(1, 1), 1.0);
}

namespace {

nlohmann::json runContributions(const boresight::testing::TempDir& dir, const std::string& caseFile,
                                const std::string& name) {
    const fs::path out = dir.path() / name;
    const auto r = boresight::testing::runCli({"contributions", caseFile, "--out", out.string(), "--quiet"});
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("| **sum** |"), std::string::npos) << r.out;
    EXPECT_EQ(boresight::testing::readText(out / "contributions.md"), r.out);
    return nlohmann::json::parse(boresight::testing::readText(out / "contributions.json"));
}

/// The rule on a real run: shares add up to 1 per channel, the sample RMS is
/// the dynamic value of the statistics, modes ascend and are described.
void checkRule(const nlohmann::json& j) {
    for (const char* ch : {"pe_xel", "pe_el", "ctrl_xel", "ctrl_el", "res_xel", "res_el"}) {
        double sum = 0, own = 0;
        for (const auto& p : j["parts"]) {
            sum += p["share"][ch].get<double>();
            own += p["own"][ch].get<double>();
        }
        EXPECT_NEAR(sum, 1.0, kSumOfShares) << ch;
        EXPECT_NEAR(own, j["sum_own_shares"][ch].get<double>(), 1e-12) << ch;
        EXPECT_NEAR(j["sample_rms_arcsec"][ch].get<double>() / j["dynamic_arcsec"][ch].get<double>(), 1.0,
                    kVarianceVsStatistics)
            << ch;
    }
    double last = -1e300;
    int modes = 0;
    for (const auto& p : j["parts"]) {
        if (p["kind"] != "mode" && p["kind"] != "axis") continue;
        ++modes;
        EXPECT_GE(p["frequency_hz"].get<double>(), last);
        last = p["frequency_hz"].get<double>();
        EXPECT_FALSE(p["motion"].get<std::string>().empty());
    }
    EXPECT_GT(modes, 1);
}

const nlohmann::json& partNamed(const nlohmann::json& j, const std::string& kind) {
    for (const auto& p : j["parts"])
        if (p["kind"] == kind) return p;
    ADD_FAILURE() << "no part " << kind;
    return j;
}

}  // namespace

TEST(Contributions, MiniModelTorqueStepSplitsIntoItsModes) {
    // Held pose, a torque step on M2: the modes and the static correction
    // make the whole signal, the command part has no variance.
    boresight::testing::TempDir dir;
    const fs::path c = dir.write(
        "mini.yaml", "name: mini-contrib\nmodel: " + sourcePath("models/mini/mini.urdf") +
                         "\npose: {azimuth_deg: 30, elevation_deg: 40}\nduration_s: 10\nsettling_s: 1\n"
                         "output: {frames_hz: 0}\nexcitation:\n"
                         "  - {type: torque_step, link: m2_unit, axis: [0, 1, 0], torque_nm: 2000, time_s: 2}\n");
    const nlohmann::json j = runContributions(dir, c.string(), "mini");
    checkRule(j);
    const nlohmann::json& cmd = partNamed(j, "command");
    for (const char* ch : {"pe_xel", "pe_el", "ctrl_el"}) {
        EXPECT_LT(std::abs(cmd["share"][ch].get<double>()), 1e-9) << ch;
        EXPECT_LT(cmd["own"][ch].get<double>(), 1e-12) << ch;
    }
    // The same dynamic PE as the modal run of the case.
    const auto r = boresight::testing::runCli(
        {"run", c.string(), "--solver", "modal", "--out", (dir.path() / "run").string(), "--quiet"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const nlohmann::json s = nlohmann::json::parse(boresight::testing::readText(dir.path() / "run" / "summary.json"));
    EXPECT_DOUBLE_EQ(j["dynamic_arcsec"]["pe_el"].get<double>(), s["pe_arcsec"]["el"]["dynamic"].get<double>());
}

TEST(Contributions, ReferenceModelWindRunSharesAddUp) {
    boresight::testing::TempDir dir;
    const nlohmann::json j = runContributions(dir, sourcePath("cases/wind-el20-9ms.yaml"), "wind");
    checkRule(j);
    // Wind at a held pose: no command part.
    EXPECT_LT(std::abs(partNamed(j, "command")["share"]["pe_el"].get<double>()), 1e-9);
    for (const auto& p : j["parts"])
        ::testing::Test::RecordProperty(p["name"].get<std::string>(),
                                        p["share"]["pe_xel"].dump() + " " + p["share"]["pe_el"].dump());
}

TEST(Contributions, RefusesScanCasesAndBadOptions) {
    boresight::testing::TempDir dir;
    auto r = boresight::testing::runCli({"contributions", sourcePath("cases/scan-lissajous-daisy-el20.yaml")});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("scan"), std::string::npos) << r.err;
    r = boresight::testing::runCli({"contributions", sourcePath("cases/track-el60.yaml"), "--min-share", "-1"});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("--min-share"), std::string::npos) << r.err;
}
