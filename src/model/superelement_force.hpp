#pragma once
// A realised superelement in a built system: its mode bodies, the elastic
// force element on its modal coordinates, and output-point recovery and
// loads through the Craig-Bampton transformation.
//
// Frames: G site, L reference link body, F reference interface frame (fixed
// in L, X_LF). Modal coordinates zeta_j = scale_j * q_j of the mode bodies'
// 1-DOF mobilizers; all elastic quantities are relative to F, so rigid motion
// of the whole body at any orientation produces no elastic force.
#include <Simbody.h>

#include <utility>

#include <Eigen/Dense>

#include <string>
#include <vector>

#include "src/model/craig_bampton.hpp"

namespace boresight::model {

struct SuperelementInfo {
    std::string name;
    std::string link;                         // reference link
    SimTK::MobilizedBodyIndex reference;
    SimTK::Transform X_LF;                    // reference interface frame in the link body
    std::vector<SimTK::MobilizedBodyIndex> modeBodies;
    SuperelementRealisation realisation;
    ReducedSuperelement reduced;
};

/// Modal coordinates zeta (nm) and their rates.
Eigen::VectorXd superelementCoordinates(const SimTK::SimbodyMatterSubsystem& matter, const SuperelementInfo& se,
                                        const SimTK::State& s);
Eigen::VectorXd superelementRates(const SimTK::SimbodyMatterSubsystem& matter, const SuperelementInfo& se,
                                  const SimTK::State& s);

/// Elastic displacement of output point k in F axes: (tx ty tz rx ry rz), m and rad.
Eigen::Matrix<double, 6, 1> calcOutputDisplacement(const SimTK::SimbodyMatterSubsystem& matter,
                                                   const SuperelementInfo& se, const SimTK::State& s, int k);

/// Location of output point k in G (deformed; linear in the elastic part). Position stage.
SimTK::Vec3 findOutputPointLocation(const SimTK::SimbodyMatterSubsystem& matter, const SuperelementInfo& se,
                                    const SimTK::State& s, int k);

/// Apply a force (in G, N) at output point k: the rigid part on the reference
/// body at the point, the elastic part as generalized forces on the modal
/// coordinates (virtual work of the Craig-Bampton displacement). Allocates
/// nothing.
void applyOutputPointForce(const SimTK::SimbodyMatterSubsystem& matter, const SuperelementInfo& se,
                           const SimTK::State& s, int k, const SimTK::Vec3& force_G,
                           SimTK::Vector_<SimTK::SpatialVec>& bodyForces, SimTK::Vector& mobilityForces);

/// The elastic part of applyOutputPointForce for many points of one
/// superelement (the wind on a dish's output points; the rigid part of each
/// is the force on the reference body at the undeformed point): the
/// generalized forces of force_G (G, N) at output point k added to Qz (nm
/// values, on zeta), at the reference body's orientation in s ...
void addOutputPointModalForces(const SimTK::SimbodyMatterSubsystem& matter, const SuperelementInfo& se,
                               const SimTK::State& s, int k, const SimTK::Vec3& force_G, double* Qz);
/// ... and Qz applied to the mode bodies' mobilities (once per mode).
/// Neither allocates.
void applyModalForces(const SimTK::SimbodyMatterSubsystem& matter, const SuperelementInfo& se, const SimTK::State& s,
                      const double* Qz, SimTK::Vector& mobilityForces);

/// Stiffness and damping of every superelement on its modal coordinates.
/// calcForce does not allocate (it runs on every right-hand side): the modal
/// coordinates, rates and forces go through buffers sized here, from the
/// realisations, which must not change afterwards.
class SuperelementForces : public SimTK::Force::Custom::Implementation {
public:
    SuperelementForces(const SimTK::SimbodyMatterSubsystem& matter, const std::vector<SuperelementInfo>& elements);
    void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                   SimTK::Vector_<SimTK::Vec3>& particleForces, SimTK::Vector& mobilityForces) const override;
    SimTK::Real calcPotentialEnergy(const SimTK::State& s) const override;

private:
    const SimTK::SimbodyMatterSubsystem& matter_;
    const std::vector<SuperelementInfo>& elements_;  // owned by the BuiltSystem
    /// The system-wide (q, u) indices of each of `se`'s mode coordinates (a
    /// 1-DOF mobilizer each), found at the first call.
    const std::vector<std::pair<int, int>>& coordinateIndices(const SimTK::State& s,
                                                              const SuperelementInfo& se) const;
    // Work space of calcForce (one BuiltSystem is driven by one thread at a time).
    mutable Eigen::VectorXd z_, zdot_, f_;
    mutable std::vector<std::vector<std::pair<int, int>>> indices_;
};

}  // namespace boresight::model
