#pragma once
// ModelSpec -> Simbody MultibodySystem.
//
// Mapping (docs/model-format.md, "How the model becomes a multibody system"):
//   root link                -> Weld to Ground (site frame G)
//   fixed joint              -> Weld; with <bs:compliance> -> Bushing + 6x6 spring
//   floating joint           -> Free; with <bs:compliance> -> Bushing + 6x6 spring
//   revolute/continuous      -> Pin (z aligned with the axis)
//   prismatic                -> Slider (x aligned with the axis)
//   driven joint (bs:drive)  -> Pin (the axis, load side) + a rotor body on its
//                               own Pin on the same parent, coupled to the axis
//                               through the gear ratio by the drive spring
//   bs:beam, N segments      -> N-1 node bodies; each element a Bushing at its
//                               midpoint with the exact Timoshenko stiffness;
//                               the last element closes on the child link (as a
//                               mobilizer, or as a compliant force if the child
//                               already has a tree parent)
//   bs:closure               -> compliant 6x6 force between two frames
//   bs:superelement          -> its rigid mass on the reference link plus one
//                               "mode body" per internal coordinate on a 1-DOF
//                               Screw/Slider mobilizer from the reference link;
//                               modal stiffness/damping by SuperelementForces
// All springs and dampers are evaluated by one Force::Custom (CompliantElements).
#include <Simbody.h>

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "src/model/spec.hpp"
#include "src/model/superelement_force.hpp"

namespace boresight::model {

inline constexpr double kStandardGravity = 9.80665;  // m/s^2

enum class BodyKind { Link, BeamNode, Motor, SuperelementMode };

struct BodyInfo {
    std::string name;       // link name, "beam/nodeK", "joint/motor" or "superelement/modeK"
    BodyKind kind = BodyKind::Link;
    std::string link;       // for links: the link; for nodes: the beam; for modes: the superelement
    SimTK::MobilizedBodyIndex mobod;
    double mass = 0;        // including lumped beam mass, kg
};

/// One driven axis after building. `load` is the axis Pin (its angle is the
/// load-side axis angle). `rotor` is a leaf body on its own Pin on the same
/// parent, turning gearRatio times faster, with inertia motorInertia/N^2: its
/// kinetic energy is exactly that of the reflected inertia, and a rotation of
/// the housing adds only motorInertia/N^2 (not the full reflected inertia) to
/// the housing, as in a real geared drive. The drive spring acts on
/// (q_rotor/N - q_load). Motor angle in load units = q_rotor / N.
struct DriveInfo {
    std::string axis;       // "az" / "el"
    std::string joint;
    SimTK::MobilizedBodyIndex rotor, load;
    DriveSpec spec;
};

/// Where the nodes of a beam are: node k (0 = start, N = end) is the point
/// `station` (in the body frame) of body `body`.
struct BeamNodePoint {
    SimTK::MobilizedBodyIndex body;
    SimTK::Vec3 station{0};
};
struct BeamLayout {
    std::string beam;
    std::vector<BeamNodePoint> nodes;  // segments + 1 points
};

struct BuildOptions {
    bool gravity = true;
    /// Called after the structure is built and before realizeTopology(), to add
    /// force elements and event handlers (controllers, wind).
    std::vector<std::function<void(class BuiltSystem&)>> extensions;
};

class CompliantElements;

/// A built Simbody system for one model. Not copyable or movable (Simbody
/// subsystems refer to their system); create with buildSystem().
class BuiltSystem {
public:
    explicit BuiltSystem(const ModelSpec& spec);
    BuiltSystem(const BuiltSystem&) = delete;
    BuiltSystem& operator=(const BuiltSystem&) = delete;

    const ModelSpec& spec() const { return spec_; }
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter;
    SimTK::GeneralForceSubsystem forces;

    std::vector<BodyInfo> bodies;                       // every body except Ground
    std::map<std::string, SimTK::MobilizedBodyIndex> linkBodies;
    std::vector<DriveInfo> drives;
    std::vector<BeamLayout> beams;
    /// Realised superelements (docs/model-format.md, bs:superelement).
    std::vector<SuperelementInfo> superelements;
    const SuperelementInfo& superelement(const std::string& name) const;
    /// Mobilizers that carry elastic deformation: compliant joints and beam
    /// elements (drive twist is q_rotor/N - q_load). Everything else is
    /// rigid-body motion.
    std::vector<SimTK::MobilizedBodyIndex> elasticMobilizers;
    /// Transform from the reference configuration (all q = 0), per link.
    std::map<std::string, SimTK::Transform> referencePoses;

    const SimTK::MobilizedBody& linkBody(const std::string& link) const;
    const DriveInfo* drive(const std::string& axis) const;
    const DriveInfo& requireDrive(const std::string& axis) const;

    /// Default state after realizeTopology()/realizeModel().
    const SimTK::State& defaultState() const { return defaultState_; }
    double totalMass() const;

    /// Load-side axis angle and rate, motor angle and rate (rad, rad/s).
    double loadAngle(const SimTK::State& s, const DriveInfo& d) const;
    double loadRate(const SimTK::State& s, const DriveInfo& d) const;
    double motorAngle(const SimTK::State& s, const DriveInfo& d) const;
    double motorRate(const SimTK::State& s, const DriveInfo& d) const;
    /// What the encoder of this axis reads (motor or load side per spec).
    double encoderAngle(const SimTK::State& s, const DriveInfo& d) const;

    /// Apply a drive torque (N m, load-side units) to the motor mobility.
    void addDriveTorque(const SimTK::State& s, const DriveInfo& d, double torque,
                        SimTK::Vector& mobilityForces) const;

private:
    friend std::unique_ptr<BuiltSystem> buildSystem(const ModelSpec&, const BuildOptions&);
    ModelSpec spec_;
    SimTK::State defaultState_;
};

/// Build and realize the topology. The system keeps its own copy of the spec.
std::unique_ptr<BuiltSystem> buildSystem(const ModelSpec& spec, const BuildOptions& options = {});

/// The rigid counterpart of a state: every elastic coordinate zero, each
/// drive's rotor set to N times the load-side axis angle, all other (rigid-body)
/// coordinates kept. Realized to Position. Used to separate rigid motion
/// from elastic displacement (rendering with exaggerated deformation).
SimTK::State rigidCounterpart(const BuiltSystem& sys, const SimTK::State& s);

/// Pose in the site frame of every link at the reference configuration (all
/// joint coordinates zero, no deformation).
std::map<std::string, SimTK::Transform> computeReferencePoses(const ModelSpec& spec);

}  // namespace boresight::model
