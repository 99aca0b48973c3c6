// The modal fast path against the nonlinear multibody model: a two-mass
// spring system, a cantilever beam and a small telescope with drives and
// optics, each driven by loads held per period, integrated by Simbody at a
// tight tolerance and by the discrete modal stepper. Also the statics of a
// truncated model against the nonlinear static equilibrium, and the
// rigid-body axis modes against the axis inertia and the line of sight.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "src/linear/discrete_modal.hpp"
#include "src/linear/modal_plant.hpp"
#include "src/linear/servo_model.hpp"
#include "src/model/builder.hpp"
#include "src/model/parser.hpp"
#include "src/pointing/optics.hpp"

namespace boresight::linear {
namespace {

constexpr double kResponseTolerance = 1e-6;    // relative: modal vs nonlinear time response, nothing truncated
constexpr double kStaticTolerance = 1e-6;      // relative: truncated statics vs the nonlinear equilibrium
// Reference runs: Simbody's 4th-order Runge-Kutta-Merson at a fixed step of
// 0.25 ms (20-40 steps per period, every period ends on a step). Measured
// against the adaptive RK-Merson at accuracy 1e-12 (3-5x slower): the same
// responses to ~1e-9 relative, so what these tests see is the linearisation.
constexpr double kReferenceStep = 2.5e-4;  // s
constexpr double kNoTruncation = std::numeric_limits<double>::infinity();

// Two point-like masses in series along x: ground -k1- a -k2- b. Compliant
// joints (6 dof each) with D = beta K (the same beta: classical damping).
const char* kTwoMass = R"(<robot name="twomass" xmlns:bs="https://boresight.dev/urdf">
  <link name="ground"/>
  <link name="a"><inertial><mass value="2"/><inertia ixx="0.5" iyy="0.5" izz="0.5" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="b"><inertial><mass value="1"/><inertia ixx="0.2" iyy="0.2" izz="0.2" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="ja" type="fixed"><parent link="ground"/><child link="a"/><origin xyz="1 0 0"/></joint>
  <joint name="jb" type="fixed"><parent link="a"/><child link="b"/><origin xyz="1 0 0"/></joint>
  <bs:compliance joint="ja" stiffness="2e4 3e4 3e4 1e4 1e4 1e4" damping_ratio="0.02" damping_frequency="10"/>
  <bs:compliance joint="jb" stiffness="1e4 2e4 2e4 5e3 5e3 5e3" damping_ratio="0.02" damping_frequency="10"/>
</robot>)";
constexpr double kM1 = 2, kM2 = 1, kK1 = 2e4, kK2 = 1e4;

// A 10 m steel cantilever, 5 elements, stiffness-proportional damping.
std::string cantilever(double dampingRatio) {
    return R"(<robot name="cantilever" xmlns:bs="https://boresight.dev/urdf">
  <link name="wall"/>
  <bs:beam name="beam" parent="wall" segments="5">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <length value="10"/>
    <section area="0.01" iy="1e-4" iz="2e-4" j="1.5e-4" shear_y="0.833" shear_z="0.833"/>
    <material young="2.1e11" shear="8.1e10" density="7850"/>
    <damping ratio=")" + std::to_string(dampingRatio) + R"(" frequency="3"/>
  </bs:beam>
</robot>)";
}

