#pragma once
// Best-fit paraboloid (BFP) of a deformed reflector surface and the beam
// deviation factor (docs/pointing.md, "Deformed M1: best-fit paraboloid").
//
// Frame S: the M1 vertex frame, +z along the axis towards the sky; the
// nominal surface is z = (x^2 + y^2) / (4 f). A displacement field u_i at
// surface points p_i is fitted, in weighted least squares on the normal
// components, by a small rigid motion of the paraboloid (translation t,
// rotation theta = (theta_x, theta_y, 0) about the vertex) plus a focal
// length change df. The rotation about the axis is not observable on a
// surface of revolution and is not fitted. Everything is linear in u.
#include <SimTKcommon.h>

#include <Eigen/Dense>

#include <vector>

namespace boresight::pointing {

/// The fitted paraboloid's motion relative to the nominal, in S.
struct ParaboloidMotion {
    SimTK::Vec3 translation{0};     // t, m (t_z: axial, along the axis)
    SimTK::Vec2 tilt{0};            // theta_x, theta_y, rad (rotation about the vertex)
    double focalChange = 0;         // df, m
};

/// Parameter order of the fit: tx, ty, tz, theta_x, theta_y, df.
inline constexpr int kParaboloidParameters = 6;
using ParaboloidParameters = Eigen::Matrix<double, kParaboloidParameters, 1>;

ParaboloidMotion toMotion(const ParaboloidParameters& beta);

/// Weighted least-squares fit on a fixed set of surface points. Built once
/// (the normal matrix is factorised here); each fit is a matrix product.
class ParaboloidFit {
public:
    /// points_S: surface points in S (on the nominal paraboloid, checked by the
    /// caller); weights: positive, any scale. Throws std::invalid_argument if
    /// the six parameters are not determined by the points (fewer than 6, or
    /// all on one ring, ...).
    ParaboloidFit(std::vector<SimTK::Vec3> points_S, std::vector<double> weights, double focalLength);

    int pointCount() const { return static_cast<int>(points_.size()); }
    double focalLength() const { return focal_; }
    const std::vector<SimTK::Vec3>& points() const { return points_; }
    const std::vector<double>& weights() const { return weights_; }
    /// Unit surface normal at point i (towards +z side), in S.
    const SimTK::Vec3& normal(int i) const { return normals_[i]; }

    /// Fitted parameters for displacements u_S (one per point, in S, m).
    ParaboloidParameters fit(const std::vector<SimTK::Vec3>& u_S) const;
    /// The same as a linear map: beta = projector() * e, with e_i = n_i . u_i
    /// the normal displacements (6 x n).
    const Eigen::Matrix<double, kParaboloidParameters, Eigen::Dynamic>& projector() const { return projector_; }
    /// Weighted RMS of the normal residual after the fit, m (surface error, the
    /// quantity of Ruze's efficiency loss).
    double residualRms(const std::vector<SimTK::Vec3>& u_S, const ParaboloidParameters& beta) const;
    /// Normal displacement of the BFP itself at point i for parameters beta (row a_i . beta).
    double modelNormal(int i, const ParaboloidParameters& beta) const;

private:
    std::vector<SimTK::Vec3> points_, normals_;
    std::vector<double> weights_;
    double focal_ = 0;
    Eigen::Matrix<double, Eigen::Dynamic, kParaboloidParameters> design_;      // a_i rows
    Eigen::Matrix<double, kParaboloidParameters, Eigen::Dynamic> projector_;   // (A' W A)^-1 A' W
};

/// Beam deviation factor of a paraboloid of focal length f and diameter D for
/// a lateral feed (or vertex) decentre: (1 + k (D/4f)^2) / (1 + (D/4f)^2)
/// (Lo 1960; Ruze 1965). k depends on the illumination taper (about 0.36).
double beamDeviationFactor(double focalLength, double diameter, double taperK);

/// Area weights of surface points: the aperture-plane (x, y) area of each
/// point's nearest-point cell inside the disc of radius diameter/2, estimated
/// on a regular grid of `grid` x `grid` cells (deterministic). The weights sum
/// to the disc area (to the grid's accuracy); a point whose cell holds no grid
/// cell gets weight 0 (the caller decides whether that is an error).
std::vector<double> apertureAreaWeights(const std::vector<SimTK::Vec3>& points_S, double diameter, int grid = 400);

/// Geometric-equivalent rigid motion of M1 for the chief-ray trace. The chief
/// ray through the vertex turns by 2 theta for a tilt theta about the vertex
/// and by t_perp / f for a lateral vertex shift t_perp (BDF = 1). The beam of
/// a paraboloid turns by (1 + BDF) theta and BDF t_perp / f. The returned
/// motion (rotation theta, translation BDF t_perp - (1 - BDF) f (theta x z) +
/// t_z z) makes the geometric trace give the latter; df does not steer the
/// beam to first order and is not applied.
SimTK::Transform chiefRayEquivalentMotion(const ParaboloidMotion& m, double focalLength, double bdf);

}  // namespace boresight::pointing
