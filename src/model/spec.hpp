#pragma once
// The plain model specification: what a model file says, after parsing and
// before any Simbody object exists. parseModelFile() fills it, validateSpec()
// checks it, buildSystem() turns it into a Simbody system.
//
// Frames (monogram notation, see docs/frames.md):
//   G ground/site, L a link frame, P a parent link, C a child link,
//   J a URDF joint frame, B a beam start frame, E a beam end frame,
//   S an optical surface vertex frame. X_AB is the pose of frame B in A.
// Units: SI, angles in radians. 6-vectors of compliance are ordered
// (tx, ty, tz, rx, ry, rz) in the files and in this spec.
#include <SimTKcommon.h>

#include "src/model/section_spec.hpp"
#include "src/model/superelement_spec.hpp"

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace boresight::model {

using Mat66 = SimTK::Mat<6, 6>;

enum class GeometryKind { Box, Cylinder, Sphere, Mesh };

struct GeometrySpec {
    GeometryKind kind = GeometryKind::Box;
    SimTK::Vec3 boxSize{0};          // full edge lengths, m
    double radius = 0;               // cylinder, sphere, m
    double length = 0;               // cylinder along local z, m
    std::string meshUri;             // as written in the file
    std::string meshFile;            // resolved absolute path
    SimTK::Vec3 meshScale{1, 1, 1};
};

struct VisualSpec {
    std::string name;
    SimTK::Transform X_LV;           // visual frame in its link
    GeometrySpec geometry;
    SimTK::Vec4 rgba{0.7, 0.7, 0.72, 1.0};
    bool hasColor = false;
};

struct LinkSpec {
    std::string name;
    double mass = 0;                 // kg (0 if no <inertial>)
    SimTK::Vec3 p_LC{0};             // centre of mass in link frame, m
    SimTK::Mat33 I_C_L{0};           // inertia about the COM, in link axes, kg m^2
    bool hasInertial = false;
    std::vector<VisualSpec> visuals;
    int line = 0;
};

enum class JointType { Fixed, Revolute, Continuous, Prismatic, Floating };
const char* jointTypeName(JointType t);

/// 6-DOF compliance in a joint or closure frame. Order (tx,ty,tz,rx,ry,rz).
struct ComplianceSpec {
    Mat66 stiffness{0};              // N/m, N m/rad (and couplings)
    Mat66 damping{0};                // N s/m, N m s/rad
    int line = 0;
};

enum class EncoderSide { Motor, Load };

/// A driven axis as a two-mass drive: motor inertia, drive compliance, load.
/// All values are referred to the load (axis) side through the gear ratio.
struct DriveSpec {
    std::string axis;                // "az" or "el"
    double motorInertia = 0;         // kg m^2 about the axis, reflected
    double stiffness = 0;            // N m/rad, motor-to-load
    double damping = 0;              // N m s/rad, motor-to-load
    double torqueLimit = 0;          // N m at the load side (0: unlimited)
    double accelerationLimit = 0;    // rad/s^2 of the axis, for trajectories (0: none)
    double jerkLimit = 0;            // rad/s^3 (0: none)
    double gearRatio = 1000;         // rotor turns per axis turn (only shapes how the
                                     // reflected inertia is represented, see builder.hpp)
    EncoderSide encoderSide = EncoderSide::Load;
    int line = 0;
    int encoderLine = 0;
};

struct JointSpec {
    std::string name;
    JointType type = JointType::Fixed;
    std::string parent, child;
    SimTK::Transform X_PJ;           // joint frame in parent link; child frame = J at q=0
    SimTK::Vec3 axis{1, 0, 0};       // unit, in J
    bool hasLimits = false;
    double lower = 0, upper = 0;     // rad or m
    double effort = 0, velocity = 0;
    double damping = 0;              // URDF <dynamics damping>, N m s/rad or N s/m
    std::optional<ComplianceSpec> compliance;
    std::optional<DriveSpec> drive;
    int line = 0;
};

/// Flexible Timoshenko beam of `segments` elements along local x of frame B.
struct BeamSpec {
    std::string name, parent, child;  // child may be empty (free end)
    int segments = 1;
    SimTK::Transform X_PB;           // beam start frame in the parent link
    double length = 0;               // m
    SectionSpec section;
    MaterialSpec material;
    double addedMassPerLength = 0;   // kg/m, non-structural (cladding, cables)
    double dampingRatio = 0;         // stiffness-proportional, at dampingFrequency
    double dampingFrequencyHz = 2.0;
    bool hasChildOrigin = false;
    SimTK::Transform X_EC;           // child link frame in the beam end frame
    bool closesLoop = false;         // derived: the child already has a tree parent
    int line = 0;
};

/// Compliant element closing a loop between two links. Frame F on the parent
/// and frame M on the child coincide at the reference configuration unless
/// child_origin is given.
struct ClosureSpec {
    std::string name, parent, child;
    SimTK::Transform X_PF;
    bool hasChildOrigin = false;
    SimTK::Transform X_CM;
    ComplianceSpec compliance;
    int line = 0;
};

struct OpticalFrameSpec {
    std::string link;
    SimTK::Transform X_LS;           // surface vertex (or point) frame in its link
    int line = 0;
};

/// <surface> of <m1>: the deformed reflector, given by output points of a
/// superelement whose reference link carries M1 (docs/model-format.md,
/// bs:optics; docs/pointing.md, best-fit paraboloid).
struct ReflectorSurfaceSpec {
    bool present = false;
    std::string superelement;
    std::string outputs = "*";       // wildcard pattern over the superelement's output point names
    bool areaWeights = true;         // weighting="area" (aperture cell area) or "equal"
    double taperK = 0.36;            // k of the beam deviation factor (illumination taper)
    int line = 0;
};

/// Two-mirror (Cassegrain / Ritchey-Chretien) optics with optional flat folds.
/// Each mirror's vertex frame has +z along its optical axis, towards the sky
/// for M1 and towards M1 for M2. The receiver frame's origin is the focal
/// point (the reference point of the feed).
struct OpticsSpec {
    bool present = false;
    OpticalFrameSpec m1, m2, receiver;
    std::vector<OpticalFrameSpec> folds;  // in order from M2 towards the receiver
    double m1FocalLength = 0;        // m
    double m1Conic = -1.0;
    double m1Diameter = 0;           // m (drawing, stop size)
    ReflectorSurfaceSpec m1Surface;  // optional: deformed M1 from a superelement
    double m2Conic = 0;              // 0: derive the classical Cassegrain value
    bool m2ConicGiven = false;
    double m2Diameter = 0;
    double spacing = 0;              // M1-M2 vertex distance as declared (0: take from frames)
    int line = 0;
};

/// Aerodynamic coefficients of one link or beam (docs/model-format.md, bs:aero).
enum class AeroKind {
    Dish,    // axisymmetric reflector: cx, cn, cm against the angle between the wind and the axis
    Bluff,   // body-axis coefficients against the horizontal wind direction in the aero frame
    Member,  // slender beam: cross-flow drag on each element
    Drag     // isotropic drag along the relative wind (lattices, compact blocks in any orientation)
};

/// Largest dish panel layout (rings x sectors, bs:aero).
inline constexpr int kMaxDishRings = 32;
inline constexpr int kMaxDishSectors = 128;

struct AeroSpec {
    AeroKind kind = AeroKind::Bluff;
    std::string link;                // Dish/Bluff: the link
    std::string beam;                // Member: the beam
    double area = 0;                 // reference area, m^2 (Dish/Bluff)
    double length = 0;               // reference length for moments, m (Dish/Bluff)
    SimTK::Transform X_LA;           // aero frame in the link: origin = moment reference point
    std::vector<double> angle;       // rad: Dish [0, pi]; Bluff [0, 2 pi]
    // Dish: c[0] = cx (along the axis x_A), c[1] = cn (cross-wind normal), c[2] = cm.
    // Bluff: c[0..5] = cx, cy, cz, cmx, cmy, cmz in the aero frame.
    std::vector<std::vector<double>> c;
    double width = 0, dragCoefficient = 0;  // Member: projected width (m) and cross-flow Cd; Drag: Cd
    // Dish: panel layout (docs/wind-loads.md, "Panels"): `rings` equal-area
    // annuli of the aperture disc, each cut into `sectors` equal sectors.
    // rings = sectors = 1: the whole dish loaded at its reference point.
    int rings = 1, sectors = 1;
    // Dish: load points at the output points of a superelement instead
    // (docs/wind-loads.md, "Panels on a superelement"): its name and the
    // fnmatch pattern of the output names; empty superelement: not used.
    std::string superelement;
    std::string outputs;
    int line = 0;
};

/// <bs:balance link axis>: the link's mass is set when the model is loaded
/// so that everything the axis's joint carries has its mass centre on the
/// axis (docs/model-format.md, bs:balance). Results filled by applyBalances.
struct BalanceSpec {
    std::string link;
    std::string axis;                // a drive axis ("el", "az")
    bool movePosition = true;        // adjust="mass_and_position" (default) or "mass"
    int line = 0;
    double fileMass = 0;             // the link's mass as written, kg
    double mass = 0;                 // balanced mass, kg
    double carriedMass = 0;          // everything the joint carries, balanced, kg
    double residualOffset = 0;       // distance of its mass centre from the axis after balancing, m
    SimTK::Vec3 shift_L{0};          // mass-centre shift applied (adjust="mass_and_position"), link frame, m
};

struct ModelSpec {
    std::string file;                // path as given
    std::string directory;           // absolute directory of the file
    std::string name;                // <robot name>
    std::string rootLink;
    std::vector<LinkSpec> links;
    std::vector<JointSpec> joints;
    std::vector<BeamSpec> beams;
    std::vector<ClosureSpec> closures;
    OpticsSpec optics;
    std::vector<AeroSpec> aero;
    std::vector<SuperelementSpec> superelements;
    std::vector<BalanceSpec> balances;

    const LinkSpec* findLink(const std::string& name) const;
    const JointSpec* findJoint(const std::string& name) const;
    const JointSpec* driveJoint(const std::string& axis) const;
    bool isTelescope() const { return optics.present; }
};

}  // namespace boresight::model