// A small telescope: azimuth and elevation drives, mirrors and receiver on
// compliant mounts on the elevation structure (balanced about the elevation
// axis), Cassegrain optics as in tests/pointing.
const char* kTelescope = R"(<robot name="scope" xmlns:bs="https://boresight.dev/urdf">
  <link name="site"/>
  <link name="az_structure"><inertial><mass value="100"/><inertia ixx="10" iyy="10" izz="10" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="el_structure"><inertial><mass value="100"/><inertia ixx="10" iyy="12" izz="14" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="m1"><inertial><mass value="10"/><inertia ixx="2" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="m2"><inertial><mass value="1"/><inertia ixx="0.1" iyy="0.1" izz="0.1" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="rx"><inertial><mass value="3"/><inertia ixx="0.1" iyy="0.1" izz="0.1" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="az" type="continuous"><parent link="site"/><child link="az_structure"/><axis xyz="0 0 1"/></joint>
  <joint name="el" type="revolute"><parent link="az_structure"/><child link="el_structure"/><origin xyz="0 0 5"/><axis xyz="0 -1 0"/>
    <limit lower="0" upper="1.6" effort="0" velocity="0"/></joint>
  <joint name="m1_mount" type="fixed"><parent link="el_structure"/><child link="m1"/></joint>
  <joint name="m2_mount" type="fixed"><parent link="el_structure"/><child link="m2"/><origin xyz="3 0 0"/></joint>
  <joint name="rx_mount" type="fixed"><parent link="el_structure"/><child link="rx"/><origin xyz="-1 0 0"/></joint>
  <bs:compliance joint="m1_mount" stiffness="4e6 4e6 4e6 2e6 2e6 2e6" damping_ratio="0.02" damping_frequency="20"/>
  <bs:compliance joint="m2_mount" stiffness="4e5 4e5 4e5 1e4 1e4 1e4" damping_ratio="0.02" damping_frequency="20"/>
  <bs:compliance joint="rx_mount" stiffness="1e6 1e6 1e6 1e5 1e5 1e5" damping_ratio="0.02" damping_frequency="20"/>
  <bs:drive joint="az" axis="az" motor_inertia="40" stiffness="2e6" damping="636.61977236758"/>
  <bs:drive joint="el" axis="el" motor_inertia="20" stiffness="1e6" damping="318.30988618379"/>
  <bs:optics spacing="3">
    <m1 link="m1" focal_length="4" diameter="4"><origin rpy="0 1.5707963267948966 0"/></m1>
    <m2 link="m2" diameter="0.5"><origin rpy="0 -1.5707963267948966 0"/></m2>
    <receiver link="rx"/>
  </bs:optics>
</robot>)";

/// Loads held over a period, applied to the nonlinear model with the same
/// meaning as the plant inputs (drive torques, dead station loads).
class HeldLoads : public SimTK::Force::Custom::Implementation {
public:
    HeldLoads(const model::BuiltSystem& sys, std::vector<StationLoad> loads) : sys_(sys), loads_(std::move(loads)) {}
    /// u in the plant's input order.
    void set(const Eigen::VectorXd& u) { u_ = u; }
    void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& bodyForces, SimTK::Vector_<SimTK::Vec3>&,
                   SimTK::Vector& mobilityForces) const override {
        if (u_.size() == 0) return;
        int j = 0;
        for (const char* axis : {"az", "el"})
            if (const model::DriveInfo* d = sys_.drive(axis)) sys_.addDriveTorque(s, *d, u_(j++), mobilityForces);
        for (const StationLoad& l : loads_) {
            const SimTK::MobilizedBody& mb = sys_.matter.getMobilizedBody(l.body);
            mb.applyForceToBodyPoint(s, l.p_BS, SimTK::Vec3(u_(j), u_(j + 1), u_(j + 2)), bodyForces);
            mb.applyBodyTorque(s, SimTK::Vec3(u_(j + 3), u_(j + 4), u_(j + 5)), bodyForces);
            j += 6;
        }
    }
    SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }
    bool dependsOnlyOnPositions() const override { return false; }

private:
    const model::BuiltSystem& sys_;
    std::vector<StationLoad> loads_;
    Eigen::VectorXd u_;
};

/// A model built with a HeldLoads element, and its plant.
struct Rig {
    model::ModelSpec spec;
    std::unique_ptr<model::BuiltSystem> sys;
    HeldLoads* held = nullptr;
    PlantRequest request;
    LinearPlant linear;

