#pragma once
// <bs:superelement>: a linear-elastic flexible body in a floating frame,
// reduced by Craig-Bampton (docs/model-format.md, "bs:superelement").
//
// Frames: L the reference link, S the superelement frame (X_LS from
// <origin>; FE node coordinates and matrices are in S), F the reference
// interface frame (origin at the interface node, axes of S). DOF order of
// a node or interface in matrices and files: (tx, ty, tz, rx, ry, rz), in S
// axes; reduced coordinates x = [u_F (6); eta (nm)].
#include <SimTKcommon.h>

#include <Eigen/Dense>

#include "src/model/section_spec.hpp"

#include <memory>
#include <string>
#include <vector>

namespace boresight::model {

struct ReducedSuperelement;

struct SeNodeSpec {
    std::string name;
    SimTK::Vec3 p_S{0};              // m, in S
    int line = 0;
};

/// One two-node Timoshenko beam element of an inline FE mesh. Local x from
/// `from` to `to`, local z towards `up` (projected), y = z x x.
struct SeBeamSpec {
    std::string name, from, to;
    SimTK::Vec3 up{0, 0, 1};
    SectionSpec section;
    MaterialSpec material;
    double addedMassPerLength = 0;   // kg/m
    int line = 0;
};

struct SeOutputSpec {
    std::string name;
    std::string node;                // inline: FE node; external: point name in the file
    int line = 0;
};

struct SuperelementSpec {
    std::string name;
    std::string link;                // reference link (the interface frame F is fixed to it)
    SimTK::Transform X_LS;           // superelement frame in the link
    bool external = false;
    // Inline FE
    std::vector<SeNodeSpec> nodes;
    std::vector<SeBeamSpec> beams;
    std::string interfaceNode;       // inline: the FE node of the reference interface
    int modeCount = 0;               // internal modes kept (0: all below cutoff)
    double cutoffHz = 0;             // 0: no cutoff (modeCount must be given)
    double dampingRatio = 0;         // modal damping of every internal mode (inline; external: file or this)
    bool dampingGiven = false;
    std::vector<SeOutputSpec> outputs;
    // External data
    std::string dataFile;            // as written
    std::string dataPath;            // resolved
    int line = 0;
    int interfaceLine = 0;
    /// Filled when the model is loaded (reduceSuperelements).
    std::shared_ptr<const ReducedSuperelement> reduced;
};

/// Reduced matrices of one superelement, as read from HDF5 or produced by the
/// inline reduction. M and K are (6 + nm) square in x = [u_F; eta]; for a
/// Craig-Bampton model with one interface, K[:, 0:6] = 0 (rigid motion of the
/// interface is rigid motion of the body) and M[0:6, 0:6] is the rigid-body
/// mass matrix about F.
struct ReducedSuperelement {
    std::string source;              // file or "inline" (for messages)
    SimTK::Vec3 p_SF{0};             // reference interface position in S, m
    Eigen::MatrixXd M, K;
    Eigen::VectorXd dampingRatio;    // nm (may be empty: use the element's ratio)
    std::vector<std::string> outputNames;
    std::vector<SimTK::Vec3> outputPositions;  // in S, m
    Eigen::MatrixXd outputT;         // (6 p) x (6 + nm): u_point = T x (point DOF order tx..rz)
    // Diagnostics of the inline reduction
    int feNodes = 0, feDofs = 0;
    double feMass = 0;
    SimTK::Vec3 feCom_S{0};
    Eigen::VectorXd fixedInterfaceHz;  // frequencies of the kept modes
    int nm() const { return static_cast<int>(M.rows()) - 6; }
};

}  // namespace boresight::model
