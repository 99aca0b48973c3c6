// The wind channels of a run (docs/case-format.md, "timeseries.h5"): the wind
// at the reference point and the aerodynamic force and moment of every loaded
// body, the same layout for both solvers, against the field and the force
// element evaluated on their own.
#include <gtest/gtest.h>

#include <H5Cpp.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "src/common/error.hpp"
#include "src/sim/prepare.hpp"
#include "src/sim/run_case.hpp"
#include "src/sim/run_directory.hpp"
#include "src/sim/run_recorder.hpp"
#include "support/test_util.hpp"

namespace boresight {
namespace {

using testing::sourcePath;

constexpr double kSolverAgreement = 0.02;   // mean loads of the modal against the nonlinear run, relative

sim::CaseSpec windCase(testing::TempDir& dir, const std::string& extra) {
    const auto p = dir.write("wind.yaml", "name: wind-out\nmodel: " + sourcePath("models/atlast50-lumped/atlast50-lumped.urdf") +
                                              "\npose: {azimuth_deg: 0, elevation_deg: 20}\nduration_s: 12\n"
                                              "settling_s: 4\nseed: 3\noutput: {frames_hz: 0, rate_hz: 20}\n" + extra +
                                              "wind: {source: synthetic, speed_ms: 9, angle_of_attack_deg: 30}\n");
    return sim::loadCase(p.string());
}

/// Every dataset of an HDF5 file by its path, as the bytes of its data.
void collectDatasets(const H5::Group& g, const std::string& prefix, std::map<std::string, std::vector<char>>& out) {
    for (hsize_t i = 0; i < g.getNumObjs(); ++i) {
        const std::string name = g.getObjnameByIdx(i);
        const std::string path = prefix + "/" + name;
        const H5O_type_t type = g.childObjType(name);
        if (type == H5O_TYPE_GROUP) {
            collectDatasets(g.openGroup(name), path, out);
        } else if (type == H5O_TYPE_DATASET) {
            const H5::DataSet ds = g.openDataSet(name);
            std::vector<char> bytes(ds.getInMemDataSize());
            if (!bytes.empty()) ds.read(bytes.data(), ds.getDataType());
            out[path] = std::move(bytes);
        }
    }
}

std::map<std::string, std::vector<char>> readDatasets(const std::filesystem::path& file) {
    std::map<std::string, std::vector<char>> out;
    H5::H5File f(file.string(), H5F_ACC_RDONLY);
    collectDatasets(f.openGroup("/"), "", out);
    return out;
}

double mean(const std::vector<double>& x, std::size_t from) {
    double s = 0;
    for (std::size_t i = from; i < x.size(); ++i) s += x[i];
    return s / double(x.size() - from);
}

TEST(WindOutputs, RecordTheWindAtTheReferencePointAndTheLoadsPerBody) {
    testing::TempDir dir;
    const sim::CaseSpec c = windCase(dir, "");
    const sim::PreparedCase p = sim::prepareCase(c);
    const sim::CaseRun nl = sim::runCase(c);
    ASSERT_TRUE(nl.result.ok()) << nl.result.error;
    const sim::Recording& rec = nl.result.recording;
    // 19 signals, the wind, 6 per loaded body of the reference model.
    const std::vector<std::string> bodies = {"bus", "m2_unit", "leg_1", "leg_2", "leg_3", "leg_4", "az_structure",
                                             "el_structure", "counterweight", "nasmyth_cabin_a", "nasmyth_cabin_b"};
    ASSERT_EQ(rec.names.size(), 19u + 3u + 6u * bodies.size());
    for (const std::string& b : bodies)
        for (const char* comp : {"fx", "fy", "fz", "mx", "my", "mz"})
            EXPECT_NO_THROW(rec.channel("aero_" + b + "_" + comp)) << b << comp;
    // The wind channels: the field at the reference point (the M1 vertex with every joint at zero).
    const SimTK::Vec3 ref = sim::windReferencePointOf(p.telescope->built());
    EXPECT_GT(ref[2], 20.0);
    const auto& t = rec.channel("t");
    ASSERT_EQ(t.size(), 241u);   // 12 s at 20 Hz
    for (std::size_t k = 0; k < t.size(); k += 37) {
        const SimTK::Vec3 w = p.wind->field->velocity(ref, t[k]);
        EXPECT_DOUBLE_EQ(rec.channel("wind_speed")[k], std::hypot(w[0], w[1]));
        EXPECT_DOUBLE_EQ(rec.channel("wind_from_az")[k], std::atan2(-w[1], -w[0]));
        EXPECT_DOUBLE_EQ(rec.channel("wind_w")[k], w[2]);
    }
    // The mean wind comes from azimuth 0 + 30 deg.
    EXPECT_NEAR(mean(rec.channel("wind_from_az"), 80), M_PI / 6, 0.1);
    // The modal run: same channels, its frozen loads of the wind at rest.
    const sim::CaseRun mo = sim::runCase(windCase(dir, "solver: modal\n"));
    ASSERT_TRUE(mo.result.ok()) << mo.result.error;
    ASSERT_EQ(mo.result.recording.names, rec.names);
    for (const char* name : {"aero_bus_fx", "aero_bus_fz", "aero_bus_my", "aero_az_structure_fx", "aero_leg_1_fy"}) {
        const double a = mean(rec.channel(name), 80), b = mean(mo.result.recording.channel(name), 80);
        EXPECT_NEAR(b / a, 1.0, kSolverAgreement) << name << ": nonlinear " << a << ", modal " << b;
    }
    EXPECT_EQ(rec.channel("wind_speed"), mo.result.recording.channel("wind_speed"));
    // Written and read back with the other signals.
    sim::writeRunDirectory((dir.path() / "run").string(), c, nl.result, nl.provenance);
    const sim::RunDirectory rd = sim::readRunDirectory((dir.path() / "run").string());
    EXPECT_EQ(rd.channels.size(), rec.names.size());
    EXPECT_EQ(rd.readChannel("aero_bus_mz"), rec.channel("aero_bus_mz"));
    const auto units = std::find_if(rd.channels.begin(), rd.channels.end(),
                                    [](const sim::ChannelInfo& ci) { return ci.name == "aero_bus_my"; });
    ASSERT_NE(units, rd.channels.end());
    EXPECT_EQ(units->unit, "N m");
}

// output.aero_channels: false drops the aero_<body>_* datasets and changes
// nothing else: every other dataset of timeseries.h5 is the same to the bit,
// for both solvers.
TEST(WindOutputs, AeroChannelsFalseDropsTheLoadsAndKeepsEveryOtherDatasetBitForBit) {
    testing::TempDir dir;
    const std::string model = sourcePath("models/atlast50-lumped/atlast50-lumped.urdf");
    auto caseWith = [&](const std::string& name, const std::string& output, const std::string& solver) {
        const auto p = dir.write(name + ".yaml",
                                 "name: " + name + "\nmodel: " + model +
                                     "\npose: {azimuth_deg: 0, elevation_deg: 20}\nduration_s: 6\nsettling_s: 2\n"
                                     "seed: 3\nsolver: " + solver + "\noutput: {frames_hz: 5, rate_hz: 50" + output +
                                     "}\nwind: {source: synthetic, speed_ms: 9, angle_of_attack_deg: 30}\n");
        return sim::loadCase(p.string());
    };
    for (const std::string solver : {"nonlinear", "modal"}) {
        std::map<std::string, std::map<std::string, std::vector<char>>> files;
        for (const std::string& variant : {std::string("on"), std::string("off")}) {
            const sim::CaseSpec c =
                caseWith(solver + "-" + variant, variant == "off" ? ", aero_channels: false" : "", solver);
            EXPECT_EQ(c.output.aeroChannels, variant == "on");
            const sim::CaseRun run = sim::runCase(c);
            ASSERT_TRUE(run.result.ok()) << run.result.error;
            const auto out = dir.path() / (solver + "-" + variant);
            sim::writeRunDirectory(out.string(), c, run.result, run.provenance);
            files[variant] = readDatasets(out / "timeseries.h5");
        }
        const auto &on = files["on"], &off = files["off"];
        std::size_t aero = 0;
        for (const auto& [path, bytes] : on) {
            const bool isAero = path.rfind("/timeseries/aero_", 0) == 0;
            const auto it = off.find(path);
            if (isAero) {
                ++aero;
                EXPECT_EQ(it, off.end()) << solver << ": " << path << " is still written";
                continue;
            }
            ASSERT_NE(it, off.end()) << solver << ": " << path << " is missing without the aero channels";
            EXPECT_FALSE(bytes.empty()) << path;
            EXPECT_TRUE(it->second == bytes) << solver << ": " << path << " differs";
        }
        EXPECT_EQ(aero, 6u * 11u) << solver;          // 6 per loaded body of the reference model
        EXPECT_EQ(off.size() + aero, on.size()) << solver;
        for (const char* kept : {"/timeseries/wind_speed", "/timeseries/wind_from_az", "/timeseries/wind_w",
                                 "/timeseries/pe_el", "/frames/q"})
            EXPECT_EQ(off.count(kept), 1u) << solver << ": " << kept;
    }
    // Not a bool: refused naming the key.
    try {
        caseWith("bad", ", aero_channels: 3", "nonlinear");
        ADD_FAILURE() << "aero_channels: 3 accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("aero_channels"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace boresight