    Rig(const std::string& xml, bool gravity, const std::function<void(Rig&)>& describe) {
        spec = model::loadModelSpecFromString(xml, "inline", ".");
        model::BuildOptions opt;
        opt.gravity = gravity;
        opt.extensions.push_back([&](model::BuiltSystem& bs) {
            // Loads and outputs refer to bodies, known once the structure is built.
            sysForNames = &bs;
            describe(*this);
            held = new HeldLoads(bs, request.loads);
            SimTK::Force::Custom(bs.forces, held);
        });
        sys = model::buildSystem(spec, opt);
        linear = linearizePlant(*sys, request);
    }
    SimTK::MobilizedBodyIndex body(const std::string& name) const {
        for (const auto& b : sysForNames->bodies)
            if (b.name == name) return b.mobod;
        ADD_FAILURE() << "no body " << name;
        return SimTK::MobilizedBodyIndex(0);
    }
    const model::BuiltSystem* sysForNames = nullptr;
};

/// The plant outputs evaluated on a nonlinear state: perturbations about y0.
Eigen::VectorXd nonlinearOutputs(const Rig& st, const pointing::Optics* optics, const SimTK::State& s) {
    const model::BuiltSystem& sys = *st.sys;
    const SecondOrderPlant& p = st.linear.plant;
    sys.system.realize(s, SimTK::Stage::Velocity);
    Eigen::VectorXd y(p.numOutputs());
    int i = 0;
    for (const char* axis : {"az", "el"})
        if (const model::DriveInfo* d = sys.drive(axis)) {
            y(i++) = sys.encoderAngle(s, *d);
            y(i++) = sys.motorRate(s, *d);
        }
    if (optics) {
        const pointing::SkyOffset pe = pointing::pointingError(pointing::traceChiefRay(sys, *optics, s).direction,
                                                               st.request.pose.azimuth, st.request.pose.elevation);
        y(i++) = pe.xel;
        y(i++) = pe.el;
    }
    for (const StationOutput& o : st.request.stations) {
        const SimTK::MobilizedBody& mb = sys.matter.getMobilizedBody(o.body);
        const SimTK::Vec3 p_GS = mb.findStationLocationInGround(s, o.p_BS);
        for (int k = 0; k < 3; ++k) y(i++) = p_GS[k];
        if (o.withVelocity) {
            const SimTK::Vec3 v_GS = mb.findStationVelocityInGround(s, o.p_BS);
            for (int k = 0; k < 3; ++k) y(i++) = v_GS[k];
        }
    }
    return y - p.y0;
}

/// The plant outputs along a nonlinear run from the equilibrium with
/// `inputs` held per period T (one output vector per period end).
std::vector<Eigen::VectorXd> runNonlinear(Rig& st, double T, const std::vector<Eigen::VectorXd>& inputs) {
    const model::BuiltSystem& sys = *st.sys;
    std::unique_ptr<pointing::Optics> optics;
    if (st.request.lineOfSight && sys.spec().optics.present)
        optics = std::make_unique<pointing::Optics>(pointing::resolveOptics(sys));
    SimTK::RungeKuttaMersonIntegrator integ(sys.system);
    const double periodSteps = std::round(T / kReferenceStep);
    EXPECT_NEAR(periodSteps * kReferenceStep, T, 1e-15) << "a period must be a whole number of steps";
    integ.setFixedStepSize(T / periodSteps);
    integ.setAllowInterpolation(false);  // every period ends on a step
    SimTK::State s = st.linear.equilibrium.state;
    s.setTime(0);
    st.held->set(inputs.front());
    integ.initialize(s);
    std::vector<Eigen::VectorXd> out;
    for (std::size_t k = 0; k < inputs.size(); ++k) {
        if (k > 0) {
            st.held->set(inputs[k]);
            integ.reinitialize(SimTK::Stage::Dynamics, false);  // the held load changed
        }
        const double t1 = (k + 1) * T;
        while (integ.getTime() < t1) integ.stepTo(t1);
        EXPECT_EQ(integ.getTime(), t1);
        out.push_back(nonlinearOutputs(st, optics.get(), integ.getState()));
    }
    return out;
}

