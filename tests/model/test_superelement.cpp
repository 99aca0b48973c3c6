// <bs:superelement>: a steel cantilever reduced by Craig-Bampton, through the
// real Simbody model and the linear analysis, against the same beam as a
// 40-segment <bs:beam> and against Euler-Bernoulli; the external HDF5 path;
// floating-frame properties; bad data.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <sstream>
#include <string>

#include "src/common/error.hpp"
#include "src/linear/mechanics.hpp"
#include "src/linear/modes.hpp"
#include "src/model/builder.hpp"
#include "src/model/craig_bampton.hpp"
#include "src/model/parser.hpp"
#include "src/model/superelement_hdf5.hpp"
#include "support/test_util.hpp"

namespace boresight::model {
namespace {

constexpr double kE = 2.1e11, kRho = 7850;
constexpr double kL = 10.0, kA = 0.01, kIy = 1.0e-4, kIz = 2.0e-4;
constexpr int kElements = 40;
constexpr int kModes = 10;
constexpr double kFrequencyTol = 0.01;    // issue 13: first three frequencies within 1 %
constexpr double kStaticTol = 1e-3;       // issue 13: static tip deflection within 0.1 %
constexpr double kSamePathTol = 1e-9;     // inline vs external data: same numbers
constexpr double kZeroModeHz = 1e-3;      // rigid-body modes of a free-free body
constexpr double kMassTol = 1e-9;         // relative

const char* kSection = R"(<section area="0.01" iy="1e-4" iz="2e-4" j="1.5e-4" shear_y="0" shear_z="0"/>
      <material young="2.1e11" shear="8.1e10" density="7850"/>)";

/// Superelement body of an inline cantilever along x of S (n elements).
std::string inlineMesh(int n, int modes, const std::string& extraNode = "") {
    std::ostringstream ss;
    ss.precision(17);
    ss << "  <interface node=\"n0\"/>\n  <modes count=\"" << modes << "\"/>\n";
    for (int k = 0; k <= n; ++k) ss << "  <node name=\"n" << k << "\" xyz=\"" << kL * k / n << " 0 0\"/>\n";
    for (int k = 0; k < n; ++k)
        ss << "  <beam name=\"e" << k + 1 << "\" from=\"n" << k << "\" to=\"n" << k + 1 << "\">\n      " << kSection
           << "\n  </beam>\n";
    ss << extraNode << "  <output name=\"tip\" node=\"n" << n << "\"/>\n";
    return ss.str();
}

std::string robot(const std::string& body) {
    return "<robot name=\"se\" xmlns:bs=\"https://boresight.dev/urdf\">\n" + body + "</robot>\n";
}

std::string clampedInline(int n = kElements, int modes = kModes) {
    return robot("<link name=\"wall\"/>\n<bs:superelement name=\"arm\" link=\"wall\">\n" + inlineMesh(n, modes) +
                 "</bs:superelement>\n");
}

std::string clampedExternal(const std::string& file) {
    return robot("<link name=\"wall\"/>\n<bs:superelement name=\"arm\" link=\"wall\">\n  <data file=\"" + file +
                 "\"/>\n  <output name=\"tip\"/>\n</bs:superelement>\n");
}

/// The same cantilever free in space: the reference link on a floating joint.
std::string freeInline(const std::string& hubInertial = "") {
    return robot("<link name=\"world\"/>\n<link name=\"hub\">" + hubInertial +
                 "</link>\n<joint name=\"float\" type=\"floating\"><parent link=\"world\"/><child link=\"hub\"/>"
                 "</joint>\n<bs:superelement name=\"arm\" link=\"hub\">\n" +
                 inlineMesh(kElements, kModes) + "</bs:superelement>\n");
}

std::string beamCantilever(int segments) {
    return robot("<link name=\"wall\"/>\n<link name=\"tip\"/>\n<bs:beam name=\"beam\" parent=\"wall\" child=\"tip\" segments=\"" +
                 std::to_string(segments) + "\">\n  <length value=\"10\"/>\n  " + kSection + "\n</bs:beam>\n");
}

BuildOptions noGravity() {
    BuildOptions o;
    o.gravity = false;
    return o;
}

std::vector<double> frequencies(const BuiltSystem& sys) {
    linear::ModalOptions mo;
    mo.gravity = false;
    linear::ModalResult r = linear::computeModes(sys, mo);
    std::vector<double> f;
    for (const auto& m : r.modes) f.push_back(m.frequencyHz);
    return f;
}

std::vector<double> eulerBernoulli() {
    const double mPerL = kRho * kA;
    const double betaL[3] = {1.875104069, 4.694091133, 7.854757438};
    std::vector<double> f;
    for (double I : {kIy, kIz})
        for (double b : betaL) f.push_back(b * b / (2 * SimTK::Pi) * std::sqrt(kE * I / (mPerL * std::pow(kL, 4))));
    std::sort(f.begin(), f.end());
    f.resize(3);
    return f;
}

/// A constant force at an output point of a superelement.
class OutputPointLoad : public SimTK::Force::Custom::Implementation {
public:
    OutputPointLoad(const BuiltSystem& sys, std::string se, int point, SimTK::Vec3 force)
        : sys_(sys), se_(std::move(se)), point_(point), force_(force) {}
    void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                   SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector& mobilityForces) const override {
        applyOutputPointForce(sys_.matter, sys_.superelement(se_), s, point_, force_, bodyForces, mobilityForces);
    }
    SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }

