#pragma once
// Linear model of the servo loops: the structure linearised about its
// equilibrium at a pose, the drive stages (first-order lag, transport delay)
// and both axis controllers, as a discrete closed loop exactly matching the
// sampled-data simulation (zero-order hold, same sample instants).
//
// Signals (load-side units, rad, rad/s, N m):
//   plant inputs   : az.torque_command, el.torque_command (controller outputs,
//                    before the delay and lag)
//   plant outputs  : az.encoder, az.motor_rate, el.encoder, el.motor_rate,
//                    plus any extra position outputs (e.g. the line of sight)
//   closed loop in : az.command, az.command_rate, az.command_acc, el.command, ...
//                    and, with the loop of one axis opened, <axis>.loop_input:
//                    the signal fed to that controller in place of its encoder;
//                    then any extra (disturbance) plant inputs
//   closed loop out: az.encoder, az.motor_rate, el.encoder, el.motor_rate,
//                    az.torque_command, el.torque_command, extras
#include <string>
#include <vector>

#include "controllers/axis_controller.hpp"
#include "controllers/control_config.hpp"
#include "src/linear/mechanics.hpp"
#include "src/lti/statespace.hpp"

namespace boresight::linear {

/// An extra plant output that is a linear function of the positions p:
/// y = row . p (row has one entry per generalized speed).
struct PositionOutput {
    std::string name;
    Eigen::RowVectorXd row;
};

/// An extra plant input: a disturbance acting as the generalized force vector
/// `force` (one entry per generalized speed) per unit input, not fed back.
/// Use generalizedForceOf() to make one from a torque or force on a body.
struct ForceInput {
    std::string name;
    Eigen::VectorXd force;
    /// Alternatively a torque on a body (body frame, per unit input), turned
    /// into `force` at the equilibrium by buildServoPlant().
    SimTK::MobilizedBodyIndex body;
    SimTK::Vec3 torque_B{0};
};

struct PlantExtras {
    std::vector<PositionOutput> outputs;
    std::vector<ForceInput> inputs;
};

/// Generalized forces (u-space) of a body torque (site frame, N m) at a state.
Eigen::VectorXd generalizedForceOfTorque(const model::BuiltSystem& sys, const SimTK::State& s,
                                         SimTK::MobilizedBodyIndex body, const SimTK::Vec3& torque_G);

/// Generalized forces (u-space) of a force (site frame, N) applied at the
/// station S (body frame, m) of a body plus a moment (site frame, N m), at a
/// state: J^T F with the system Jacobian at that state.
Eigen::VectorXd generalizedForceOfStationLoad(const model::BuiltSystem& sys, const SimTK::State& s,
                                              SimTK::MobilizedBodyIndex body, const SimTK::Vec3& p_BS,
                                              const SimTK::Vec3& force_G, const SimTK::Vec3& moment_G);

/// Everything that does not depend on the controller gains: the equilibrium,
/// the linearised structure, the continuous plant and its discretisation with
/// the drive stages (sample period, lags and delays of the control file).
struct ServoPlant {
    Equilibrium equilibrium;
    MechanicalModel mechanics;
    lti::StateSpace plant;          // continuous
    lti::StateSpace plantDiscrete;  // ZOH at the control sample period, with delays
    double inertiaAz = 0, inertiaEl = 0;  // rigid-axis inertia incl. motor (kg m^2)
    double samplePeriod = 0;
};

struct ServoModel {
    lti::StateSpace closedLoop;     // discrete
    std::string openAxis;      // "" if both loops are closed
    double inertiaAz = 0, inertiaEl = 0;

    int input(const std::string& name) const;
    int output(const std::string& name) const;
};

/// Rigid-axis inertia J (kg m^2, load side, including the reflected motor
/// inertia) of a drive at a state: the kinetic energy of a unit axis rate.
double axisInertia(const model::BuiltSystem& sys, const SimTK::State& s, const model::DriveInfo& d);

/// Continuous plant about an equilibrium (structure + drive lags).
lti::StateSpace plantModel(const model::BuiltSystem& sys, const Equilibrium& eq, const MechanicalModel& mech,
                      const control::ControlConfig& control, const PlantExtras& extra = {});

/// Controllers of both axes as used by the linear model and the simulation.
control::AxisController makeController(const model::BuiltSystem& sys, const control::ControlConfig& control,
                                       const std::string& axis, double inertia);

/// The plant part at a pose (expensive: equilibrium, linearisation, matrix
/// exponential). Depends on the control file only through the sample rate and
/// the drive stages.
ServoPlant buildServoPlant(const model::BuiltSystem& sys, const control::ControlConfig& control,
                           const AxisPose& pose, const PlantExtras& extra = {});

/// Close the loops of a plant with the controllers of `control` (cheap).
/// openAxis "az"/"el" opens that axis's position loop (its encoder feedback
/// comes from <axis>.loop_input); "" keeps both closed. Throws InputError if
/// the plant was built for another sample rate. The drive stages are not
/// compared: `control` must have the drive stages the plant was built with.
ServoModel closeServo(const model::BuiltSystem& sys, const ServoPlant& plant, const control::ControlConfig& control,
                      const std::string& openAxis = "");

/// Close the loops of a discrete plant with the two controllers.
lti::StateSpace closeLoops(const lti::StateSpace& plantDiscrete, const control::AxisController& az,
                      const control::AxisController& el, const std::string& openAxis);

}  // namespace boresight::linear
