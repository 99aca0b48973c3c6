// `boresight modes` says how each superelement is realised: a cantilever on a
// hub of 50x and of 1x its mass, both exact with the chain realisation
// (docs/model-format.md, "How a superelement becomes bodies").
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <sstream>

#include "support/test_util.hpp"

namespace boresight {
namespace {

/// A 10 m steel cantilever (10 elements, 6 modes) on a hub spinning about z
/// with `factor` times the beam's mass (785 kg) and inertia about the root.
std::string hubModel(double factor, bool tipOutput = false) {
    const double m = 785.0, izz = m * 100.0 / 3;
    std::ostringstream ss;
    ss << "<robot name=\"hub\" xmlns:bs=\"https://boresight.dev/urdf\">\n<link name=\"world\"/>\n"
       << "<link name=\"hub\"><inertial><mass value=\"" << factor * m << "\"/><inertia ixx=\"" << factor * izz
       << "\" iyy=\"" << factor * izz << "\" izz=\"" << factor * izz << "\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/>"
       << "</inertial></link>\n<joint name=\"spin\" type=\"continuous\"><parent link=\"world\"/><child "
          "link=\"hub\"/><axis xyz=\"0 0 1\"/></joint>\n<bs:superelement name=\"arm\" link=\"hub\">\n"
          "  <interface node=\"n0\"/>\n  <modes count=\"6\"/>\n";
    for (int k = 0; k <= 10; ++k) ss << "  <node name=\"n" << k << "\" xyz=\"" << k << " 0 0\"/>\n";
    for (int k = 0; k < 10; ++k)
        ss << "  <beam name=\"e" << k + 1 << "\" from=\"n" << k << "\" to=\"n" << k + 1 << "\">"
           << "<section area=\"0.01\" iy=\"1e-4\" iz=\"2e-4\" j=\"1.5e-4\"/>"
           << "<material young=\"2.1e11\" shear=\"8.1e10\" density=\"7850\"/></beam>\n";
    if (tipOutput) ss << "  <output name=\"tip\" node=\"n10\"/>\n";
    ss << "</bs:superelement>\n</robot>\n";
    return ss.str();
}

TEST(ModesCommand, SaysWhetherEachSuperelementIsRealisedExactly) {
    testing::TempDir dir;
    for (double factor : {50.0, 1.0}) {
        const auto file = dir.write("hub.urdf", hubModel(factor));
        const testing::CliResult r = testing::runCli({"modes", file.string(), "--no-gravity", "--json", "-"});
        ASSERT_EQ(r.exitCode, 0) << r.err;
        const nlohmann::json j = nlohmann::json::parse(r.out);
        ASSERT_EQ(j["superelements"].size(), 1u);
        const nlohmann::json& se = j["superelements"][0];
        EXPECT_EQ(se["name"], "arm");
        EXPECT_EQ(se["link"], "hub");
        EXPECT_EQ(se["internal_modes"], 6);
        EXPECT_NEAR(se["mass_kg"].get<double>(), 785.0, 1e-6);
        // The chain realisation is exact on any hub (docs/model-format.md).
        EXPECT_EQ(se["coupling_scale"].get<double>(), 1.0);
        EXPECT_NE(r.err.find("Superelement arm on hub: 6 internal modes"), std::string::npos) << r.err;
        // Rank 5: bending in y and z couples to two rigid directions each, the
        // torsion mode to one, and no axial mode is among the first six.
        EXPECT_NE(r.err.find("realised exactly: 5 coordinates coupled to the rigid motion (a chain from hub), 1 "
                             "uncoupled"),
                  std::string::npos)
            << r.err;
        EXPECT_EQ(se["coupled_modes"], 5);
    }
}

// A mode whose energy is mostly elastic is described by its superelement's
// output points, not by the chain bodies that carry its coordinates (their
// motion is not the structure's): on a hub of 50x the beam's mass the
// cantilever's bending modes are "arm elastic: largest at tip" (the part of a
// superelement's mode bodies is its name).
TEST(ModesCommand, DescribesElasticModesByTheirOutputPoints) {
    testing::TempDir dir;
    const auto file = dir.write("hub.urdf", hubModel(50.0, true));
    const testing::CliResult r = testing::runCli({"modes", file.string(), "--no-gravity"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("arm elastic: largest at tip, along y (site)"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("arm elastic: largest at tip, along z (site)"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace boresight