private:
    const BuiltSystem& sys_;
    std::string se_;
    int point_;
    SimTK::Vec3 force_;
};

SimTK::Vec3 superelementTipDeflection(const ModelSpec& spec, const SimTK::Vec3& force) {
    BuildOptions opt = noGravity();
    opt.extensions.push_back([&](BuiltSystem& bs) {
        SimTK::Force::Custom(bs.forces, new OutputPointLoad(bs, "arm", 0, force));
    });
    auto sys = buildSystem(spec, opt);
    linear::Equilibrium eq = linear::findEquilibrium(*sys, {});
    sys->system.realize(eq.state, SimTK::Stage::Position);
    return findOutputPointLocation(sys->matter, sys->superelement("arm"), eq.state, 0) - SimTK::Vec3(kL, 0, 0);
}

SimTK::Vec3 beamTipDeflection(const SimTK::Vec3& force) {
    ModelSpec spec = loadModelSpecFromString(beamCantilever(kElements), "beam40", ".");
    BuildOptions opt = noGravity();
    opt.extensions.push_back([&](BuiltSystem& bs) {
        SimTK::Force::ConstantForce(bs.forces, bs.matter.updMobilizedBody(bs.linkBodies.at("tip")), SimTK::Vec3(0), force);
    });
    auto sys = buildSystem(spec, opt);
    linear::Equilibrium eq = linear::findEquilibrium(*sys, {});
    sys->system.realize(eq.state, SimTK::Stage::Position);
    return sys->linkBody("tip").getBodyOriginLocation(eq.state) - SimTK::Vec3(kL, 0, 0);
}

TEST(Superelement, CantileverFrequenciesMatchBeamAndEulerBernoulli) {
    ModelSpec spec = loadModelSpecFromString(clampedInline(), "se", ".");
    auto sys = buildSystem(spec, noGravity());
    const std::vector<double> fse = frequencies(*sys);
    ModelSpec beamSpec = loadModelSpecFromString(beamCantilever(kElements), "beam40", ".");
    auto beamSys = buildSystem(beamSpec, noGravity());
    const std::vector<double> fbeam = frequencies(*beamSys);
    const std::vector<double> feb = eulerBernoulli();
    ASSERT_EQ(fse.size(), static_cast<std::size_t>(kModes));
    for (int k = 0; k < 3; ++k) {
        EXPECT_NEAR(fse[k] / feb[k], 1.0, kFrequencyTol) << "mode " << k + 1 << " vs Euler-Bernoulli";
        EXPECT_NEAR(fse[k] / fbeam[k], 1.0, kFrequencyTol) << "mode " << k + 1 << " vs 40-segment bs:beam";
        std::cout << "[ measured ] mode " << k + 1 << ": superelement " << fse[k] << " Hz, bs:beam(40) "
                  << fbeam[k] << " Hz, Euler-Bernoulli " << feb[k] << " Hz\n";
    }
}

