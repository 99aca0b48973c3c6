// Overrides of a controller file (controllers/control_overrides): set and
// scale the numbers a key path addresses, wildcards and list indices, and
// refusals naming the origin, the override and the file.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "controllers/control_overrides.hpp"
#include "src/common/error.hpp"
#include "support/control_checks.hpp"
#include "support/test_util.hpp"

namespace boresight::control {
namespace {

using boresight::testing::kValidControlFile;

ControlConfig load(const boresight::testing::TempDir& dir, const std::vector<std::string>& overrides) {
    return loadControlConfig(dir.write("ctl.yaml", kValidControlFile).string(), overrides,
                             "case.yaml: control_overrides");
}

/// The InputError message of loading with `overrides` ("" if none).
std::string refusal(const boresight::testing::TempDir& dir, const std::vector<std::string>& overrides) {
    try {
        load(dir, overrides);
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

TEST(ControlOverrides, SetAndScaleTheAddressedNumbers) {
    boresight::testing::TempDir dir;
    const ControlConfig base = load(dir, {});
    const ControlConfig c = load(dir, {"axes.el.position.kp=4", "axes.el.velocity.kp*=0.5",
                                       "axes.el.filters[0].frequency_hz*=2", "axes.el.drive.torque_limit_nm = 2e7"});
    EXPECT_EQ(c.el.positionKp, 4.0);
    EXPECT_EQ(c.el.velocityKp, 0.5 * base.el.velocityKp);
    EXPECT_EQ(c.el.filters.at(0).frequencyHz, 9.0);
    EXPECT_EQ(load(dir, {"axes.el.filters.0.width_hz=3"}).el.filters.at(0).widthHz, 3.0);
    EXPECT_EQ(c.el.torqueLimit.value_or(0), 2e7);
    // The other axis and the other keys as in the file.
    EXPECT_EQ(c.az.positionKp, base.az.positionKp);
    EXPECT_EQ(c.az.velocityKp, base.az.velocityKp);
    EXPECT_EQ(c.el.velocityKi, base.el.velocityKi);
    // In order: the second scaling applies to the value the first one set.
    EXPECT_EQ(load(dir, {"axes.az.position.kp=2", "axes.az.position.kp*=3"}).az.positionKp, 6.0);
}

TEST(ControlOverrides, AWildcardMatchesEveryKey) {
    boresight::testing::TempDir dir;
    const ControlConfig base = load(dir, {});
    const ControlConfig c = load(dir, {"axes.*.velocity.kp*=2"});
    EXPECT_EQ(c.az.velocityKp, 2 * base.az.velocityKp);
    EXPECT_EQ(c.el.velocityKp, 2 * base.el.velocityKp);
    EXPECT_EQ(c.az.positionKp, base.az.positionKp);
}

TEST(ControlOverrides, RefusalsNameTheOriginTheOverrideAndTheFile) {
    boresight::testing::TempDir dir;
    struct Bad {
        std::string override, expect;
    };
    const std::vector<Bad> bad = {
        {"axes.el.position.kq*=2", "matches nothing"},
        {"axes.el.position.kp=fast", "'fast' is not a (finite, decimal) number"},
        {"axes.el.position.kp*=1e999", "is not a (finite, decimal) number"},
        {"axes.el.position.kp", "expected KEYPATH=VALUE"},
        {"axes..kp=1", "empty part"},
        {"axes.el.position=1", "a section or a list"},
        {"axes.el.feedforward.inertia_kgm2*=2", "not a number to scale"},
        {"axes.el.filters.3.frequency_hz=1", "matches nothing"},
    };
    for (const Bad& b : bad) {
        const std::string m = refusal(dir, {b.override});
        EXPECT_NE(m.find(b.expect), std::string::npos) << b.override << ": " << m;
        EXPECT_NE(m.find("case.yaml: control_overrides"), std::string::npos) << m;
        EXPECT_NE(m.find(b.override.substr(0, b.override.find('='))), std::string::npos) << m;
    }
    // A value the controller file refuses: the file's own check, naming the key.
    const std::string range = refusal(dir, {"axes.el.position.kp=-1"});
    EXPECT_NE(range.find("axes.el.position.kp"), std::string::npos) << range;
    EXPECT_NE(range.find("ctl.yaml"), std::string::npos) << range;
}

}  // namespace
}  // namespace boresight::control
