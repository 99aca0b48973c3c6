// Semantic checks of a parsed ModelSpec. Every failure names the file, the
// element (kind, name and line) and the reason.
#include <Eigen/Dense>
#include <cmath>
#include <functional>
#include <iostream>
#include <map>
#include <set>
#include <sstream>

#include "src/common/error.hpp"
#include "src/model/parser.hpp"

namespace boresight::model {
namespace {

std::string num(double v) {
    std::ostringstream ss;
    ss << v;
    return ss.str();
}

std::string at(const std::string& kind, const std::string& name, int line) {
    std::string s = line > 0 ? "line " + std::to_string(line) + ": " : "";
    return s + kind + " '" + name + "'";
}

void checkInertia(const ModelSpec& spec, const LinkSpec& l, InertiaCheck mode) {
    const std::string where = at("link", l.name, l.line);
    if (!(l.mass > 0)) throw InputError(spec.file, where, "mass must be > 0 kg (got " + num(l.mass) + ")");
    const SimTK::Mat33& I = l.I_C_L;
    Eigen::Matrix3d M;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) M(i, j) = I(i, j);
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(M);
    Eigen::Vector3d p = es.eigenvalues();  // ascending
    double scale = std::max(1e-300, p.cwiseAbs().maxCoeff());
    if (!(p(0) > 0))
        throw InputError(spec.file, where,
                         "inertia is not positive definite (principal moments " + num(p(0)) + ", " + num(p(1)) +
                             ", " + num(p(2)) + " kg m^2)");
    if (p(0) + p(1) < p(2) * (1.0 - 1e-9) - 1e-12 * scale) {
        const std::string msg = "inertia violates the triangle inequality: principal moments " + num(p(0)) + " + " +
                                num(p(1)) + " < " + num(p(2)) + " kg m^2, which no physical body has";
        if (mode == InertiaCheck::Strict)
            throw InputError(spec.file, where, msg + " (--allow-nonphysical-inertia accepts it with a warning)");
        std::cerr << "boresight: warning: " << formatLocation(spec.file, where, msg) << "\n";
    }
}

void checkMatrix6(const ModelSpec& spec, const std::string& where, const Mat66& K, const char* what) {
    Eigen::Matrix<double, 6, 6> M;
    for (int i = 0; i < 6; ++i)
        for (int j = 0; j < 6; ++j) M(i, j) = K(i, j);
    double scale = std::max(1e-300, M.cwiseAbs().maxCoeff());
    if ((M - M.transpose()).cwiseAbs().maxCoeff() > 1e-9 * scale)
        throw InputError(spec.file, where, std::string(what) + " matrix is not symmetric");
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>> es(M);
    if (es.eigenvalues()(0) < -1e-9 * scale)
        throw InputError(spec.file, where,
                         std::string(what) + " matrix is not positive semi-definite (eigenvalue " +
                             num(es.eigenvalues()(0)) + "); it would create energy");
}

}  // namespace