TEST(Superelement, StaticTipDeflectionMatchesBeamAndEulerBernoulli) {
    ModelSpec spec = loadModelSpecFromString(clampedInline(), "se", ".");
    const double F = 100.0;
    const SimTK::Vec3 dz = superelementTipDeflection(spec, SimTK::Vec3(0, 0, F));
    const SimTK::Vec3 dy = superelementTipDeflection(spec, SimTK::Vec3(0, F, 0));
    const double ebZ = F * kL * kL * kL / (3 * kE * kIy), ebY = F * kL * kL * kL / (3 * kE * kIz);
    EXPECT_NEAR(dz[2] / ebZ, 1.0, kStaticTol);
    EXPECT_NEAR(dy[1] / ebY, 1.0, kStaticTol);
    const SimTK::Vec3 bz = beamTipDeflection(SimTK::Vec3(0, 0, F));
    EXPECT_NEAR(dz[2] / bz[2], 1.0, kStaticTol);
    std::cout << "[ measured ] tip deflection z: superelement " << dz[2] << " m, bs:beam(40) " << bz[2]
              << " m, Euler-Bernoulli " << ebZ << " m; y: " << dy[1] << " vs " << ebY << "\n";
}

TEST(Superelement, ExternalDataGivesTheSameNumbers) {
    testing::TempDir dir;
    ModelSpec spec = loadModelSpecFromString(clampedInline(), "se", ".");
    writeSuperelementHdf5((dir / "arm.h5").string(), *spec.superelements[0].reduced);
    ModelSpec ext = loadModelSpecFromString(clampedExternal("arm.h5"), "ext", dir.path().string());
    ASSERT_TRUE(ext.superelements[0].external);
    auto a = buildSystem(spec, noGravity());
    auto b = buildSystem(ext, noGravity());
    const std::vector<double> fa = frequencies(*a), fb = frequencies(*b);
    ASSERT_EQ(fa.size(), fb.size());
    for (std::size_t k = 0; k < fa.size(); ++k) EXPECT_NEAR(fb[k] / fa[k], 1.0, kSamePathTol) << "mode " << k + 1;
    const SimTK::Vec3 F(0, 0, 100);
    EXPECT_NEAR(superelementTipDeflection(ext, F)[2] / superelementTipDeflection(spec, F)[2], 1.0, kSamePathTol);
}

/// CSV form of a reduced superelement, as an FE code's export would be.
void writeCsv(const testing::TempDir& dir, const ReducedSuperelement& r) {
    auto matrix = [](const Eigen::MatrixXd& m) {
        std::ostringstream ss;
        ss.precision(17);
        for (int i = 0; i < m.rows(); ++i) {
            for (int j = 0; j < m.cols(); ++j) ss << (j ? "," : "") << m(i, j);
            ss << "\n";
        }
        return ss.str();
    };
    dir.write("M.csv", matrix(r.M));
    dir.write("K.csv", matrix(r.K));
    dir.write("T.csv", matrix(r.outputT));
    std::ostringstream fr;
    fr.precision(17);
    fr << "kind,name,x,y,z\n" << "interface,root," << r.p_SF[0] << "," << r.p_SF[1] << "," << r.p_SF[2] << "\n";
    for (std::size_t k = 0; k < r.outputNames.size(); ++k)
        fr << "output," << r.outputNames[k] << "," << r.outputPositions[k][0] << "," << r.outputPositions[k][1]
           << "," << r.outputPositions[k][2] << "\n";
    dir.write("frames.csv", fr.str());
}

TEST(Superelement, CsvConverterScriptGivesTheSameNumbers) {
    testing::TempDir dir;
    ModelSpec spec = loadModelSpecFromString(clampedInline(), "se", ".");
    writeCsv(dir, *spec.superelements[0].reduced);
    const std::string cmd = "/usr/bin/python3 " + testing::sourcePath("scripts/superelement_csv_to_h5.py") +
                            " --mass " + (dir / "M.csv").string() + " --stiffness " + (dir / "K.csv").string() +
                            " --frames " + (dir / "frames.csv").string() + " --outputs " +
                            (dir / "T.csv").string() + " -o " + (dir / "arm.h5").string();
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
    ModelSpec ext = loadModelSpecFromString(clampedExternal("arm.h5"), "ext", dir.path().string());
    auto a = buildSystem(spec, noGravity());
    auto b = buildSystem(ext, noGravity());
    const std::vector<double> fa = frequencies(*a), fb = frequencies(*b);
    ASSERT_EQ(fa.size(), fb.size());
    for (std::size_t k = 0; k < fa.size(); ++k) EXPECT_NEAR(fb[k] / fa[k], 1.0, kSamePathTol) << "mode " << k + 1;
}

