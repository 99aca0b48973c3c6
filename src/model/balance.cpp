#include "src/model/balance.hpp"

#include <cmath>
#include <iostream>
#include <map>
#include <set>
#include <vector>

#include "src/common/error.hpp"
#include "src/common/format.hpp"
#include "src/model/builder.hpp"
#include "src/model/craig_bampton.hpp"

namespace boresight::model {

using SimTK::Transform;
using SimTK::Vec3;

namespace {

/// Links carried by a joint: its child and everything below it in the tree
/// (joints and tree beams).
std::set<std::string> carriedLinks(const ModelSpec& spec, const JointSpec& j) {
    std::map<std::string, std::vector<std::string>> children;
    for (const auto& jj : spec.joints) children[jj.parent].push_back(jj.child);
    for (const auto& b : spec.beams)
        if (!b.child.empty() && !b.closesLoop) children[b.parent].push_back(b.child);
    std::set<std::string> out;
    std::vector<std::string> stack{j.child};
    while (!stack.empty()) {
        const std::string l = stack.back();
        stack.pop_back();
        if (!out.insert(l).second) continue;
        for (const auto& c : children[l]) stack.push_back(c);
    }
    return out;
}

}  // namespace

void applyBalances(ModelSpec& spec) {
    if (spec.balances.empty()) return;
    const std::map<std::string, Transform> X_G = computeReferencePoses(spec);
    for (BalanceSpec& bal : spec.balances) {
        const std::string where = "line " + std::to_string(bal.line) + ": <bs:balance link=\"" + bal.link + "\">";
        const JointSpec* j = spec.driveJoint(bal.axis);
        if (!j) throw InputError(spec.file, where, "no drive for axis '" + bal.axis + "'");
        const std::set<std::string> carried = carriedLinks(spec, *j);
        if (!carried.count(bal.link))
            throw InputError(spec.file, where,
                             "link '" + bal.link + "' is not carried by joint '" + j->name + "' (axis " + bal.axis +
                                 "): a counterweight must turn with the axis it balances");
        LinkSpec* cw = nullptr;
        for (auto& l : spec.links)
            if (l.name == bal.link) cw = &l;
        if (!cw || !cw->hasInertial || !(cw->mass > 0))
            throw InputError(spec.file, where,
                             "link '" + bal.link + "' needs an <inertial> with a positive mass (it sets the shape "
                             "of the counterweight: the inertia is scaled with the balanced mass)");
        // Joint frame J at the reference configuration; the axis in G.
        const Transform X_GJ = X_G.at(j->parent) * j->X_PJ;
        const Vec3 p_axis = X_GJ.p();
        const Vec3 a = (X_GJ.R() * j->axis).normalize();
        auto perp = [&](const Vec3& p_G) {
            const Vec3 r = p_G - p_axis;
            return r - (~r * a) * a;
        };
        // First moment (perpendicular to the axis) of everything else carried.
        Vec3 S(0);
        double rest = 0;
        for (const auto& l : spec.links) {
            if (!carried.count(l.name) || l.name == bal.link || !(l.mass > 0)) continue;
            S += l.mass * perp(X_G.at(l.name) * l.p_LC);
            rest += l.mass;
        }
        for (const auto& b : spec.beams) {
            if (!carried.count(b.parent)) continue;
            const double m = (b.material.density * b.section.area + b.addedMassPerLength) * b.length;
            S += m * perp(X_G.at(b.parent) * (b.X_PB * Vec3(0.5 * b.length, 0, 0)));
            rest += m;
        }
        for (const auto& se : spec.superelements) {
            if (!carried.count(se.link) || !se.reduced) continue;
            double m = 0;
            Vec3 c_S(0);
            calcRigidMass(*se.reduced, m, c_S);
            S += m * perp(X_G.at(se.link) * (se.X_LS * c_S));
            rest += m;
        }
        const Transform& X_GL = X_G.at(bal.link);
        const Vec3 r = perp(X_GL * cw->p_LC);
        const double rr = ~r * r;
        if (!(rr > 1e-12))
            throw InputError(spec.file, where,
                             "the mass centre of link '" + bal.link + "' is on the axis of joint '" + j->name +
                                 "': its mass cannot balance anything");
        // Along r: the mass (least squares if the position stays); across r
        // (perpendicular to r and the axis): the mass centre shift, if allowed.
        const double m = -(~S * r) / rr;
        if (!(m > 0))
            throw InputError(spec.file, where,
                             "the rest of what joint '" + j->name + "' carries has its mass centre on the same side "
                             "of the axis as link '" + bal.link + "': no positive mass balances it (the balance "
                             "would need " + formatGeneral(m) + " kg)");
        Vec3 shift_G(0);
        if (bal.movePosition) {
            const Vec3 d = SimTK::cross(a, r / std::sqrt(rr));
            shift_G = -((~S * d) / m) * d;
        }
        bal.fileMass = cw->mass;
        bal.shift_L = ~X_GL.R() * shift_G;
        cw->I_C_L = cw->I_C_L * (m / cw->mass);
        cw->mass = m;
        cw->p_LC += bal.shift_L;
        bal.mass = m;
        bal.carriedMass = rest + m;
        bal.residualOffset = (S + m * (r + shift_G)).norm() / bal.carriedMass;
        if (bal.residualOffset > kBalanceWarnOffset)
            std::cerr << "boresight: warning: " << spec.file << ": " << where << ": balanced by mass alone, the "
                      << "mass centre of what joint '" << j->name << "' carries stays "
                      << formatGeneral(bal.residualOffset) << " m from the axis (adjust=\"mass_and_position\" "
                      << "moves the counterweight's mass centre to cancel it)\n";
    }
}

}  // namespace boresight::model