/// Worst relative difference per output channel (max |modal - nonlinear| over
/// max |nonlinear|) of the responses to `inputs` (held per period T) from the
/// equilibrium. The nonlinear response is the odd part of the runs with +u
/// and -u, (y(u) - y(-u)) / 2: it removes every even-order term of the
/// geometric nonlinearity, so the first left is cubic in the amplitude.
struct Comparison {
    std::vector<double> relative;  // per output
    std::vector<double> peak;      // max |nonlinear| per output
};

Comparison compareResponses(Rig& st, const ModalPlant& modal, double T, const std::vector<Eigen::VectorXd>& inputs) {
    std::vector<Eigen::VectorXd> negative;
    for (const auto& u : inputs) negative.push_back(-u);
    const std::vector<Eigen::VectorXd> yPlus = runNonlinear(st, T, inputs), yMinus = runNonlinear(st, T, negative);
    ModalStepper stepper(discretizeModal(modal, T));
    const int nOut = modal.numOutputs();
    std::vector<double> maxDiff(nOut, 0.0), peak(nOut, 0.0);
    for (std::size_t k = 0; k < inputs.size(); ++k) {
        const Eigen::VectorXd yNl = 0.5 * (yPlus[k] - yMinus[k]);
        const Eigen::VectorXd& y = stepper.step(inputs[k]);
        for (int i = 0; i < nOut; ++i) {
            maxDiff[i] = std::max(maxDiff[i], std::abs(y(i) - yNl(i)));
            peak[i] = std::max(peak[i], std::abs(yNl(i)));
        }
    }
    Comparison c;
    for (int i = 0; i < nOut; ++i) {
        c.relative.push_back(peak[i] > 0 ? maxDiff[i] / peak[i] : maxDiff[i]);
        c.peak.push_back(peak[i]);
    }
    return c;
}

/// Broadband deterministic input history (per period), scaled per input.
std::vector<Eigen::VectorXd> history(int periods, const Eigen::VectorXd& scale) {
    std::vector<Eigen::VectorXd> h;
    for (int k = 0; k < periods; ++k) {
        Eigen::VectorXd u(scale.size());
        for (int j = 0; j < scale.size(); ++j)
            u(j) = scale(j) * (std::sin(0.23 * k * (j + 1) + 0.7 * j) + 0.6 * std::sin(1.37 * k + j));
        h.push_back(u);
    }
    return h;
}

TEST(ModalPlant, TwoMassSpringMatchesTheNonlinearModel) {
    Rig st(kTwoMass, false, [](Rig& s) {
        s.request.loads.push_back({"b", s.body("b"), SimTK::Vec3(0)});
        s.request.stations.push_back({"a", s.body("a"), SimTK::Vec3(0), true});
        s.request.stations.push_back({"b", s.body("b"), SimTK::Vec3(0), true});
    });
    const SecondOrderPlant& p = st.linear.plant;
    ASSERT_EQ(p.numInputs(), 6);
    const ModalPlant modal = reduceModal(p, {kNoTruncation, true, 1e-3});
    EXPECT_EQ(modal.numModes(), 12);
    // The two axial modes of the chain: det(K - w^2 M) = 0 for the 2x2 system.
    const double a = kM1 * kM2, b = -(kM1 * kK2 + kM2 * (kK1 + kK2)), c = kK1 * kK2;
    for (double w2 : {(-b - std::sqrt(b * b - 4 * a * c)) / (2 * a), (-b + std::sqrt(b * b - 4 * a * c)) / (2 * a)}) {
        const double f = std::sqrt(w2) / (2 * SimTK::Pi);
        double nearest = 1e9;
        for (int k = 0; k < modal.allFrequenciesHz.size(); ++k)
            nearest = std::min(nearest, std::abs(modal.allFrequenciesHz(k) / f - 1));
        EXPECT_LT(nearest, 1e-8) << f << " Hz";
    }
    // Loads on b: force in x and y, a moment about z (couples rotation and y).
    Eigen::VectorXd scale = Eigen::VectorXd::Zero(6);
    scale << 2.0, 1.0, 0.0, 0.0, 0.0, 0.2;  // rotations ~4e-5 rad: cubic terms ~1e-9
    const Comparison cmp = compareResponses(st, modal, 0.01, history(300, scale));
    for (std::size_t i = 0; i < cmp.relative.size(); ++i) {
        if (cmp.peak[i] < 1e-12) continue;  // z: not excited
        EXPECT_LT(cmp.relative[i], kResponseTolerance) << p.outputs[i] << " peak " << cmp.peak[i];
    }
}