TEST(Superelement, FreeFreeHasSixZeroModes) {
    ModelSpec spec = loadModelSpecFromString(freeInline(), "free", ".");
    auto sys = buildSystem(spec, noGravity());
    const std::vector<double> f = frequencies(*sys);
    ASSERT_EQ(f.size(), static_cast<std::size_t>(6 + kModes));
    for (int k = 0; k < 6; ++k) EXPECT_LT(std::abs(f[k]), kZeroModeHz) << "mode " << k + 1;
    EXPECT_GT(f[6], 1.0);
}

TEST(Superelement, MassAndCentreOfMassEqualTheFeModel) {
    ModelSpec spec = loadModelSpecFromString(freeInline(), "free", ".");
    auto sys = buildSystem(spec, noGravity());
    const ReducedSuperelement& r = *spec.superelements[0].reduced;
    const double m = kRho * kA * kL;
    EXPECT_NEAR(r.feMass / m, 1.0, kMassTol);
    EXPECT_NEAR(sys->totalMass() / r.feMass, 1.0, kMassTol);
    SimTK::State s = sys->defaultState();
    sys->system.realize(s, SimTK::Stage::Position);
    // Simbody's system mass holds the token masses of the uncoupled
    // coordinates' ground sliders too (kGroundModeMass each): not the
    // structure's, so they are taken out here as totalMass() leaves them out.
    const SuperelementInfo& se = sys->superelement("arm");
    double groundMass = 0;
    SimTK::Vec3 groundFirst(0);
    int groundModes = 0;
    for (std::size_t j = 0; j < se.modeBodies.size(); ++j) {
        if (se.realisation.modes[j].parent != ModeBody::kGround) continue;
        const SimTK::MobilizedBody& b = sys->matter.getMobilizedBody(se.modeBodies[j]);
        groundMass += b.getBodyMass(s);
        groundFirst += b.getBodyMass(s) * b.findStationLocationInGround(s, b.getBodyMassCenterStation(s));
        ++groundModes;
    }
    EXPECT_EQ(groundModes, kModes - 6) << "a cantilever's modes couple in all six rigid directions";
    EXPECT_LT(groundMass, 1e-5 * m);
    const double systemMass = sys->matter.calcSystemMass(s) - groundMass;
    EXPECT_NEAR(systemMass / m, 1.0, kMassTol);
    const SimTK::Vec3 com = (sys->matter.calcSystemMass(s) * sys->matter.calcSystemMassCenterLocationInGround(s) -
                             groundFirst) / systemMass;
    EXPECT_NEAR(com[0], r.feCom_S[0], kMassTol * kL);
    EXPECT_NEAR(com[0], kL / 2, kMassTol * kL);
    EXPECT_NEAR(com[1], 0, kMassTol * kL);
    EXPECT_NEAR(com[2], 0, kMassTol * kL);
}

/// All generalized forces of the system (gravity off, velocities zero).
Eigen::VectorXd appliedForces(const BuiltSystem& sys, SimTK::State s) {
    sys.system.realize(s, SimTK::Stage::Dynamics);
    const SimTK::Vector& f = sys.system.getMobilityForces(s, SimTK::Stage::Dynamics);
    Eigen::VectorXd out(f.size());
    for (int i = 0; i < f.size(); ++i) out(i) = f[i];
    return out;
}

TEST(Superelement, RigidRotationGivesNoElasticForce) {
    ModelSpec spec = loadModelSpecFromString(freeInline(), "free", ".");
    auto sys = buildSystem(spec, noGravity());
    const SuperelementInfo& se = sys->superelement("arm");
    const SimTK::MobilizedBody& hub = sys->linkBody("hub");
    SimTK::State s = sys->defaultState();
    hub.setQToFitRotation(s, SimTK::Rotation(SimTK::Pi / 2, SimTK::UnitVec3(1, 1, 0)));
    hub.setQToFitTranslation(s, SimTK::Vec3(3, -2, 5));
    EXPECT_EQ(appliedForces(*sys, s).cwiseAbs().maxCoeff(), 0.0);
    // A deformed body: the elastic forces do not depend on its orientation.
    SimTK::State d = sys->defaultState();
    for (std::size_t j = 0; j < se.modeBodies.size(); ++j)
        sys->matter.getMobilizedBody(se.modeBodies[j]).setOneQ(d, 0, 1e-4 * (1.0 + j) / se.realisation.modes[j].scale);
    SimTK::State dr = d;
    hub.setQToFitRotation(dr, SimTK::Rotation(SimTK::Pi / 2, SimTK::UnitVec3(0, 0, 1)));
    const Eigen::VectorXd f0 = appliedForces(*sys, d), f1 = appliedForces(*sys, dr);
    EXPECT_GT(f0.cwiseAbs().maxCoeff(), 0.0);
    EXPECT_LT((f1 - f0).cwiseAbs().maxCoeff(), 1e-12 * f0.cwiseAbs().maxCoeff());
}

