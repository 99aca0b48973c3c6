#include "src/model/builder.hpp"

#include <functional>
#include <set>

#include "src/common/error.hpp"
#include "src/model/compliance.hpp"

namespace boresight::model {

using SimTK::Mat33;
using SimTK::MobilizedBody;
using SimTK::MobilizedBodyIndex;
using SimTK::Rotation;
using SimTK::Transform;
using SimTK::UnitVec3;
using SimTK::Vec3;

namespace {

/// Accumulates point/rigid masses in one body frame; inertia about the origin.
struct MassAccumulator {
    double m = 0;
    Vec3 firstMoment{0};
    Mat33 I_o{0};

    void add(double mass, const Vec3& p_com, const Mat33& I_com) {
        if (mass == 0 && I_com.norm() == 0) return;
        m += mass;
        firstMoment += mass * p_com;
        const Mat33 shift = mass * ((~p_com * p_com) * Mat33(1) - p_com * ~p_com);
        I_o += I_com + shift;
    }
    SimTK::MassProperties get() const {
        if (m <= 0) return SimTK::MassProperties(0, Vec3(0), SimTK::Inertia(0));
        const Mat33 S = 0.5 * (I_o + ~I_o);
        return SimTK::MassProperties(m, firstMoment / m, SimTK::Inertia(SimTK::SymMat33(S)));
    }
};

/// Beam discretisation quantities shared by the builder and the reference poses.
struct BeamElement {
    double l = 0;        // element length
    double nodeMass = 0; // interior node
    Mat33 nodeInertia{0};  // interior node, in beam axes, about the node
    SimTK::Mat<6, 6> K{0}, D{0};  // Simbody order (rx ry rz tx ty tz), diagonal
};

BeamElement discretise(const BeamSpec& b) {
    BeamElement e;
    const double l = b.length / b.segments;
    e.l = l;
    const auto& s = b.section;
    const auto& mat = b.material;
    const double rhoL = mat.density * l;
    e.nodeMass = (mat.density * s.area + b.addedMassPerLength) * l;
    const double lengthTerm = e.nodeMass * l * l / 12.0;
    e.nodeInertia = Mat33(rhoL * (s.iy + s.iz), 0, 0, 0, rhoL * s.iy + lengthTerm, 0, 0, 0, rhoL * s.iz + lengthTerm);
    auto transverse = [&](double I, double kappa) {
        double flex = l * l * l / (12.0 * mat.young * I);
        if (kappa > 0) flex += l / (kappa * mat.shear * s.area);
        return 1.0 / flex;
    };
    e.K(0, 0) = mat.shear * s.j / l;
    e.K(1, 1) = mat.young * s.iy / l;
    e.K(2, 2) = mat.young * s.iz / l;
    e.K(3, 3) = mat.young * s.area / l;
    e.K(4, 4) = transverse(s.iz, s.shearY);  // deflection along y bends about z
    e.K(5, 5) = transverse(s.iy, s.shearZ);
    const double beta = b.dampingRatio / (SimTK::Pi * b.dampingFrequencyHz);
    e.D = beta * e.K;
    return e;
}

Transform alongX(double d) { return Transform(Vec3(d, 0, 0)); }

struct TreeEdge {
    const JointSpec* joint = nullptr;
    const BeamSpec* beam = nullptr;
};

}  // namespace

// ---------------------------------------------------------------------------

BuiltSystem::BuiltSystem(const ModelSpec& spec) : matter(system), forces(system), spec_(spec) {}

const MobilizedBody& BuiltSystem::linkBody(const std::string& link) const {
    auto it = linkBodies.find(link);
    if (it == linkBodies.end()) throw InputError(spec_.file, "", "no link named '" + link + "'");
    return matter.getMobilizedBody(it->second);
}

const DriveInfo* BuiltSystem::drive(const std::string& axis) const {
    for (const auto& d : drives)
        if (d.axis == axis) return &d;
    return nullptr;
}

const DriveInfo& BuiltSystem::requireDrive(const std::string& axis) const {
    const DriveInfo* d = drive(axis);
    if (!d) throw InputError(spec_.file, "", "the model has no <bs:drive axis=\"" + axis + "\">");
    return *d;
}

const SuperelementInfo& BuiltSystem::superelement(const std::string& name) const {
    for (const auto& s : superelements)
        if (s.name == name) return s;
    throw InputError(spec_.file, "", "the model has no <bs:superelement name=\"" + name + "\">");
}

double BuiltSystem::totalMass() const {
    double m = 0;
    for (const auto& b : bodies) m += b.mass;
    return m;
}

double BuiltSystem::motorAngle(const SimTK::State& s, const DriveInfo& d) const {
    return matter.getMobilizedBody(d.rotor).getOneQ(s, 0) / d.spec.gearRatio;
}
double BuiltSystem::motorRate(const SimTK::State& s, const DriveInfo& d) const {
    return matter.getMobilizedBody(d.rotor).getOneU(s, 0) / d.spec.gearRatio;
}
double BuiltSystem::loadAngle(const SimTK::State& s, const DriveInfo& d) const {
    return matter.getMobilizedBody(d.load).getOneQ(s, 0);
}
double BuiltSystem::loadRate(const SimTK::State& s, const DriveInfo& d) const {
    return matter.getMobilizedBody(d.load).getOneU(s, 0);
}
double BuiltSystem::encoderAngle(const SimTK::State& s, const DriveInfo& d) const {
    return d.spec.encoderSide == EncoderSide::Motor ? motorAngle(s, d) : loadAngle(s, d);
}

void BuiltSystem::addDriveTorque(const SimTK::State& s, const DriveInfo& d, double torque,
                                 SimTK::Vector& mobilityForces) const {
    matter.getMobilizedBody(d.rotor).applyOneMobilityForce(s, 0, torque / d.spec.gearRatio, mobilityForces);
}

SimTK::State rigidCounterpart(const BuiltSystem& sys, const SimTK::State& s) {
    SimTK::State r = s;
    for (const auto& d : sys.drives)
        sys.matter.getMobilizedBody(d.rotor).setOneQ(r, 0, d.spec.gearRatio * sys.loadAngle(s, d));
    for (MobilizedBodyIndex ix : sys.elasticMobilizers) {
        const MobilizedBody& mb = sys.matter.getMobilizedBody(ix);
        for (int i = 0; i < mb.getNumQ(r); ++i) mb.setOneQ(r, i, 0.0);
    }
    sys.system.realize(r, SimTK::Stage::Position);
    return r;
}

// ---------------------------------------------------------------------------

std::map<std::string, Transform> computeReferencePoses(const ModelSpec& spec) {
    std::map<std::string, std::vector<TreeEdge>> children;
    for (const auto& j : spec.joints) children[j.parent].push_back({&j, nullptr});
    for (const auto& b : spec.beams)
        if (!b.child.empty() && !b.closesLoop) children[b.parent].push_back({nullptr, &b});
    std::map<std::string, Transform> X_G;
    X_G[spec.rootLink] = Transform();
    // Parents before children; an explicit stack, as a chain may be as long as the body limit.
    std::vector<std::string> stack{spec.rootLink};
    while (!stack.empty()) {
        const std::string link = stack.back();
        stack.pop_back();
        for (const auto& e : children[link]) {
            if (e.joint) {
                X_G[e.joint->child] = X_G[link] * e.joint->X_PJ;
                stack.push_back(e.joint->child);
            } else {
                const BeamSpec& b = *e.beam;
                X_G[b.child] = X_G[link] * b.X_PB * alongX(b.length) * (b.hasChildOrigin ? b.X_EC : Transform());
                stack.push_back(b.child);
            }
        }
    }
    return X_G;
}

std::unique_ptr<BuiltSystem> buildSystem(const ModelSpec& specIn, const BuildOptions& options) {
    auto out = std::make_unique<BuiltSystem>(specIn);
    BuiltSystem& bs = *out;
    const ModelSpec& spec = bs.spec();
    SimTK::SimbodyMatterSubsystem& matter = bs.matter;

    bs.referencePoses = computeReferencePoses(spec);
    const auto& X_G = bs.referencePoses;

    // Beam end frames in their end links, and discretisations.
    std::map<std::string, BeamElement> elements;
    std::map<std::string, Transform> X_CE;  // per beam: beam end frame E in the child link frame
    for (const auto& b : spec.beams) {
        elements[b.name] = discretise(b);
        if (b.child.empty()) continue;
        if (b.hasChildOrigin || !b.closesLoop) {
            X_CE[b.name] = b.hasChildOrigin ? ~b.X_EC : Transform();
        } else {
            const Transform X_GE = X_G.at(b.parent) * b.X_PB * alongX(b.length);
            X_CE[b.name] = ~X_G.at(b.child) * X_GE;
        }
    }

    // Mass properties of links: inertial plus the half-node masses of beams.
    std::map<std::string, MassAccumulator> linkMass;
    for (const auto& l : spec.links)
        if (l.hasInertial) linkMass[l.name].add(l.mass, l.p_LC, l.I_C_L);
    for (const auto& b : spec.beams) {
        const BeamElement& e = elements[b.name];
        const Mat33 Rb = b.X_PB.R().asMat33();
        linkMass[b.parent].add(0.5 * e.nodeMass, b.X_PB.p(), Rb * (0.5 * e.nodeInertia) * ~Rb);
        if (!b.child.empty()) {
            const Transform& XE = X_CE[b.name];
            const Mat33 Re = XE.R().asMat33();
            linkMass[b.child].add(0.5 * e.nodeMass, XE.p(), Re * (0.5 * e.nodeInertia) * ~Re);
        }
    }
    // Superelements: realise each against the reference link's own inertia,
    // then add the rigid share it leaves on the link (docs/model-format.md).
    for (const auto& se : spec.superelements) {
        if (!se.reduced) throw RunError("superelement '" + se.name + "' was not reduced (call reduceSuperelements)");
        SuperelementInfo info;
        info.name = se.name;
        info.link = se.link;
        info.X_LF = se.X_LS * Transform(se.reduced->p_SF);
        info.reduced = *se.reduced;
        const std::string w = "line " + std::to_string(se.line) + ": <bs:superelement name=\"" + se.name + "\">";
        info.realisation = realiseSuperelement(*se.reduced, se.dampingRatio, se.external ? se.dataPath : spec.file, w);
        const SuperelementRealisation& r = info.realisation;
        const Mat33 R_LF = info.X_LF.R().asMat33();
        const Vec3 c = r.shareCom_F;
        const Mat33 Jc = r.shareInertia_F - r.shareMass * ((~c * c) * Mat33(1) - c * ~c);
        linkMass[se.link].add(r.shareMass, info.X_LF * c, R_LF * Jc * ~R_LF);
        bs.superelements.push_back(std::move(info));
    }

    auto linkBodyInfo = [&](const std::string& name) {
        SimTK::MassProperties mp = linkMass[name].get();
        return SimTK::Body::Rigid(mp);
    };

    std::map<std::string, std::vector<TreeEdge>> children;
    for (const auto& j : spec.joints) children[j.parent].push_back({&j, nullptr});
    for (const auto& b : spec.beams)
        if (b.child.empty() || !b.closesLoop) children[b.parent].push_back({nullptr, &b});

    std::vector<MobilitySpring> mobilitySprings;
    std::vector<FrameSpring> frameSprings;
    std::vector<GearSpring> gearSprings;
    std::map<std::string, std::vector<MobilizedBodyIndex>> beamNodes;  // node bodies 1..N-1

    auto addBody = [&](const std::string& name, BodyKind kind, const std::string& link, const MobilizedBody& mb,
                       double mass) {
        bs.bodies.push_back({name, kind, link, mb.getMobilizedBodyIndex(), mass});
    };

    auto bushingSpring = [&](const MobilizedBody& mb, const SimTK::Mat<6, 6>& K, const SimTK::Mat<6, 6>& D) {
        bs.elasticMobilizers.push_back(mb.getMobilizedBodyIndex());
        MobilitySpring s;
        s.mobod = mb.getMobilizedBodyIndex();
        s.n = 6;
        s.K = K;
        s.D = D;
        mobilitySprings.push_back(s);
    };

    // Depth-first over the tree in file order, as a recursion would go, with an
    // explicit stack (a chain may be as long as the body limit): each frame is
    // a link, its body and the next of its edges to add.
    struct Frame {
        std::string link;
        MobilizedBody body;
        std::size_t next = 0;
    };
    std::vector<Frame> stack;
    // Adds the bodies of one tree edge; returns true and sets (childLink,
    // childBody) when the edge ends in a link whose own edges follow.
    auto addEdge = [&](const TreeEdge& e, MobilizedBody& parentBody, std::string& childLink,
                       MobilizedBody& childBody) -> bool {
        {
            if (e.joint) {
                const JointSpec& j = *e.joint;
                SimTK::Body body = linkBodyInfo(j.child);
                MobilizedBody child;
                if (j.drive) {
                    const DriveSpec& d = *j.drive;
                    const Rotation R_JA(UnitVec3(j.axis), SimTK::ZAxis);
                    MobilizedBody::Pin load(parentBody, j.X_PJ * Transform(R_JA), body, Transform(R_JA));
                    child = load;
                    const double N = d.gearRatio;
                    const double Jr = d.motorInertia / (N * N);  // rotor's own inertia
                    const double rotorMass = 1.0;  // kg on the axis: only the spin inertia matters
                    SimTK::Body rotorBody = SimTK::Body::Rigid(
                        SimTK::MassProperties(rotorMass, Vec3(0), SimTK::Inertia(0.5 * Jr, 0.5 * Jr, Jr)));
                    MobilizedBody::Pin rotor(parentBody, j.X_PJ * Transform(R_JA), rotorBody, Transform());
                    addBody(j.name + "/motor", BodyKind::Motor, j.child, rotor, rotorMass);
                    GearSpring g;
                    g.rotor = rotor.getMobilizedBodyIndex();
                    g.load = load.getMobilizedBodyIndex();
                    g.ratio = N;
                    g.stiffness = d.stiffness;
                    g.damping = d.damping;
                    gearSprings.push_back(g);
                    bs.drives.push_back({d.axis, j.name, rotor.getMobilizedBodyIndex(), load.getMobilizedBodyIndex(), d});
                } else if (j.compliance) {
                    MobilizedBody::Bushing b(parentBody, j.X_PJ, body, Transform());
                    bushingSpring(b, toSimbodyOrder(j.compliance->stiffness), toSimbodyOrder(j.compliance->damping));
                    child = b;
                } else {
                    switch (j.type) {
                        case JointType::Fixed: child = MobilizedBody::Weld(parentBody, j.X_PJ, body, Transform()); break;
                        case JointType::Revolute:
                        case JointType::Continuous: {
                            const Rotation R_JA(UnitVec3(j.axis), SimTK::ZAxis);
                            child = MobilizedBody::Pin(parentBody, j.X_PJ * Transform(R_JA), body, Transform(R_JA));
                            break;
                        }
                        case JointType::Prismatic: {
                            const Rotation R_JA(UnitVec3(j.axis), SimTK::XAxis);
                            child = MobilizedBody::Slider(parentBody, j.X_PJ * Transform(R_JA), body, Transform(R_JA));
                            break;
                        }
                        case JointType::Floating: child = MobilizedBody::Free(parentBody, j.X_PJ, body, Transform()); break;
                    }
                    if (j.damping > 0 && (j.type == JointType::Revolute || j.type == JointType::Continuous ||
                                          j.type == JointType::Prismatic)) {
                        MobilitySpring s;
                        s.mobod = child.getMobilizedBodyIndex();
                        s.n = 1;
                        s.D(0, 0) = j.damping;
                        mobilitySprings.push_back(s);
                    }
                }
                addBody(j.child, BodyKind::Link, j.child, child, linkMass[j.child].m);
                bs.linkBodies[j.child] = child.getMobilizedBodyIndex();
                childLink = j.child;
                childBody = child;
                return true;
            } else {
                const BeamSpec& b = *e.beam;
                const BeamElement& el = elements[b.name];
                const int N = b.segments;
                MobilizedBody prev = parentBody;
                Transform X_prevF = b.X_PB * alongX(0.5 * el.l);
                auto& nodes = beamNodes[b.name];
                for (int k = 1; k < N; ++k) {
                    SimTK::Body nodeBody = SimTK::Body::Rigid(
                        SimTK::MassProperties(el.nodeMass, Vec3(0), SimTK::Inertia(SimTK::SymMat33(el.nodeInertia))));
                    MobilizedBody::Bushing node(prev, X_prevF, nodeBody, alongX(-0.5 * el.l));
                    bushingSpring(node, el.K, el.D);
                    addBody(b.name + "/node" + std::to_string(k), BodyKind::BeamNode, b.name, node, el.nodeMass);
                    nodes.push_back(node.getMobilizedBodyIndex());
                    prev = node;
                    X_prevF = alongX(0.5 * el.l);
                }
                if (b.child.empty()) {
                    const double m = 0.5 * el.nodeMass;
                    SimTK::Body endBody = SimTK::Body::Rigid(
                        SimTK::MassProperties(m, Vec3(0), SimTK::Inertia(SimTK::SymMat33(0.5 * el.nodeInertia))));
                    MobilizedBody::Bushing end(prev, X_prevF, endBody, alongX(-0.5 * el.l));
                    bushingSpring(end, el.K, el.D);
                    addBody(b.name + "/node" + std::to_string(N), BodyKind::BeamNode, b.name, end, m);
                    nodes.push_back(end.getMobilizedBodyIndex());
                } else {
                    SimTK::Body body = linkBodyInfo(b.child);
                    MobilizedBody::Bushing last(prev, X_prevF, body, X_CE[b.name] * alongX(-0.5 * el.l));
                    bushingSpring(last, el.K, el.D);
                    addBody(b.child, BodyKind::Link, b.child, last, linkMass[b.child].m);
                    bs.linkBodies[b.child] = last.getMobilizedBodyIndex();
                    childLink = b.child;
                    childBody = last;
                    return true;
                }
            }
        }
        return false;
    };

    MobilizedBody::Weld root(matter.Ground(), Transform(), linkBodyInfo(spec.rootLink), Transform());
    addBody(spec.rootLink, BodyKind::Link, spec.rootLink, root, linkMass[spec.rootLink].m);
    bs.linkBodies[spec.rootLink] = root.getMobilizedBodyIndex();
    stack.push_back({spec.rootLink, root, 0});
    while (!stack.empty()) {
        const std::vector<TreeEdge>& edges = children[stack.back().link];
        if (stack.back().next >= edges.size()) {
            stack.pop_back();
            continue;
        }
        const TreeEdge& e = edges[stack.back().next++];
        MobilizedBody parentBody = stack.back().body;
        std::string childLink;
        MobilizedBody childBody;
        if (addEdge(e, parentBody, childLink, childBody)) stack.push_back({childLink, childBody, 0});
    }

    // Loop-closing beams: interior nodes hang on the parent, the last element
    // is a frame spring onto the already-placed child.
    for (const auto& b : spec.beams) {
        if (!b.closesLoop) continue;
        const BeamElement& el = elements[b.name];
        MobilizedBody prev = matter.updMobilizedBody(bs.linkBodies.at(b.parent));
        Transform X_prevF = b.X_PB * alongX(0.5 * el.l);
        auto& nodes = beamNodes[b.name];
        for (int k = 1; k < b.segments; ++k) {
            SimTK::Body nodeBody = SimTK::Body::Rigid(
                SimTK::MassProperties(el.nodeMass, Vec3(0), SimTK::Inertia(SimTK::SymMat33(el.nodeInertia))));
            MobilizedBody::Bushing node(prev, X_prevF, nodeBody, alongX(-0.5 * el.l));
            bushingSpring(node, el.K, el.D);
            addBody(b.name + "/node" + std::to_string(k), BodyKind::BeamNode, b.name, node, el.nodeMass);
            nodes.push_back(node.getMobilizedBodyIndex());
            prev = node;
            X_prevF = alongX(0.5 * el.l);
        }
        FrameSpring f;
        f.bodyA = prev.getMobilizedBodyIndex();
        f.X_AF = X_prevF;
        f.bodyB = bs.linkBodies.at(b.child);
        f.X_BM = X_CE[b.name] * alongX(-0.5 * el.l);
        f.K = el.K;
        f.D = el.D;
        frameSprings.push_back(f);
    }

    for (const auto& c : spec.closures) {
        FrameSpring f;
        f.bodyA = bs.linkBodies.at(c.parent);
        f.bodyB = bs.linkBodies.at(c.child);
        f.X_AF = c.X_PF;
        f.X_BM = c.hasChildOrigin ? c.X_CM : ~X_G.at(c.child) * X_G.at(c.parent) * c.X_PF;
        f.K = toSimbodyOrder(c.compliance.stiffness);
        f.D = toSimbodyOrder(c.compliance.damping);
        frameSprings.push_back(f);
    }

    // Mode bodies of superelements: the chain of coupled coordinates from the
    // reference link, the uncoupled ones on ground sliders (craig_bampton.hpp).
    for (auto& info : bs.superelements) {
        MobilizedBody& ref = matter.updMobilizedBody(bs.linkBodies.at(info.link));
        info.reference = ref.getMobilizedBodyIndex();
        const auto& modes = info.realisation.modes;
        for (std::size_t j = 0; j < modes.size(); ++j) {
            const ModeBody& mbSpec = modes[j];
            SimTK::Body body = SimTK::Body::Rigid(mbSpec.massProps_A);
            MobilizedBody* parent = &ref;
            Transform X_PA = info.X_LF * mbSpec.X_FA;
            if (mbSpec.parent == ModeBody::kGround) {
                parent = &matter.updGround();
                X_PA = mbSpec.X_FA;
            } else if (mbSpec.parent >= 0) {
                const std::size_t pj = static_cast<std::size_t>(mbSpec.parent);
                parent = &matter.updMobilizedBody(info.modeBodies.at(pj));
                X_PA = ~modes[pj].X_FA * mbSpec.X_FA;   // the parent's body frame is its A at q = 0
            }
            MobilizedBody mb;
            if (mbSpec.slider) mb = MobilizedBody::Slider(*parent, X_PA, body, Transform());
            else mb = MobilizedBody::Screw(*parent, X_PA, body, Transform(), mbSpec.pitch);
            info.modeBodies.push_back(mb.getMobilizedBodyIndex());
            bs.elasticMobilizers.push_back(mb.getMobilizedBodyIndex());
            // A ground slider's token mass is not the structure's: totalMass() leaves it out.
            addBody(info.name + "/mode" + std::to_string(j + 1), BodyKind::SuperelementMode, info.name, mb,
                    mbSpec.parent == ModeBody::kGround ? 0.0 : mbSpec.massProps_A.getMass());
        }
    }

    // Node layout of every beam (for distributed loads and drawing).
    for (const auto& b : spec.beams) {
        BeamLayout lay;
        lay.beam = b.name;
        lay.nodes.push_back({bs.linkBodies.at(b.parent), b.X_PB.p()});
        for (MobilizedBodyIndex ix : beamNodes[b.name]) lay.nodes.push_back({ix, Vec3(0)});
        if (!b.child.empty()) lay.nodes.push_back({bs.linkBodies.at(b.child), X_CE[b.name].p()});
        bs.beams.push_back(lay);
    }

    SimTK::Force::Custom(bs.forces, new CompliantElements(matter, std::move(mobilitySprings), std::move(frameSprings),
                                                          std::move(gearSprings)));
    if (!bs.superelements.empty())
        SimTK::Force::Custom(bs.forces, new SuperelementForces(matter, bs.superelements));
    // UniformGravity, not Force::Gravity: measured by instruction count on
    // the reference model's wind case, Force::Gravity's per-body cache costs
    // more (212e6 against 170e6 instructions per 2 s) even with the
    // superelement's ground sliders excluded.
    if (options.gravity) SimTK::Force::UniformGravity(bs.forces, matter, Vec3(0, 0, -kStandardGravity));

    for (const auto& ext : options.extensions) ext(bs);

    bs.system.realizeTopology();
    bs.defaultState_ = bs.system.getDefaultState();
    bs.system.realizeModel(bs.defaultState_);
    bs.system.realize(bs.defaultState_, SimTK::Stage::Instance);
    return out;
}

}  // namespace boresight::model
