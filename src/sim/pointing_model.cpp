#include "src/sim/pointing_model.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>

#include "src/linear/mechanics.hpp"
#include "src/sim/scan_case.hpp"
#include "src/sim/telescope.hpp"

namespace boresight::sim {
namespace {

constexpr double kMaxNodeSpacing = 10.0 * M_PI / 180.0;  // rad
constexpr int kMinNodes = 4;                             // > 3 terms: the residual says something

Eigen::RowVector3d basis(double el) { return {1.0, std::cos(el), std::sin(el)}; }

}  // namespace

pointing::SkyOffset PointingModel::at(double elevation) const {
    // Once per control sample (the recorder): one cos and one sin for both.
    const double c = std::cos(elevation), s = std::sin(elevation);
    return {xel[0] + xel[1] * c + xel[2] * s, el[0] + el[1] * c + el[2] * s};
}

std::vector<double> pointingModelNodes(double elMin, double elMax) {
    const int intervals = std::max(kMinNodes - 1, static_cast<int>(std::ceil((elMax - elMin) / kMaxNodeSpacing - 1e-9)));
    std::vector<double> nodes;
    for (int i = 0; i <= intervals; ++i) nodes.push_back(elMin + (elMax - elMin) * i / intervals);
    return nodes;
}

PointingModel calcPointingModel(const TelescopeSystem& tel) {
    const model::BuiltSystem& sys = tel.built();
    const scan::AxisLimits lim = axisLimitsFromModel(tel.spec());
    PointingModel pm;
    pm.azimuth = 0;
    pm.nodeElevation = pointingModelNodes(lim.elMin, lim.elMax);
    const int n = static_cast<int>(pm.nodeElevation.size());
    Eigen::MatrixXd A(n, 3);
    Eigen::MatrixXd b(n, 2);
    for (int i = 0; i < n; ++i) {
        const double el = pm.nodeElevation[i];
        linear::Equilibrium eq = linear::findEquilibrium(sys, {pm.azimuth, el});
        sys.system.realize(eq.state, SimTK::Stage::Velocity);  // a returned copy has no cache
        const pointing::ChiefRay ray = pointing::traceChiefRay(sys, tel.optics(), eq.state);
        const pointing::SkyOffset pe = pointing::pointingError(ray.direction, pm.azimuth, el);
        pm.nodePe.push_back(pe);
        A.row(i) = basis(el);
        b(i, 0) = pe.xel;
        b(i, 1) = pe.el;
    }
    // Least squares by a column-pivoting QR (the basis is well conditioned
    // over any range of tens of degrees; a narrow range is still solved).
    const Eigen::MatrixXd c = A.colPivHouseholderQr().solve(b);
    for (int k = 0; k < 3; ++k) {
        pm.xel[k] = c(k, 0);
        pm.el[k] = c(k, 1);
    }
    for (int i = 0; i < n; ++i) {
        const pointing::SkyOffset fit = pm.at(pm.nodeElevation[i]);
        pm.maxFitResidual = std::max({pm.maxFitResidual, std::abs(fit.xel - pm.nodePe[i].xel),
                                      std::abs(fit.el - pm.nodePe[i].el)});
    }
    return pm;
}

}  // namespace boresight::sim
