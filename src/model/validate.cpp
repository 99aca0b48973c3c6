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
#include "src/common/format.hpp"
#include "src/model/parser.hpp"

namespace boresight::model {
namespace {

std::string num(double v) { return formatGeneral(v); }

// Plausible lower bounds (the upper ones are magnitudes checked on the XML
// attributes, xml::checkNumericAttributes); docs/model-format.md.
constexpr double kMinMass = 1e-9;          // kg
constexpr double kMaxMass = 1e9;           // kg
constexpr double kMinLength = 1e-6;        // m, beam length
constexpr double kMinArea = 1e-12;         // m^2
constexpr double kMinSecondMoment = 1e-24; // m^4
constexpr double kMinModulus = 1e3;        // Pa
constexpr std::size_t kMaxBodies = 100000; // links, beam nodes and rotors

std::string at(const std::string& kind, const std::string& name, int line) {
    std::string s = line > 0 ? "line " + std::to_string(line) + ": " : "";
    return s + kind + " '" + name + "'";
}

void checkInertia(const ModelSpec& spec, const LinkSpec& l, InertiaCheck mode) {
    const std::string where = at("link", l.name, l.line);
    if (!(l.mass > 0)) throw InputError(spec.file, where, "mass must be > 0 kg (got " + num(l.mass) + ")");
    if (!(l.mass >= kMinMass && l.mass <= kMaxMass))
        throw InputError(spec.file, where, "mass " + num(l.mass) + " kg is outside the plausible range [" +
                                               num(kMinMass) + ", " + num(kMaxMass) + "] kg");
    for (int i = 0; i < 3; ++i)
        if (!(std::abs(l.p_LC[i]) <= 1e4))
            throw InputError(spec.file, where, "centre of mass at " + num(l.p_LC[i]) +
                                                   " m is outside the plausible range [-1e+04, 1e+04] m");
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

    // Bodies Simbody will get: links, beam nodes, drive rotors.
    std::size_t bodies = spec.links.size();
    for (const auto& b : spec.beams) bodies += static_cast<std::size_t>(std::max(b.segments, 1));
    for (const auto& j : spec.joints) bodies += j.drive ? 1 : 0;
    if (bodies > kMaxBodies)
        throw InputError(spec.file, "", "the model has " + std::to_string(bodies) + " bodies (links, beam nodes, "
                                        "rotors), more than the limit of " + std::to_string(kMaxBodies));

    // Mass of each link's subtree, children before parents (no recursion:
    // a chain may be as long as the body limit).
    std::map<std::string, double> subtreeMass;
    {
        std::map<std::string, std::string> parentOf;
        for (const auto& [p, cs] : children)
            for (const auto& c : cs) parentOf.emplace(c, p);
        std::vector<std::string> order;
        std::set<std::string> seen;
        for (const auto& l : spec.links)
            if (!parentOf.count(l.name) && seen.insert(l.name).second) order.push_back(l.name);
        for (std::size_t i = 0; i < order.size(); ++i)
            for (const auto& c : children[order[i]])
                if (seen.insert(c).second) order.push_back(c);
        for (auto it = order.rbegin(); it != order.rend(); ++it) {
            const LinkSpec* ls = links.count(*it) ? links[*it] : nullptr;
            double& m = subtreeMass[*it];
            m += (ls && ls->hasInertial ? ls->mass : 0.0) + beamMassAt[*it];
            auto up = parentOf.find(*it);
            if (up != parentOf.end()) subtreeMass[up->second] += m;
        }
    }

    for (const auto& l : spec.links) {
        if (l.hasInertial) {
            checkInertia(spec, l, inertiaMode);
        } else if (movable[l.name]) {
            // A massless body on a moving joint needs mass somewhere outboard.
            if (!(subtreeMass[l.name] > 0))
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
            if (!(d.motorInertia >= 1e-9))
                throw InputError(spec.file, dw, "motor_inertia " + num(d.motorInertia) +
                                                    " kg m^2 is below the smallest plausible value 1e-09 kg m^2");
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
        auto atLeast = [&](double v, double lo, const char* what, const char* unit) {
            if (!(v >= lo))
                throw InputError(spec.file, where, std::string(what) + " " + num(v) + " " + unit +
                                                       " is below the smallest plausible value " + num(lo) + " " + unit);
        };
        positive(b.length, "length", "m");
        positive(b.section.area, "section area", "m^2");
        positive(b.section.iy, "section iy", "m^4");
        positive(b.section.iz, "section iz", "m^4");
        positive(b.section.j, "section j", "m^4");
        positive(b.material.young, "material young", "Pa");
        positive(b.material.shear, "material shear", "Pa");
        atLeast(b.length, kMinLength, "length", "m");
        atLeast(b.section.area, kMinArea, "section area", "m^2");
        atLeast(b.section.iy, kMinSecondMoment, "section iy", "m^4");
        atLeast(b.section.iz, kMinSecondMoment, "section iz", "m^4");
        atLeast(b.section.j, kMinSecondMoment, "section j", "m^4");
        atLeast(b.material.young, kMinModulus, "material young", "Pa");
        atLeast(b.material.shear, kMinModulus, "material shear", "Pa");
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
