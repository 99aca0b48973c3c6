#include "src/model/superelement_force.hpp"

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

void applyOutputPointForce(const SimTK::SimbodyMatterSubsystem& matter, const SuperelementInfo& se,
                           const SimTK::State& s, int k, const SimTK::Vec3& force_G,
                           SimTK::Vector_<SimTK::SpatialVec>& bodyForces, SimTK::Vector& mobilityForces) {
    const SimTK::MobilizedBody& ref = matter.getMobilizedBody(se.reference);
    const SimTK::Transform X_GF = ref.getBodyTransform(s) * se.X_LF;
    ref.applyForceToBodyPoint(s, se.X_LF * se.realisation.outputPositions_F[k], force_G, bodyForces);
    const SimTK::Vec3 f_F = ~X_GF.R() * force_G;
    // Q_j = T_k(:, j) . f_F, mode by mode (no temporary: wind loads call this per output point and step).
    const Eigen::MatrixXd& T = se.realisation.outputShapes;
    for (std::size_t j = 0; j < se.modeBodies.size(); ++j) {
        const int c = static_cast<int>(j);
        const double Qz = T(6 * k, c) * f_F[0] + T(6 * k + 1, c) * f_F[1] + T(6 * k + 2, c) * f_F[2];
        const SimTK::MobilizedBody& mb = matter.getMobilizedBody(se.modeBodies[j]);
        mb.applyOneMobilityForce(s, 0, se.realisation.modes[j].scale * Qz, mobilityForces);
    }
}

void SuperelementForces::calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>&,
                                   SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector& mobilityForces) const {
    for (const SuperelementInfo& se : elements_) {
        const Eigen::VectorXd f = -(se.realisation.K * superelementCoordinates(matter_, se, s) +
                                    se.realisation.D * superelementRates(matter_, se, s));
        for (std::size_t j = 0; j < se.modeBodies.size(); ++j) {
            const int u = matter_.getMobilizedBody(se.modeBodies[j]).getFirstUIndex(s);
            mobilityForces[u] += se.realisation.modes[j].scale * f(static_cast<int>(j));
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