/// The cantilever on a hub spinning freely about z (a Pin at the root): the
/// modes couple the beam's bending with the hub rotation through M_r-eta.
std::string hubModel(const std::string& hubInertial, bool superelement) {
    std::string body = "<link name=\"world\"/>\n<link name=\"hub\">" + hubInertial +
                       "</link>\n<joint name=\"spin\" type=\"continuous\"><parent link=\"world\"/><child link=\"hub\"/>"
                       "<axis xyz=\"0 0 1\"/></joint>\n";
    if (superelement)
        body += "<bs:superelement name=\"arm\" link=\"hub\">\n" + inlineMesh(kElements, kModes) + "</bs:superelement>\n";
    else
        body += "<bs:beam name=\"beam\" parent=\"hub\" segments=\"40\">\n  <length value=\"10\"/>\n  " +
                std::string(kSection) + "\n</bs:beam>\n";
    return robot(body);
}

std::string hubInertial(double mass, double izz) {
    std::ostringstream ss;
    ss << "<inertial><mass value=\"" << mass << "\"/><inertia ixx=\"" << izz << "\" iyy=\"" << izz
       << "\" izz=\"" << izz << "\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial>";
    return ss.str();
}

TEST(Superelement, ModesCoupledToAMovingReference) {
    // Hub mass and inertia 50x, 10x, 1x and 0.1x the beam's (m, m L^2 / 3
    // about the root): the coupled bending modes lie between pinned-free and
    // clamped. The chain realisation is exact on any reference, so every hub
    // must agree with the 40-segment bs:beam (whose own discretisation error
    // is -0.06 to -0.5 %) as well as the heavy one. (Before the chain, the
    // mode bodies on the hub needed a hub ten times the beam: the 1x hub was
    // 20 % off on the first coupled bending mode.)
    constexpr double kCoupledTol = 0.01;
    const double m = kRho * kA * kL;
    const double beamIzz = m * kL * kL / 3;
    for (double factor : {50.0, 10.0, 1.0, 0.1}) {
        const double hubMass = factor * m;
        const std::string inertial = hubInertial(hubMass, factor * beamIzz);
        ModelSpec se = loadModelSpecFromString(hubModel(inertial, true), "hub-se", ".");
        ModelSpec beam = loadModelSpecFromString(hubModel(inertial, false), "hub-beam", ".");
        auto a = buildSystem(se, noGravity());
        auto b = buildSystem(beam, noGravity());
        const std::vector<double> fa = frequencies(*a), fb = frequencies(*b);
        std::cout << "[ measured ] hub mass " << hubMass << " kg: participation "
                  << a->superelement("arm").realisation.participation << ", "
                  << a->superelement("arm").realisation.coupledModes << " coupled coordinates\n";
        for (int k = 1; k <= 4; ++k)
            std::cout << "[ measured ]   mode " << k + 1 << ": superelement " << fa[k] << " Hz, bs:beam(40) " << fb[k]
                      << " Hz (" << 100 * (fa[k] / fb[k] - 1) << " %)\n";
        ASSERT_GE(std::min(fa.size(), fb.size()), 5u) << "hub " << factor;
        for (int k = 1; k <= 4; ++k) EXPECT_NEAR(fa[k] / fb[k], 1.0, kCoupledTol) << "hub " << factor << " mode " << k + 1;
    }
}

TEST(Superelement, ReductionIsCachedByContentAndOverridesReachMeshElements) {
    const std::string xml = clampedInline();
    ModelSpec a = loadModelSpecFromString(xml, "se", ".");
    const int n0 = inlineReductionCount();
    ModelSpec b = loadModelSpecFromString(xml, "se", ".");
    EXPECT_EQ(inlineReductionCount(), n0);  // same content: taken from the cache
    ParseOptions po;
    po.overrides.push_back(parseOverride("bs:superelement[arm]/beam[e*]/material@young=8.4e11", "--set"));
    ModelSpec c = loadModelSpecFromString(xml, "se", ".", po);
    EXPECT_EQ(inlineReductionCount(), n0 + 1);
    // Four times Young's modulus doubles the bending frequencies.
    const double f0 = a.superelements[0].reduced->fixedInterfaceHz(0);
    const double f1 = c.superelements[0].reduced->fixedInterfaceHz(0);
    EXPECT_NEAR(f1 / f0, 2.0, 1e-6);
}