TEST(ModalPlant, CantileverMatchesTheNonlinearModel) {
    Rig st(cantilever(0.002), false, [](Rig& s) {
        s.request.loads.push_back({"tip", s.body("beam/node5"), SimTK::Vec3(0)});
        s.request.stations.push_back({"tip", s.body("beam/node5"), SimTK::Vec3(0)});
        s.request.stations.push_back({"mid", s.body("beam/node3"), SimTK::Vec3(0)});
    });
    const ModalPlant modal = reduceModal(st.linear.plant, {kNoTruncation, true, 1e-3});
    EXPECT_LT(modal.maxDampingCoupling, 1e-6) << "stiffness-proportional damping is classical";
    Eigen::VectorXd scale = Eigen::VectorXd::Zero(6);
    scale << 0.0, 60.0, 100.0, 200.0, 0.0, 0.0;  // transverse forces and a torsion moment at the tip
    const Comparison cmp = compareResponses(st, modal, 0.005, history(200, scale));
    for (std::size_t i = 0; i < cmp.relative.size(); ++i) {
        if (st.linear.plant.outputs[i].back() == 'x') continue;  // axial: second order only
        EXPECT_LT(cmp.relative[i], kResponseTolerance) << st.linear.plant.outputs[i] << " peak " << cmp.peak[i];
    }
}

TEST(ModalPlant, StaticCorrectionMakesTheTruncatedStaticsExact) {
    const double F = 100.0;  // N at the tip, z and y: deflections ~1e-3 m, nonlinearity ~1e-8
    auto describe = [](Rig& s) {
        s.request.loads.push_back({"tip", s.body("beam/node5"), SimTK::Vec3(0)});
        s.request.stations.push_back({"tip", s.body("beam/node5"), SimTK::Vec3(0)});
        s.request.stations.push_back({"mid", s.body("beam/node3"), SimTK::Vec3(0)});
    };
    Rig st(cantilever(0.2), false, describe);
    const SecondOrderPlant& p = st.linear.plant;
    // The nonlinear static deflection under the same constant load.
    Eigen::VectorXd u = Eigen::VectorXd::Zero(6);
    u(p.input("tip.fy")) = F;
    u(p.input("tip.fz")) = F;
    st.held->set(u);
    const Equilibrium loaded = findEquilibrium(*st.sys, {});
    const Eigen::VectorXd yExact = nonlinearOutputs(st, nullptr, loaded.state);

    ModalReductionOptions opt;
    opt.cutoffHz = 10.0;  // keeps the first bending mode in y and in z (about 3 and 4 Hz)
    const ModalPlant corrected = reduceModal(p, opt);
    ASSERT_EQ(corrected.numModes(), 2);
    opt.staticCorrection = false;
    const ModalPlant plain = reduceModal(p, opt);
    const double T = 0.005;
    // Step response held until it settles (first mode: zeta 0.2, 4000 periods = 20 s).
    ModalStepper withCorrection(discretizeModal(corrected, T)), without(discretizeModal(plain, T));
    for (int k = 0; k < 4000; ++k) {
        withCorrection.step(u);
        without.step(u);
    }
    for (const char* name : {"tip.y", "tip.z", "mid.y", "mid.z"}) {
        const int i = p.output(name);
        EXPECT_NEAR(withCorrection.getOutputs()(i) / yExact(i), 1.0, kStaticTolerance) << name;
        EXPECT_NEAR(discretizeModal(corrected, T).calcSteadyOutputs(u)(i) / yExact(i), 1.0, kStaticTolerance) << name;
        EXPECT_GT(std::abs(without.getOutputs()(i) / yExact(i) - 1.0), 1e-3) << name << ": truncation alone";
    }
}

