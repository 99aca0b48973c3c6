// Independent check of the margins with GNU Octave's control package.
//
// Octave's margin() works on transfer-function polynomials (tfdata + roots),
// which is numerically hopeless for the 76-state servo model, so the full
// model is checked with Octave's own frequency response (freqresp, SLICOT)
// and a crossing search written in the Octave script; margin() itself is
// checked on a low-order discrete loop exported the same way.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "src/linear/margins.hpp"
#include "src/lti/statespace.hpp"
#include "support/test_util.hpp"

namespace boresight::linear {
namespace {

constexpr double kModelMarginTol = 0.05;      // deg / dB: Octave vs ours on the telescope's exported loop
constexpr double kModelFreqTolHz = 1e-3;
constexpr double kTextbookMarginTol = 1e-4;   // deg / dB: Octave vs ours on a small discrete loop
constexpr double kTextbookFreqTolHz = 1e-6;

bool octaveAvailable() {
    return std::system("octave --no-gui -q --eval 'pkg load control' >/dev/null 2>&1") == 0;
}

std::string runOctave(const std::string& script, const testing::TempDir& dir) {
    const auto path = dir.write("check.m", script);
    const std::string out = (dir / "octave.out").string();
    const std::string cmd = "octave --no-gui -q " + path.string() + " > " + out + " 2>&1";
    const int rc = std::system(cmd.c_str());
    std::ifstream in(out);
    std::stringstream ss;
    ss << in.rdbuf();
    EXPECT_EQ(rc, 0) << ss.str();
    return ss.str();
}

nlohmann::json lastJsonLine(const std::string& text) {
    std::istringstream in(text);
    std::string line, last;
    while (std::getline(in, line))
        if (!line.empty() && line[0] == '{') last = line;
    return nlohmann::json::parse(last);
}

const char* kFrequencySearch = R"(
function [pm, fc, gm, fpc] = margins_from_freqresp(sys)
  T = sys.tsam;
  f = logspace(-2, log10(0.98 * 0.5 / T), 6000);
  H = squeeze(freqresp(sys, 2*pi*f));
  Hf = @(x) squeeze(freqresp(sys, 2*pi*x));
  pm = Inf; fc = NaN; gm = Inf; fpc = NaN;
  for k = 1:numel(f)-1
    a = log(abs(H(k))); b = log(abs(H(k+1)));
    if sign(a) != sign(b)
      x = fzero(@(x) log(abs(Hf(x))), [f(k) f(k+1)]);
      p = 180 + angle(Hf(x)) * 180 / pi;
      if p > 180, p = p - 360; end
      if p < pm, pm = p; fc = x; end
    end
    if sign(imag(H(k))) != sign(imag(H(k+1))) && (real(H(k)) < 0 || real(H(k+1)) < 0)
      x = fzero(@(x) imag(Hf(x)), [f(k) f(k+1)]);
      if real(Hf(x)) < 0
        g = -20 * log10(abs(Hf(x)));
        if abs(g) < abs(gm), gm = g; fpc = x; end
      end
    end
  end
end
)";

TEST(Octave, ServoMarginsAgreeWithOctavesFrequencyResponse) {
    if (!octaveAvailable()) GTEST_SKIP() << "GNU Octave with the control package is not installed (scripts/test.sh "
                                            "installs octave and octave-control): independent margin check skipped";
    testing::TempDir dir;
    const std::string model = testing::sourcePath("models/atlast50-lumped/atlast50-lumped.urdf");
    for (const char* axis : {"az", "el"}) {
        const std::string lin = (dir / (std::string(axis) + ".json")).string();
        testing::CliResult r = testing::runCli(
            {"linearize", model, "--axis", axis, "--elevation", "60", "--loop", "open", "--json", lin});
        ASSERT_EQ(r.exitCode, 0) << r.err;
        const std::string bodeDir = (dir / (std::string("bode_") + axis)).string();
        r = testing::runCli({"bode", model, "--axis", axis, "--elevation", "60", "--out", bodeDir});
        ASSERT_EQ(r.exitCode, 0) << r.err;
        std::ifstream mj(bodeDir + "/margins.json");
        const nlohmann::json ours = nlohmann::json::parse(mj);
        const std::string script = std::string("1;\n") + kFrequencySearch + "\npkg load control;\nj = jsondecode(fileread('" +
                                   lin + "'));\nsys = ss(j.A, j.B, j.C, j.D, j.dt);\n[pm, fc, gm, fpc] = margins_from_freqresp(sys);\n"
                                   "printf('{\"pm\": %.10g, \"fc\": %.10g, \"gm\": %.10g, \"fpc\": %.10g}\\n', pm, fc, gm, fpc);\n";
        const nlohmann::json oct = lastJsonLine(runOctave(script, dir));
        EXPECT_NEAR(oct["pm"].get<double>(), ours["phase_margin_deg"].get<double>(), kModelMarginTol) << axis;
        EXPECT_NEAR(oct["fc"].get<double>(), ours["crossover_hz"].get<double>(), kModelFreqTolHz) << axis;
        EXPECT_NEAR(oct["gm"].get<double>(), ours["gain_margin_db"].get<double>(), kModelMarginTol) << axis;
        EXPECT_NEAR(oct["fpc"].get<double>(), ours["phase_crossover_hz"].get<double>(), kModelFreqTolHz) << axis;
    }
}

TEST(Octave, MarginOfALowOrderDiscreteLoop) {
    if (!octaveAvailable()) GTEST_SKIP() << "GNU Octave with the control package is not installed: skipped";
    // L(s) = 120 / (s (s + 20)) with a zero-order hold at 100 Hz. Octave
    // discretises it itself (c2d) and runs margin(); we discretise with
    // discretizeZoh and run computeMargins. (With a delay, z^-1 L(z), Octave
    // 7.3 / control 3.4's margin() misses the gain crossover and returns
    // PM = 180 deg: its |z| = 1 root filter; the full-model check above uses
    // freqresp instead.)
    lti::StateSpace c;
    c.A = Eigen::MatrixXd::Zero(2, 2);
    c.A << 0, 1, 0, -20;
    c.B = Eigen::MatrixXd::Zero(2, 1);
    c.B(1, 0) = 120;
    c.C = Eigen::MatrixXd::Zero(1, 2);
    c.C(0, 0) = 1;
    c.D = Eigen::MatrixXd::Zero(1, 1);
    testing::TempDir dir;
    for (int delaySamples : {0}) {
        lti::StateSpace d = lti::discretizeZoh(c, 0.01, 0.01 * delaySamples);
        lti::FrequencyResponder fr(d);
        Margins ours = computeMargins([&](double f) { return fr(0, 0, f); }, 0.01, 49.9);
        const std::string script =
            "pkg load control;\nd = c2d(ss([0 1; 0 -20], [0; 120], [1 0], 0), 0.01, 'zoh');\n" +
            std::string(delaySamples ? "d = d * tf(1, [1 0], 0.01);\n" : "") +
            "[gm, pm, wcg, wcp] = margin(d);\n"
            "printf('{\"gm\": %.10g, \"pm\": %.10g, \"fpc\": %.10g, \"fc\": %.10g}\\n', 20*log10(gm), pm, "
            "wcg/(2*pi), wcp/(2*pi));\n";
        const nlohmann::json oct = lastJsonLine(runOctave(script, dir));
        EXPECT_NEAR(oct["pm"].get<double>(), ours.phaseMarginDeg, kTextbookMarginTol) << delaySamples;
        EXPECT_NEAR(oct["fc"].get<double>(), ours.gainCrossoverHz, kTextbookFreqTolHz) << delaySamples;
        EXPECT_NEAR(oct["gm"].get<double>(), ours.gainMarginDb, kTextbookMarginTol) << delaySamples;
        EXPECT_NEAR(oct["fpc"].get<double>(), ours.phaseCrossoverHz, kTextbookFreqTolHz) << delaySamples;
    }
}

}  // namespace
}  // namespace boresight::linear
