#include "src/pointing/paraboloid_fit.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace boresight::pointing {

using SimTK::Vec3;

ParaboloidMotion toMotion(const ParaboloidParameters& b) {
    ParaboloidMotion m;
    m.translation = Vec3(b(0), b(1), b(2));
    m.tilt = SimTK::Vec2(b(3), b(4));
    m.focalChange = b(5);
    return m;
}

ParaboloidFit::ParaboloidFit(std::vector<Vec3> points_S, std::vector<double> weights, double focalLength)
    : points_(std::move(points_S)), weights_(std::move(weights)), focal_(focalLength) {
    const int n = static_cast<int>(points_.size());
    if (!(focal_ > 0)) throw std::invalid_argument("focal length must be positive");
    if (static_cast<int>(weights_.size()) != n) throw std::invalid_argument("one weight per point is needed");
    if (n < kParaboloidParameters)
        throw std::invalid_argument(std::to_string(n) + " surface points; the fit of 6 parameters needs at least 6");
    design_.resize(n, kParaboloidParameters);
    normals_.resize(n);
    for (int i = 0; i < n; ++i) {
        const Vec3& p = points_[i];
        if (!(weights_[i] >= 0) || !std::isfinite(weights_[i]))
            throw std::invalid_argument("weight of point " + std::to_string(i) + " is not a finite number >= 0");
        Vec3 nrm(-p[0] / (2 * focal_), -p[1] / (2 * focal_), 1.0);
        nrm = nrm / nrm.norm();
        normals_[i] = nrm;
        const Vec3 pxn = SimTK::cross(p, nrm);
        // n . d(beta) with d = t + theta x p + (0, 0, -z/f) df and z on the nominal surface.
        const double z = (p[0] * p[0] + p[1] * p[1]) / (4 * focal_);
        design_.row(i) << nrm[0], nrm[1], nrm[2], pxn[0], pxn[1], -nrm[2] * z / focal_;
    }
    const Eigen::VectorXd w = Eigen::Map<const Eigen::VectorXd>(weights_.data(), n);
    const Eigen::Matrix<double, kParaboloidParameters, Eigen::Dynamic> AtW = design_.transpose() * w.asDiagonal();
    const Eigen::Matrix<double, kParaboloidParameters, kParaboloidParameters> N = AtW * design_;
    // Conditioning on the scaled normal matrix (columns of different units).
    const Eigen::Matrix<double, kParaboloidParameters, 1> d = N.diagonal().cwiseSqrt();
    for (int k = 0; k < kParaboloidParameters; ++k)
        if (!(d(k) > 0)) throw std::invalid_argument("the points do not determine the fit (parameter " +
                                                     std::to_string(k) + " unobservable)");
    const Eigen::Matrix<double, kParaboloidParameters, kParaboloidParameters> Ns =
        d.cwiseInverse().asDiagonal() * N * d.cwiseInverse().asDiagonal();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, kParaboloidParameters, kParaboloidParameters>> eig(Ns);
    const double lmin = eig.eigenvalues().minCoeff(), lmax = eig.eigenvalues().maxCoeff();
    if (!(lmin > 1e-10 * lmax))
        throw std::invalid_argument("the points do not determine the fit (scaled normal matrix condition " +
                                    std::to_string(lmax / std::max(lmin, std::numeric_limits<double>::min())) +
                                    "): they must spread over radius and azimuth");
    projector_ = d.cwiseInverse().asDiagonal() * Ns.ldlt().solve(d.cwiseInverse().asDiagonal() * AtW);
}

ParaboloidParameters ParaboloidFit::fit(const std::vector<Vec3>& u_S) const {
    if (u_S.size() != points_.size()) throw std::invalid_argument("one displacement per point is needed");
    ParaboloidParameters b = ParaboloidParameters::Zero();
    for (std::size_t i = 0; i < points_.size(); ++i) b += projector_.col(static_cast<int>(i)) * (~normals_[i] * u_S[i]);
    return b;
}

double ParaboloidFit::modelNormal(int i, const ParaboloidParameters& beta) const { return design_.row(i).dot(beta); }

double ParaboloidFit::residualRms(const std::vector<Vec3>& u_S, const ParaboloidParameters& beta) const {
    double s = 0, sw = 0;
    for (std::size_t i = 0; i < points_.size(); ++i) {
        const double r = ~normals_[i] * u_S[i] - modelNormal(static_cast<int>(i), beta);
        s += weights_[i] * r * r;
        sw += weights_[i];
    }
    return sw > 0 ? std::sqrt(s / sw) : 0.0;
}

double beamDeviationFactor(double f, double D, double k) {
    const double a = D / (4 * f);
    return (1 + k * a * a) / (1 + a * a);
}

std::vector<double> apertureAreaWeights(const std::vector<Vec3>& p, double D, int grid) {
    std::vector<double> w(p.size(), 0.0);
    if (p.empty() || grid < 1) return w;
    const double R = D / 2, h = D / grid, cell = h * h;
    for (int a = 0; a < grid; ++a) {
        const double x = -R + (a + 0.5) * h;
        for (int b = 0; b < grid; ++b) {
            const double y = -R + (b + 0.5) * h;
            if (x * x + y * y > R * R) continue;
            std::size_t best = 0;
            double bestD = std::numeric_limits<double>::infinity();
            for (std::size_t i = 0; i < p.size(); ++i) {
                const double dx = p[i][0] - x, dy = p[i][1] - y, d2 = dx * dx + dy * dy;
                if (d2 < bestD) {  // strict: ties go to the first point (deterministic)
                    bestD = d2;
                    best = i;
                }
            }
            w[best] += cell;
        }
    }
    return w;
}

SimTK::Transform chiefRayEquivalentMotion(const ParaboloidMotion& m, double f, double bdf) {
    const Vec3 theta(m.tilt[0], m.tilt[1], 0);
    const Vec3 z(0, 0, 1);
    const Vec3 tPerp(m.translation[0], m.translation[1], 0);
    const Vec3 t = bdf * tPerp - (1 - bdf) * f * SimTK::cross(theta, z) + m.translation[2] * z;
    const double angle = theta.norm();
    const SimTK::Rotation R = angle > 0 ? SimTK::Rotation(angle, SimTK::UnitVec3(theta)) : SimTK::Rotation();
    return SimTK::Transform(R, t);
}

}  // namespace boresight::pointing