struct Telescope {
    static void describe(Rig& s) {
        s.request.pose = {0.3, 0.7};
        s.request.loads.push_back({"m2", s.body("m2"), SimTK::Vec3(0)});
        s.request.stations.push_back({"m2", s.body("m2"), SimTK::Vec3(0)});
    }
};

TEST(ModalPlant, RigidAxisModesCarryTheAxisInertiaAndTurnTheLineOfSight) {
    Rig st(kTelescope, false, Telescope::describe);
    const SecondOrderPlant& p = st.linear.plant;
    const ModalPlant modal = reduceModal(p);
    int rigid = 0;
    for (bool r : modal.rigidBody) rigid += r;
    ASSERT_EQ(rigid, 2) << "azimuth and elevation turn freely with the drives open";
    const double el = st.request.pose.elevation;
    for (const char* axis : {"az", "el"}) {
        const int enc = p.output(std::string(axis) + ".encoder"), tau = p.input(std::string(axis) + ".torque");
        // Acceleration of the encoder per unit torque carried by the rigid modes: 1/J.
        double gain = 0;
        for (int i = 0; i < modal.numModes(); ++i)
            if (modal.rigidBody[i]) gain += modal.Cqm(enc, i) * modal.Bm(i, tau);
        const double J = std::string(axis) == "az" ? st.linear.inertiaAz : st.linear.inertiaEl;
        EXPECT_NEAR(gain * J, 1.0, 1e-8) << axis;
    }
    // A rigid rotation of the whole telescope about an axis moves the line of
    // sight on the sky by the axis angle (times cos EL across elevation for azimuth).
    for (int i = 0; i < modal.numModes(); ++i) {
        if (!modal.rigidBody[i]) continue;
        const double az = modal.Cqm(p.output("az.encoder"), i), elv = modal.Cqm(p.output("el.encoder"), i);
        const double xel = modal.Cqm(p.output("los.xel"), i), los = modal.Cqm(p.output("los.el"), i);
        EXPECT_NEAR(xel, az * std::cos(el), 1e-7 * std::hypot(az, elv));
        EXPECT_NEAR(los, elv, 1e-7 * std::hypot(az, elv));
    }
    // The command sensitivity undoes a rigid rotation: pe = y_los + J_cmd (cmd - pose).
    EXPECT_NEAR(p.losCommandJacobian(0, 0), -std::cos(el), 1e-8);
    EXPECT_NEAR(p.losCommandJacobian(1, 1), -1.0, 1e-8);
}

TEST(ModalPlant, TelescopeWithDrivesAndOpticsMatchesTheNonlinearModel) {
    Rig st(kTelescope, true, Telescope::describe);
    const SecondOrderPlant& p = st.linear.plant;
    ASSERT_EQ(p.inputs.size(), 8u);
    const ModalPlant modal = reduceModal(p, {kNoTruncation, true, 1e-3});
    Eigen::VectorXd scale = Eigen::VectorXd::Zero(8);
    scale << 0.05, 0.05, 1.0, 1.0, 1.0, 0.1, 0.1, 0.1;  // N m on the drives; N, N m on M2
    const Comparison cmp = compareResponses(st, modal, 0.005, history(200, scale));
    for (std::size_t i = 0; i < cmp.relative.size(); ++i)
        EXPECT_LT(cmp.relative[i], kResponseTolerance) << p.outputs[i] << " peak " << cmp.peak[i];
}

}  // namespace
}  // namespace boresight::linear
