#include "src/model/superelement_force.hpp"

#include <algorithm>
#include <stdexcept>

namespace boresight::model {

Eigen::VectorXd superelementCoordinates(const SimTK::SimbodyMatterSubsystem& matter, const SuperelementInfo& se,
                                        const SimTK::State& s) {
    const int nm = static_cast<int>(se.modeBodies.size());
    Eigen::VectorXd z(nm);
    for (int j = 0; j < nm; ++j)
        z(j) = se.realisation.modes[j].scale * matter.getMobilizedBody(se.modeBodies[j]).getOneQ(s, 0);
    return z;
}

Eigen::VectorXd superelementRates(const SimTK::SimbodyMatterSubsystem& matter, const SuperelementInfo& se,
                                  const SimTK::State& s) {
    const int nm = static_cast<int>(se.modeBodies.size());
    Eigen::VectorXd z(nm);
    for (int j = 0; j < nm; ++j)
        z(j) = se.realisation.modes[j].scale * matter.getMobilizedBody(se.modeBodies[j]).getOneU(s, 0);
    return z;
}

Eigen::Matrix<double, 6, 1> calcOutputDisplacement(const SimTK::SimbodyMatterSubsystem& matter,
                                                   const SuperelementInfo& se, const SimTK::State& s, int k) {
    return se.realisation.outputShapes.middleRows(6 * k, 6) * superelementCoordinates(matter, se, s);
}

SimTK::Vec3 findOutputPointLocation(const SimTK::SimbodyMatterSubsystem& matter, const SuperelementInfo& se,
                                    const SimTK::State& s, int k) {
    const Eigen::Matrix<double, 6, 1> u = calcOutputDisplacement(matter, se, s, k);
    const SimTK::Vec3 p_F = se.realisation.outputPositions_F[k] + SimTK::Vec3(u(0), u(1), u(2));
    const SimTK::Transform X_GF = matter.getMobilizedBody(se.reference).getBodyTransform(s) * se.X_LF;
    return X_GF * p_F;
}

namespace {

/// Q_j = T_k(:, j) . f_F: the virtual work of output point k's Craig-Bampton
/// displacement per zeta_j under the force f_F (F axes).
double outputPointModalForce(const SuperelementInfo& se, int k, int j, const SimTK::Vec3& f_F) {
    const Eigen::MatrixXd& T = se.realisation.outputShapes;
    return T(6 * k, j) * f_F[0] + T(6 * k + 1, j) * f_F[1] + T(6 * k + 2, j) * f_F[2];
}

SimTK::Rotation findRotationGF(const SimTK::SimbodyMatterSubsystem& matter, const SuperelementInfo& se,
                               const SimTK::State& s) {
    return matter.getMobilizedBody(se.reference).getBodyRotation(s) * se.X_LF.R();
}

}  // namespace

void applyOutputPointForce(const SimTK::SimbodyMatterSubsystem& matter, const SuperelementInfo& se,
                           const SimTK::State& s, int k, const SimTK::Vec3& force_G,
                           SimTK::Vector_<SimTK::SpatialVec>& bodyForces, SimTK::Vector& mobilityForces) {
    matter.getMobilizedBody(se.reference)
        .applyForceToBodyPoint(s, se.X_LF * se.realisation.outputPositions_F[k], force_G, bodyForces);
    const SimTK::Vec3 f_F = ~findRotationGF(matter, se, s) * force_G;
    for (std::size_t j = 0; j < se.modeBodies.size(); ++j)
        matter.getMobilizedBody(se.modeBodies[j])
            .applyOneMobilityForce(s, 0, se.realisation.modes[j].scale * outputPointModalForce(se, k, static_cast<int>(j), f_F),
                                   mobilityForces);
}

void addOutputPointModalForces(const SimTK::SimbodyMatterSubsystem& matter, const SuperelementInfo& se,
                               const SimTK::State& s, int k, const SimTK::Vec3& force_G, double* Qz) {
    const SimTK::Vec3 f_F = ~findRotationGF(matter, se, s) * force_G;
    for (std::size_t j = 0; j < se.modeBodies.size(); ++j) Qz[j] += outputPointModalForce(se, k, static_cast<int>(j), f_F);
}

void applyModalForces(const SimTK::SimbodyMatterSubsystem& matter, const SuperelementInfo& se, const SimTK::State& s,
                      const double* Qz, SimTK::Vector& mobilityForces) {
    for (std::size_t j = 0; j < se.modeBodies.size(); ++j)
        matter.getMobilizedBody(se.modeBodies[j])
            .applyOneMobilityForce(s, 0, se.realisation.modes[j].scale * Qz[j], mobilityForces);
}

SuperelementForces::SuperelementForces(const SimTK::SimbodyMatterSubsystem& matter,
                                       const std::vector<SuperelementInfo>& elements)
    : matter_(matter), elements_(elements) {
    Eigen::Index n = 0;
    for (const SuperelementInfo& se : elements_) n = std::max<Eigen::Index>(n, se.realisation.K.rows());
    z_.resize(n);
    zdot_.resize(n);
    f_.resize(n);
}

const std::vector<std::pair<int, int>>& SuperelementForces::coordinateIndices(const SimTK::State& s,
                                                               const SuperelementInfo& se) const {
    const std::size_t e = static_cast<std::size_t>(&se - elements_.data());
    if (indices_.size() != elements_.size()) indices_.assign(elements_.size(), {});
    std::vector<std::pair<int, int>>& ix = indices_[e];
    if (ix.size() != se.modeBodies.size()) {
        // Once (the first call after the Model stage; no allocation afterwards).
        ix.resize(se.modeBodies.size());
        for (std::size_t j = 0; j < se.modeBodies.size(); ++j) {
            const SimTK::MobilizedBody& mb = matter_.getMobilizedBody(se.modeBodies[j]);
            if (mb.getNumQ(s) != 1 || mb.getNumU(s) != 1)
                throw std::logic_error("superelement '" + se.name + "': a mode body is not on a 1-DOF mobilizer");
            ix[j] = {mb.getFirstQIndex(s), mb.getFirstUIndex(s)};
        }
    }
    return ix;
}

void SuperelementForces::calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>&,
                                   SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector& mobilityForces) const {
    for (const SuperelementInfo& se : elements_) {
        const Eigen::Index nm = static_cast<Eigen::Index>(se.modeBodies.size());
        auto z = z_.head(nm), zdot = zdot_.head(nm), f = f_.head(nm);
        const SimTK::Vector& q = s.getQ();
        const SimTK::Vector& u = s.getU();
        const std::vector<std::pair<int, int>>& ix = coordinateIndices(s, se);
        for (Eigen::Index j = 0; j < nm; ++j) {
            const std::size_t jj = static_cast<std::size_t>(j);
            const double scale = se.realisation.modes[jj].scale;
            z(j) = scale * q[ix[jj].first];
            zdot(j) = scale * u[ix[jj].second];
        }
        f.noalias() = se.realisation.K * z;
        f.noalias() += se.realisation.D * zdot;
        for (Eigen::Index j = 0; j < nm; ++j) {
            const std::size_t jj = static_cast<std::size_t>(j);
            mobilityForces[ix[jj].second] -= se.realisation.modes[jj].scale * f(j);
        }
    }
}

SimTK::Real SuperelementForces::calcPotentialEnergy(const SimTK::State& s) const {
    double e = 0;
    for (const SuperelementInfo& se : elements_) {
        const Eigen::VectorXd z = superelementCoordinates(matter_, se, s);
        e += 0.5 * z.dot(se.realisation.K * z);
    }
    return e;
}

}  // namespace boresight::model