void validateSpec(const ModelSpec& spec, InertiaCheck inertiaMode) {
    std::map<std::string, const LinkSpec*> links;
    for (const auto& l : spec.links) links[l.name] = &l;

    // Which links move relative to their parent (and so need mass downstream)?
    std::map<std::string, std::vector<std::string>> children;
    std::map<std::string, bool> movable;
    for (const auto& j : spec.joints) {
        children[j.parent].push_back(j.child);
        movable[j.child] = j.type != JointType::Fixed || j.compliance.has_value();
    }
    std::map<std::string, double> beamMassAt;  // mass a beam lumps on its end links
    for (const auto& b : spec.beams) {
        double m = (b.material.density * b.section.area + b.addedMassPerLength) * b.length;
        beamMassAt[b.parent] += m / (2.0 * b.segments);
        if (!b.child.empty()) {
            beamMassAt[b.child] += m / (2.0 * b.segments);
            if (!b.closesLoop) {
                children[b.parent].push_back(b.child);
                movable[b.child] = true;
            }
        }
    }

    for (const auto& se : spec.superelements) beamMassAt[se.link] += 1.0;  // a superelement carries mass

    for (const auto& l : spec.links) {
        if (l.hasInertial) {
            checkInertia(spec, l, inertiaMode);
        } else if (movable[l.name]) {
            // A massless body on a moving joint needs mass somewhere outboard.
            std::function<double(const std::string&)> subtreeMass = [&](const std::string& n) {
                const LinkSpec* ls = links[n];
                double m = (ls && ls->hasInertial ? ls->mass : 0.0) + beamMassAt[n];
                for (const auto& c : children[n]) m += subtreeMass(c);
                return m;
            };
            if (!(subtreeMass(l.name) > 0))
                throw InputError(spec.file, at("link", l.name, l.line),
                                 "has no <inertial> (no mass) but moves on its joint and carries no massive "
                                 "link; give it an <inertial> with mass > 0");
        }
    }

    for (const auto& j : spec.joints) {
        const std::string where = at("joint", j.name, j.line);
        if (j.hasLimits && j.lower > j.upper)
            throw InputError(spec.file, where, "limit lower " + num(j.lower) + " > upper " + num(j.upper));
        if (j.compliance) {
            checkMatrix6(spec, where + " <bs:compliance>", j.compliance->stiffness, "stiffness");
            checkMatrix6(spec, where + " <bs:compliance>", j.compliance->damping, "damping");
        }
        if (j.drive) {
            const DriveSpec& d = *j.drive;
            const std::string dw = "line " + std::to_string(d.line) + ": <bs:drive joint=\"" + j.name + "\">";
            if (!(d.motorInertia > 0))
                throw InputError(spec.file, dw, "motor_inertia must be > 0 kg m^2 (got " + num(d.motorInertia) + ")");
            if (!(d.stiffness > 0))
                throw InputError(spec.file, dw, "stiffness must be > 0 N m/rad (got " + num(d.stiffness) + ")");
            if (d.damping < 0) throw InputError(spec.file, dw, "damping must be >= 0 (got " + num(d.damping) + ")");
            if (!(d.gearRatio >= 1))
                throw InputError(spec.file, dw, "gear_ratio must be >= 1 (got " + num(d.gearRatio) + ")");
            if (d.torqueLimit < 0)
                throw InputError(spec.file, dw, "torque_limit must be >= 0 (0: unlimited), got " + num(d.torqueLimit));
        }
    }

    for (const auto& b : spec.beams) {
        const std::string where = at("beam", b.name, b.line);
        auto positive = [&](double v, const char* what, const char* unit) {
            if (!(v > 0)) throw InputError(spec.file, where, std::string(what) + " must be > 0 " + unit + " (got " + num(v) + ")");
        };
        positive(b.length, "length", "m");
        positive(b.section.area, "section area", "m^2");
        positive(b.section.iy, "section iy", "m^4");
        positive(b.section.iz, "section iz", "m^4");
        positive(b.section.j, "section j", "m^4");
        positive(b.material.young, "material young", "Pa");
        positive(b.material.shear, "material shear", "Pa");
        if (b.material.density < 0) throw InputError(spec.file, where, "material density must be >= 0 kg/m^3");
        if (b.addedMassPerLength < 0) throw InputError(spec.file, where, "added_mass per_length must be >= 0 kg/m");
        if (!(b.material.density * b.section.area + b.addedMassPerLength > 0))
            throw InputError(spec.file, where, "beam has no mass (density and added_mass are both zero)");
        if (b.section.shearY < 0 || b.section.shearZ < 0)
            throw InputError(spec.file, where, "shear_y and shear_z must be >= 0 (0: shear-rigid)");
        if (b.dampingRatio < 0 || b.dampingRatio >= 1)
            throw InputError(spec.file, where, "damping ratio must be in [0, 1), got " + num(b.dampingRatio));
        if (!(b.dampingFrequencyHz > 0))
            throw InputError(spec.file, where, "damping frequency must be > 0 Hz");
        if (!links.count(b.parent)) throw InputError(spec.file, where, "unknown parent link '" + b.parent + "'");
        if (!b.child.empty() && !links.count(b.child))
            throw InputError(spec.file, where, "unknown child link '" + b.child + "'");
    }

    for (const auto& c : spec.closures) {
        const std::string where = at("closure", c.name, c.line);
        checkMatrix6(spec, where, c.compliance.stiffness, "stiffness");
        checkMatrix6(spec, where, c.compliance.damping, "damping");
    }

    // Names of beam nodes must not collide with links.
    for (const auto& b : spec.beams)
        if (links.count(b.name))
            throw InputError(spec.file, at("beam", b.name, b.line), "has the same name as a link");

    if (spec.optics.present) {
        const OpticsSpec& o = spec.optics;
        const std::string where = "line " + std::to_string(o.line) + ": <bs:optics>";
        if (!(o.m1FocalLength > 0)) throw InputError(spec.file, where, "m1 focal_length must be > 0 m");
        if (!(o.m1Diameter > 0)) throw InputError(spec.file, where, "m1 diameter must be > 0 m");
        if (!(o.m2Diameter > 0)) throw InputError(spec.file, where, "m2 diameter must be > 0 m");
        for (const char* axis : {"az", "el"})
            if (!spec.driveJoint(axis))
                throw InputError(spec.file, where,
                                 std::string("missing drive for the required axis '") + axis +
                                     "': a telescope model (one with <bs:optics>) needs <bs:drive axis=\"" + axis +
                                     "\"> on its " + (std::string(axis) == "az" ? "azimuth" : "elevation") + " joint");
    }
}

}  // namespace boresight::model
