// The per-process model cache of campaign workers: a case reuses the parsed
// model only when the file and the overrides are the same, an edited file is
// read again, and a run with the cache gives the same numbers as without.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "src/common/atomic_file.hpp"
#include "src/sim/run_case.hpp"
#include "support/test_util.hpp"

namespace fs = std::filesystem;
using namespace boresight;

namespace {

sim::CaseSpec caseFor(const boresight::testing::TempDir& dir, const std::string& model, const std::string& extra = "") {
    const fs::path p = dir.write("case.yaml", "name: cached\nmodel: " + model +
                                                  "\npose: {azimuth_deg: 0, elevation_deg: 45}\nduration_s: 0.5\n"
                                                  "settling_s: 0.1\noutput: {frames_hz: 0}\n" + extra);
    return sim::loadCase(p.string());
}

}  // namespace

TEST(ModelCache, ReusesAModelOnlyForTheSameFileAndOverrides) {
    boresight::testing::TempDir dir;
    const fs::path model = dir / "mini.urdf";
    fs::copy_file(boresight::testing::sourcePath("models/mini/mini.urdf"), model);
    fs::copy_file(boresight::testing::sourcePath("models/mini/control.yaml"), dir / "control.yaml");
    sim::ModelCache cache;
    const sim::CaseSpec a = caseFor(dir, model.string());
    auto sha = [&] { return sha256File(model); };
    auto m1 = cache.model(a, sha());
    auto m2 = cache.model(a, sha());
    EXPECT_EQ(m1.get(), m2.get());
    EXPECT_EQ(cache.hits(), 1);

    // Other overrides: another model.
    const sim::CaseSpec b = caseFor(dir, model.string(), "overrides: [\"bs:drive[az]@damping=1e6\"]\n");
    auto m3 = cache.model(b, sha());
    EXPECT_NE(m3.get(), m1.get());
    EXPECT_EQ(cache.misses(), 2);

    // The file replaced by one of the same size and modification time (cp -p,
    // rsync -a): the content decides, so it is read again.
    const auto mtime = fs::last_write_time(model);
    std::string text;
    {
        std::ifstream in(model);
        text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    }
    const std::size_t at = text.find("damping=\"2e5\"");
    ASSERT_NE(at, std::string::npos);
    text.replace(at, 14, "damping=\"3e5\"");
    {
        std::ofstream out(model, std::ios::trunc);
        out << text;
    }
    fs::last_write_time(model, mtime);
    auto m4 = cache.model(a, sha());
    EXPECT_NE(m4.get(), m1.get());
    EXPECT_EQ(cache.misses(), 3);
}

TEST(ModelCache, ARunWithTheCacheEqualsOneWithout) {
    boresight::testing::TempDir dir;
    const sim::CaseSpec c =
        caseFor(dir, boresight::testing::sourcePath("models/atlast50-lumped/atlast50-lumped.urdf"),
                "excitation:\n  - {type: torque_step, link: m2_unit, axis: [0, 0, 1], torque_nm: 2e5, time_s: 0.2}\n");
    sim::ModelCache cache;
    sim::PrepareOptions po;
    po.cache = &cache;
    const sim::CaseRun first = sim::runCase(c, {}, po);
    const sim::CaseRun cached = sim::runCase(c, {}, po);
    const sim::CaseRun plain = sim::runCase(c);
    EXPECT_EQ(cache.hits(), 2);  // the model and the controller file of the second run
    EXPECT_EQ(cache.systemsBuilt(), 1);  // the second run used the first one's built system
    EXPECT_EQ(cached.prepared.telescope.get(), first.prepared.telescope.get());
    for (const sim::CaseRun* r : {&cached, &plain}) {
        ASSERT_TRUE(r->result.ok());
        EXPECT_EQ(r->result.total.xel.dynamic, first.result.total.xel.dynamic);
        EXPECT_EQ(r->result.total.el.dynamic, first.result.total.el.dynamic);
        EXPECT_EQ(r->result.control.el.dynamic, first.result.control.el.dynamic);
    }
    EXPECT_GT(first.result.total.xel.dynamic, 0);
}

TEST(ModelCache, ReusesAControllerFileOnlyForTheSameControlOverrides) {
    // A campaign varies a gain of one controller file by control_overrides:
    // a cache keyed on the file alone would run every case with the first
    // case's gains.
    boresight::testing::TempDir dir;
    const std::string model = boresight::testing::sourcePath("models/mini/mini.urdf");
    const std::string ctl = boresight::testing::sourcePath("models/mini/control.yaml");
    sim::ModelCache cache;
    sim::PrepareOptions po;
    po.cache = &cache;
    po.mode = sim::PrepareMode::Check;
    const sim::PreparedCase plain = sim::prepareCase(caseFor(dir, model), po);
    const sim::PreparedCase scaled =
        sim::prepareCase(caseFor(dir, model, "control_overrides: [\"axes.el.velocity.kp*=2\"]\n"), po);
    const sim::PreparedCase again = sim::prepareCase(caseFor(dir, model), po);
    const control::ControlConfig file = control::loadControlConfig(ctl);
    EXPECT_EQ(plain.control->el.velocityKp, file.el.velocityKp);
    EXPECT_EQ(scaled.control->el.velocityKp, 2 * file.el.velocityKp);
    EXPECT_EQ(scaled.control->az.velocityKp, file.az.velocityKp);
    EXPECT_EQ(again.control->el.velocityKp, file.el.velocityKp);
    // The plain case read the file once: the third preparation reused it.
    EXPECT_EQ(cache.misses(), 3);   // model, controller file, scaled controller file (the model is shared)
}