/// Message of the InputError thrown while loading `xml` ("" if none).
std::string loadError(const std::string& xml, const std::string& dir = ".") {
    try {
        loadModelSpecFromString(xml, "bad.urdf", dir);
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

TEST(Superelement, BadDataIsAnInputErrorNamingFileElementAndReason) {
    testing::TempDir dir;
    ModelSpec spec = loadModelSpecFromString(clampedInline(8, 4), "se", ".");
    const ReducedSuperelement& good = *spec.superelements[0].reduced;
    struct Case {
        std::string name, reason;
        std::function<void(ReducedSuperelement&)> edit;
    };
    const std::vector<Case> cases = {
        {"nonsym", "K is not symmetric", [](ReducedSuperelement& r) { r.K(7, 8) += 1e3 * r.K.maxCoeff(); }},
        {"indefinite", "M is not positive definite", [](ReducedSuperelement& r) { r.M(7, 7) = -1; }},
        {"size", "size mismatch", [](ReducedSuperelement& r) { r.K.conservativeResize(r.K.rows() - 1, r.K.cols() - 1); }},
        {"nan", "NaN", [](ReducedSuperelement& r) { r.M(6, 6) = std::nan(""); }},
    };
    for (const auto& c : cases) {
        ReducedSuperelement r = good;
        c.edit(r);
        const std::string file = (dir / (c.name + ".h5")).string();
        writeSuperelementHdf5(file, r);
        const std::string msg = loadError(clampedExternal(c.name + ".h5"), dir.path().string());
        EXPECT_NE(msg.find(file), std::string::npos) << c.name << ": " << msg;
        EXPECT_NE(msg.find("superelement name=\"arm\""), std::string::npos) << c.name << ": " << msg;
        EXPECT_NE(msg.find(c.reason), std::string::npos) << c.name << ": " << msg;
    }
    std::string msg = loadError(clampedExternal("missing.h5"), dir.path().string());
    EXPECT_NE(msg.find("missing.h5"), std::string::npos) << msg;
    EXPECT_NE(msg.find("not found"), std::string::npos) << msg;
    msg = loadError(robot("<link name=\"wall\"/>\n<bs:superelement name=\"arm\" link=\"nowhere\">\n" +
                          inlineMesh(4, 2) + "</bs:superelement>\n"));
    EXPECT_NE(msg.find("bad.urdf"), std::string::npos) << msg;
    EXPECT_NE(msg.find("unknown interface link 'nowhere'"), std::string::npos) << msg;
    msg = loadError(robot("<link name=\"wall\"/>\n<bs:superelement name=\"arm\" link=\"wall\">\n" +
                          inlineMesh(4, 2, "  <node name=\"lonely\" xyz=\"1 1 1\"/>\n") + "</bs:superelement>\n"));
    EXPECT_NE(msg.find("bad.urdf"), std::string::npos) << msg;
    EXPECT_NE(msg.find("node 'lonely'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("free node"), std::string::npos) << msg;
    msg = loadError(robot("<link name=\"wall\"/>\n<bs:superelement name=\"arm\" link=\"wall\">\n" +
                          inlineMesh(4, 2, "  <node name=\"odd\" xyz=\"1 nan 1\"/>\n") + "</bs:superelement>\n"));
    EXPECT_NE(msg.find("bad.urdf"), std::string::npos) << msg;
    EXPECT_NE(msg.find("xyz"), std::string::npos) << msg;
}

TEST(Superelement, BadDataExitsWithCode2) {
    testing::TempDir dir;
    const auto file = dir.write("bad.urdf", robot("<link name=\"wall\"/>\n<bs:superelement name=\"arm\" link=\"wall\">\n"
                                                  "  <data file=\"missing.h5\"/>\n</bs:superelement>\n"));
    const testing::CliResult r = testing::runCli({"modes", file.string()});
    EXPECT_EQ(r.exitCode, kExitBadInput) << r.err;
    EXPECT_NE(r.err.find("missing.h5"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("arm"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace boresight::model
