// The tour's case files: emitted with yaml-cpp, read back by the case parser
// with the values the tour states, and the same text the tour has always
// written (tour outputs must not change).
#include <gtest/gtest.h>

#include <filesystem>

#include "src/campaign/tour.hpp"
#include "src/common/error.hpp"
#include "src/common/units.hpp"
#include "src/common/yaml_util.hpp"
#include "src/sim/case_spec.hpp"
#include "support/test_util.hpp"

namespace fs = std::filesystem;
using namespace boresight;
using boresight::testing::sourcePath;
using boresight::testing::TempDir;

namespace {

constexpr double kAngleTolRad = 1e-15;

campaign::TourOptions tourOptions() {
    campaign::TourOptions o;
    o.modelPath = sourcePath("models/atlast50/atlast50.urdf");
    return o;
}

std::string absolute(const std::string& p) { return fs::absolute(p).lexically_normal().string(); }

TEST(TourCases, WindCaseIsTheDocumentedText) {
    campaign::TourOptions o = tourOptions();
    o.windSpeedMs = 7.3;
    o.windDurationS = 90;
    const std::string control = absolute(campaign::tourControlPath(o));
    // The text the tour wrote before its YAML went through yaml-cpp.
    const std::string expected = "name: wind-el20\nmodel: " + absolute(o.modelPath) + "\ncontrol: " + control +
                                 "\ntype: tracking\npose: {azimuth_deg: 0, elevation_deg: 20}\nduration_s: 90\n"
                                 "settling_s: 20\nseed: 1\nwind:\n  source: synthetic\n  speed_ms: 7.3\n"
                                 "  spectrum: kaimal\n  angle_of_attack_deg: 0\n";
    EXPECT_EQ(campaign::tourWindCaseYaml(o), expected);
    const sim::CaseSpec c = sim::parseCase(YamlNode::loadString(expected, "wind-el20.yaml"), "");
    EXPECT_EQ(c.name, "wind-el20");
    EXPECT_EQ(c.durationS, 90);
    EXPECT_EQ(c.settlingS, 20);
    EXPECT_NEAR(c.elevation, units::degToRad(20), kAngleTolRad);
    ASSERT_TRUE(c.wind);
    EXPECT_EQ(c.wind->getDouble("speed_ms"), 7.3);
}

TEST(TourCases, ScanCasesDifferOnlyInNameAndFeedforward) {
    const campaign::TourOptions o = tourOptions();
    const std::string off = campaign::tourScanCaseYaml(o, false), on = campaign::tourScanCaseYaml(o, true);
    const std::string head = "name: scan-el20\nmodel: " + absolute(o.modelPath) +
                             "\ncontrol: " + absolute(campaign::tourControlPath(o)) +
                             "\ntype: scan\npose: {azimuth_deg: 0, elevation_deg: 20}\nsettling_s: 7\n";
    const std::string scan =
        "scan:\n  pattern: lissajous_daisy\n  amplitude_xel_deg: 5\n  amplitude_el_deg: 10\n  frequency_xel: 2\n"
        "  frequency_el: 1\n  precession_deg: 15\n  repetitions: 12\n  ramp_s: auto\n"
        "  limits: {speed_deg_s: 3, acceleration_deg_s2: 1}\n";
    EXPECT_EQ(off, head + scan + "  feedforward: false\n");
    std::string onHead = head;
    onHead.replace(0, std::string("name: scan-el20").size(), "name: scan-el20-ff");
    EXPECT_EQ(on, onHead + scan + "  feedforward: true\n");
    const sim::CaseSpec c = sim::parseCase(YamlNode::loadString(on, "scan-el20-ff.yaml"), "");
    EXPECT_EQ(c.type, sim::CaseType::Scan);
    ASSERT_TRUE(c.scan);
    EXPECT_TRUE(c.scan->at("feedforward").asBool());
}

TEST(TourCases, AsBuiltScanIsTheFeedforwardScanWithItsController) {
    const campaign::TourOptions o = tourOptions();
    const std::string asBuilt = campaign::tourAsBuiltControlPath(o);
    EXPECT_EQ(absolute(asBuilt), absolute(sourcePath("models/atlast50/control-asbuilt.yaml")));
    std::string expected = campaign::tourScanCaseYaml(o, true);
    expected.replace(0, std::string("name: scan-el20-ff").size(), "name: scan-el20-asbuilt");
    const std::string control = absolute(campaign::tourControlPath(o));
    expected.replace(expected.find(control), control.size(), absolute(asBuilt));
    EXPECT_EQ(campaign::tourAsBuiltScanCaseYaml(o, asBuilt), expected);
    const sim::CaseSpec c =
        sim::parseCase(YamlNode::loadString(campaign::tourAsBuiltScanCaseYaml(o, asBuilt), "asbuilt.yaml"), "");
    EXPECT_EQ(absolute(c.controlPath), absolute(asBuilt));
}

TEST(TourCases, AsBuiltControllerIsFoundBesideTheControllerOrRefused) {
    campaign::TourOptions o = tourOptions();
    o.asBuiltControlPath = "none";
    EXPECT_EQ(campaign::tourAsBuiltControlPath(o), "");
    TempDir tmp;
    const fs::path ctl = tmp.path() / "ctl.yaml";
    fs::copy_file(sourcePath("models/atlast50/control.yaml"), ctl);
    o.asBuiltControlPath.clear();
    o.controlPath = ctl.string();
    EXPECT_EQ(campaign::tourAsBuiltControlPath(o), "") << "no control-asbuilt.yaml beside ctl.yaml: no as-built run";
    o.asBuiltControlPath = (tmp.path() / "missing.yaml").string();
    try {
        campaign::tourAsBuiltControlPath(o);
        FAIL() << "a missing as-built controller file must be refused";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("--asbuilt-control"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("missing.yaml"), std::string::npos) << e.what();
    }
}

TEST(TourCases, PathsThatNeedQuotingReadBackUnchanged) {
    // A model folder named like YAML syntax: string concatenation would have
    // written a case file that does not parse.
    TempDir t;
    const fs::path dir = t.path() / "a: b #c";
    fs::create_directories(dir);
    fs::copy_file(sourcePath("models/atlast50/atlast50.urdf"), dir / "m.urdf");
    fs::copy_file(sourcePath("models/atlast50/control.yaml"), dir / "control.yaml");
    campaign::TourOptions o;
    o.modelPath = (dir / "m.urdf").string();
    const std::string text = campaign::tourWindCaseYaml(o);
    const sim::CaseSpec c = sim::parseCase(YamlNode::loadString(text, "wind.yaml"), "");
    EXPECT_EQ(c.modelPath, absolute(o.modelPath));
    EXPECT_EQ(c.controlPath, absolute((dir / "control.yaml").string()));
}

}  // namespace
