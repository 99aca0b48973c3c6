// Model file parser: TinyXML document -> (overrides, structure checks,
// synthetic tree joints for beam children) -> urdfdom for the standard
// elements -> ModelSpec, plus the bs: extension elements.
#include "src/model/parser.hpp"

#include <console_bridge/console.h>
#include <fnmatch.h>
#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>
#include <zlib.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <iostream>
#include <map>
#include <mutex>
#include <set>
#include <sstream>

#include "src/common/atomic_file.hpp"
#include "src/common/error.hpp"
#include "src/common/format.hpp"
#include "src/common/number.hpp"
#include "src/common/input_file.hpp"
#include "src/model/balance.hpp"
#include "src/model/craig_bampton.hpp"
#include "src/model/xml_util.hpp"

namespace fs = std::filesystem;

namespace boresight::model {

const char* jointTypeName(JointType t) {
    switch (t) {
        case JointType::Fixed: return "fixed";
        case JointType::Revolute: return "revolute";
        case JointType::Continuous: return "continuous";
        case JointType::Prismatic: return "prismatic";
        case JointType::Floating: return "floating";
    }
    return "?";
}

const LinkSpec* ModelSpec::findLink(const std::string& n) const {
    for (const auto& l : links)
        if (l.name == n) return &l;
    return nullptr;
}

const JointSpec* ModelSpec::findJoint(const std::string& n) const {
    for (const auto& j : joints)
        if (j.name == n) return &j;
    return nullptr;
}

const JointSpec* ModelSpec::driveJoint(const std::string& axis) const {
    for (const auto& j : joints)
        if (j.drive && j.drive->axis == axis) return &j;
    return nullptr;
}

namespace {

using xml::Doc;

// ---------------------------------------------------------------------------
// The one place where URDF poses (xyz + rpy, or urdfdom's quaternion) become
// Simbody transforms.
SimTK::Transform toTransform(const urdf::Pose& pose) {
    double x, y, z, w;
    pose.rotation.getQuaternion(x, y, z, w);
    SimTK::Rotation R(SimTK::Quaternion(w, x, y, z));
    return SimTK::Transform(R, SimTK::Vec3(pose.position.x, pose.position.y, pose.position.z));
}

/// <origin xyz="" rpy=""/> (either optional) -> transform, strict numbers.
SimTK::Transform parseOrigin(const Doc& doc, const TiXmlElement* el) {
    urdf::Pose pose;
    if (!el) return SimTK::Transform();
    xml::checkAttributes(doc, el, {"xyz", "rpy"});
    if (xml::hasAttr(el, "xyz")) {
        auto v = xml::requireNumbers(doc, el, "xyz", 3);
        pose.position = urdf::Vector3(v[0], v[1], v[2]);
    }
    if (xml::hasAttr(el, "rpy")) {
        auto v = xml::requireNumbers(doc, el, "rpy", 3);
        pose.rotation.setFromRPY(v[0], v[1], v[2]);
    }
    return toTransform(pose);
}

// Capture urdfdom's console_bridge messages so that its reason reaches the user.
class CaptureHandler : public console_bridge::OutputHandler {
public:
    void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
        if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN) messages.push_back(text);
    }
    std::vector<std::string> messages;
};

std::mutex& urdfdomMutex() {
    static std::mutex m;  // console_bridge's handler is global
    return m;
}

// ---------------------------------------------------------------------------
// Overrides on the XML document.

/// A beam that names a property card (section="NAME", material="NAME") and is
/// the target of an override of its own section/material: give it a private
/// copy of the card as its child, so the override changes this beam only (as
/// for a beam with its own <section>); `bs:section[NAME]@...` changes the
/// card, for every beam that uses it. Null if `t` names no such card.
TiXmlElement* privateCopyOfCard(TiXmlElement* root, TiXmlElement* t, const std::string& kind) {
    if (kind != "section" && kind != "material") return nullptr;
    const char* ref = t->Attribute(kind.c_str());
    if (!ref) return nullptr;
    const std::string cardTag = "bs:" + kind;
    for (TiXmlElement* card = root->FirstChildElement(cardTag); card; card = card->NextSiblingElement(cardTag)) {
        const char* name = card->Attribute("name");
        if (!name || std::string(name) != ref) continue;
        TiXmlElement copy(kind);
        for (const TiXmlAttribute* a = card->FirstAttribute(); a; a = a->Next())
            if (std::string(a->Name()) != "name") copy.SetAttribute(a->Name(), a->Value());
        t->RemoveAttribute(kind.c_str());
        TiXmlNode* inserted = t->InsertEndChild(copy);
        return inserted ? inserted->ToElement() : nullptr;
    }
    return nullptr;  // unknown card: the parser reports it
}

void applyOverrides(Doc& doc, TiXmlElement* root, const std::vector<Override>& overrides) {
    for (const auto& ov : overrides) {
        auto at = ov.path.rfind('@');
        if (at == std::string::npos || at + 1 >= ov.path.size())
            throw InputError(ov.origin.empty() ? doc.file : ov.origin + " (model " + doc.file + ")", "override '" + ov.path + "'", "expected ELEMENT[NAME]/...@ATTRIBUTE");
        std::string attr = ov.path.substr(at + 1);
        std::vector<std::string> parts;
        {
            std::string p = ov.path.substr(0, at), seg;
            std::istringstream ss(p);
            while (std::getline(ss, seg, '/'))
                if (!seg.empty()) parts.push_back(seg);
        }
        if (parts.empty())
            throw InputError(ov.origin.empty() ? doc.file : ov.origin + " (model " + doc.file + ")", "override '" + ov.path + "'", "expected ELEMENT[NAME]/...@ATTRIBUTE");
        std::string tag = parts[0], pattern = "*";
        auto lb = tag.find('[');
        if (lb != std::string::npos) {
            if (tag.back() != ']')
                throw InputError(ov.origin.empty() ? doc.file : ov.origin + " (model " + doc.file + ")", "override '" + ov.path + "'", "unbalanced [ ] in '" + parts[0] + "'");
            pattern = tag.substr(lb + 1, tag.size() - lb - 2);
            tag = tag.substr(0, lb);
        }
        int matched = 0;
        for (TiXmlElement* el = root->FirstChildElement(tag); el; el = el->NextSiblingElement(tag)) {
            const char* id = el->Attribute("name");
            if (!id) id = el->Attribute("joint");
            if (!id) id = el->Attribute("link");
            if (!id) id = "";
            if (fnmatch(pattern.c_str(), id, 0) != 0) continue;
            // Child segments: CHILD (first such child) or CHILD[NAME] (every
            // child whose name matches, e.g. bs:superelement[bus]/beam[rib_*]).
            std::vector<TiXmlElement*> targets{el};
            for (std::size_t i = 1; i < parts.size(); ++i) {
                std::string ctag = parts[i], cpat;
                const auto clb = ctag.find('[');
                if (clb != std::string::npos) {
                    if (ctag.back() != ']')
                        throw InputError(ov.origin.empty() ? doc.file : ov.origin + " (model " + doc.file + ")", "override '" + ov.path + "'", "unbalanced [ ] in '" + parts[i] + "'");
                    cpat = ctag.substr(clb + 1, ctag.size() - clb - 2);
                    ctag = ctag.substr(0, clb);
                }
                std::vector<TiXmlElement*> next;
                for (TiXmlElement* t : targets) {
                    if (cpat.empty()) {
                        TiXmlElement* c = t->FirstChildElement(ctag);
                        if (!c) c = privateCopyOfCard(root, t, ctag);
                        if (c) next.push_back(c);
                        continue;
                    }
                    for (TiXmlElement* c = t->FirstChildElement(ctag); c; c = c->NextSiblingElement(ctag)) {
                        const char* cid = c->Attribute("name");
                        if (cid && fnmatch(cpat.c_str(), cid, 0) == 0) next.push_back(c);
                    }
                }
                targets = next;
            }
            if (targets.empty())
                throw InputError(ov.origin.empty() ? doc.file : ov.origin + " (model " + doc.file + ")", "override '" + ov.path + "'",
                                 "element " + xml::describe(el) + " has no child path matching the override");
            for (TiXmlElement* target : targets) {
                if (ov.scale) {
                    // Every number of the attribute (one, or a list such as "5e8 3e8 3e8 ...").
                    const char* old = target->Attribute(attr.c_str());
                    std::istringstream words(old ? old : "");
                    std::string word, scaled;
                    bool numbers = old != nullptr;
                    int count = 0;
                    while (numbers && words >> word) {
                        double v = 0;
                        numbers = parseDecimal(word, v) == NumberText::Finite;
                        scaled += (count++ ? " " : "") + formatShortest(v * ov.factor);
                    }
                    if (!numbers || count == 0)
                        throw InputError(ov.origin.empty() ? doc.file : ov.origin + " (model " + doc.file + ")",
                                         "override '" + ov.path + "*=" + ov.value + "'",
                                         "element " + xml::describe(target) +
                                             (old ? " has attribute '" + attr + "' = '" + old + "', not a number to scale"
                                                  : " has no attribute '" + attr + "' to scale"));
                    target->SetAttribute(attr, scaled);
                    doc.overridden[{target, attr}] = {ov.origin.empty() ? doc.file : ov.origin,
                                                     ov.path + "*=" + ov.value};
                    continue;
                }
                target->SetAttribute(attr, ov.value);
                doc.overridden[{target, attr}] = {ov.origin.empty() ? doc.file : ov.origin, ov.path + "=" + ov.value};
            }
            ++matched;
        }
        if (matched == 0)
            throw InputError(ov.origin.empty() ? doc.file : ov.origin + " (model " + doc.file + ")", "override '" + ov.path + "'",
                             "no <" + tag + "> element with name matching '" + pattern + "'");
    }
}

// ---------------------------------------------------------------------------

struct RawJoint {
    std::string name, parent, child;
    const TiXmlElement* el;
};

Mat66 parseMatrix6(const Doc& doc, const TiXmlElement* el, const char* attr) {
    auto v = xml::parseNumbers(doc, el, attr, xml::requireString(doc, el, attr));
    Mat66 K(0);
    if (v.size() == 6) {
        for (int i = 0; i < 6; ++i) K(i, i) = v[i];
    } else if (v.size() == 36) {
        for (int i = 0; i < 6; ++i)
            for (int j = 0; j < 6; ++j) K(i, j) = v[6 * i + j];
    } else {
        xml::fail(doc, el, std::string("attribute '") + attr + "' needs 6 (diagonal) or 36 (6x6 matrix) numbers, got " +
                               std::to_string(v.size()));
    }
    return K;
}

/// Stiffness and damping of a compliance-like element (bs:compliance, bs:closure).
ComplianceSpec parseComplianceAttrs(const Doc& doc, const TiXmlElement* el) {
    ComplianceSpec c;
    c.line = el->Row();
    c.stiffness = parseMatrix6(doc, el, "stiffness");
    bool hasDamping = xml::hasAttr(el, "damping");
    bool hasRatio = xml::hasAttr(el, "damping_ratio");
    if (hasDamping && hasRatio) xml::fail(doc, el, "give either 'damping' or 'damping_ratio', not both");
    if (hasDamping) c.damping = parseMatrix6(doc, el, "damping");
    if (hasRatio) {
        double zeta = xml::requireNumber(doc, el, "damping_ratio");
        double f = xml::optNumber(doc, el, "damping_frequency", 2.0);
        if (zeta < 0) xml::fail(doc, el, "damping_ratio must be >= 0");
        if (f <= 0) xml::fail(doc, el, "damping_frequency must be > 0 (Hz)");
        // Stiffness-proportional: zeta at frequency f  =>  beta = zeta / (pi f).
        c.damping = c.stiffness * (zeta / (SimTK::Pi * f));
    } else if (xml::hasAttr(el, "damping_frequency")) {
        xml::fail(doc, el, "'damping_frequency' needs 'damping_ratio'");
    }
    return c;
}

std::string resolveMesh(const std::string& uri, const std::string& baseDir) {
    const std::string pkg = "package://", file = "file://";
    if (uri.compare(0, pkg.size(), pkg) == 0) {
        std::string rest = uri.substr(pkg.size());
        auto slash = rest.find('/');
        std::string name = rest.substr(0, slash);
        std::string rel = slash == std::string::npos ? "" : rest.substr(slash + 1);
        // Search the model directory and its ancestors for the package folder,
        // or for an ancestor that is the package itself.
        for (fs::path dir = fs::absolute(baseDir); !dir.empty(); dir = dir.parent_path()) {
            if (fs::is_directory(dir / name)) return (dir / name / rel).lexically_normal().string();
            if (dir.filename() == name) return (dir / rel).lexically_normal().string();
            if (dir == dir.root_path()) break;
        }
        // Then the shared folders, as ROS_PACKAGE_PATH would be searched.
        for (const std::string& extra : allowedModelFileFolders()) {
            const fs::path dir(extra);
            if (fs::is_directory(dir / name)) return (dir / name / rel).lexically_normal().string();
            if (dir.filename() == name) return (dir / rel).lexically_normal().string();
        }
        return (fs::absolute(baseDir) / rel).lexically_normal().string();
    }
    std::string p = uri.compare(0, file.size(), file) == 0 ? uri.substr(file.size()) : uri;
    fs::path path(p);
    if (path.is_relative()) path = fs::absolute(baseDir) / path;
    return path.lexically_normal().string();
}

class Parser {
public:
    Parser(std::string label, std::string baseDir, const ParseOptions& opt)
        : doc_{std::move(label), {}}, baseDir_(std::move(baseDir)), opt_(opt) {}

    ModelSpec parse(const std::string& text) {
        checkUtf8(text, doc_.file);
        xml::checkDocumentShape(doc_, text);  // depth, counts, one root: before TinyXML recurses
        TiXmlDocument xmlDoc;
        xmlDoc.Parse(text.c_str(), nullptr, TIXML_ENCODING_UTF8);
        if (xmlDoc.Error()) {
            throw InputError(doc_.file, "line " + std::to_string(xmlDoc.ErrorRow()),
                             std::string("malformed XML: ") + xmlDoc.ErrorDesc());
        }
        TiXmlElement* root = xmlDoc.RootElement();
        if (!root || root->ValueStr() != "robot")
            throw InputError(doc_.file, root ? "line " + std::to_string(root->Row()) : "",
                             "the root element must be <robot>");
        for (const TiXmlNode* n = root->NextSibling(); n; n = n->NextSibling())
            if (n->ToElement() || n->ToText())
                throw InputError(doc_.file, "line " + std::to_string(n->Row()),
                                 "content after the root element </robot>; a model file has exactly one <robot>");
        xml::checkSingletonChildren(doc_, root);
        applyOverrides(doc_, root, opt_.overrides);
        xml::checkNumericAttributes(doc_, root);  // finite, plausible magnitudes, before urdfdom reads them

        spec_.file = doc_.file;
        spec_.directory = fs::absolute(baseDir_).lexically_normal().string();
        spec_.name = xml::optString(root, "name", "");

        collectStructure(root);
        addSyntheticJoints(root);
        parseStandard(root);
        parseExtensions(root);
        return std::move(spec_);
    }

private:
    // Pass 1: names, duplicates, references and tree shape, with lines.
    void collectStructure(TiXmlElement* root) {
        for (const TiXmlElement* el = root->FirstChildElement(); el; el = el->NextSiblingElement()) {
            const std::string& tag = el->ValueStr();
            if (tag == "link") {
                std::string name = xml::requireString(doc_, el, "name");
                if (linkEls_.count(name))
                    xml::fail(doc_, el, "duplicate link name '" + name + "' (first at line " +
                                            std::to_string(linkEls_[name]->Row()) + ")");
                linkEls_[name] = el;
                linkOrder_.push_back(name);
            } else if (tag == "joint") {
                std::string name = xml::requireString(doc_, el, "name");
                if (jointNames_.count(name))
                    xml::fail(doc_, el, "duplicate joint name '" + name + "' (first at line " +
                                            std::to_string(jointNames_[name]) + ")");
                jointNames_[name] = el->Row();
                const TiXmlElement* p = xml::requireChild(doc_, el, "parent");
                const TiXmlElement* c = xml::requireChild(doc_, el, "child");
                rawJoints_.push_back({name, xml::requireString(doc_, p, "link"),
                                      xml::requireString(doc_, c, "link"), el});
            } else if (tag.compare(0, 3, "bs:") == 0) {
                static const std::set<std::string> known = {
                    "bs:beam", "bs:compliance", "bs:closure",      "bs:drive",   "bs:encoder",
                    "bs:optics", "bs:aero",     "bs:superelement", "bs:section", "bs:material", "bs:balance"};
                if (!known.count(tag))
                    xml::fail(doc_, el, "unknown extension element <" + tag +
                                            "> (known: bs:beam, bs:compliance, bs:closure, bs:drive, "
                                            "bs:encoder, bs:optics, bs:aero, bs:superelement, bs:section, "
                                            "bs:material, bs:balance)");
                if (tag == "bs:section" || tag == "bs:material") {
                    auto& cards = tag == "bs:section" ? sectionCards_ : materialCards_;
                    const std::string name = xml::requireString(doc_, el, "name");
                    if (cards.count(name))
                        xml::fail(doc_, el, "duplicate <" + tag + " name=\"" + name + "\"> (first at line " +
                                                std::to_string(cards[name]->Row()) + ")");
                    cards[name] = el;
                }
                if (tag == "bs:beam" || tag == "bs:closure" || tag == "bs:superelement") {
                    std::string name = xml::requireString(doc_, el, "name");
                    if (extNames_.count(name))
                        xml::fail(doc_, el, "duplicate name '" + name + "' (first at line " +
                                                std::to_string(extNames_[name]) + ")");
                    extNames_[name] = el->Row();
                }
            }
        }
        if (linkEls_.empty()) throw InputError(doc_.file, "", "the model has no <link>");
        // ROS/Gazebo convention: a joint may name the undeclared link "world",
        // which is then the site frame itself.
        if (!linkEls_.count("world")) {
            for (const auto& j : rawJoints_) {
                if (j.parent != "world") continue;
                TiXmlElement world("link");
                world.SetAttribute("name", "world");
                TiXmlElement* added = root->InsertBeforeChild(root->FirstChildElement(), world)->ToElement();
                linkEls_["world"] = added;
                linkOrder_.insert(linkOrder_.begin(), "world");
                break;
            }
        }

        // Standard joints must form a tree: each link has at most one parent joint.
        std::map<std::string, const RawJoint*> parentOf;
        for (const auto& j : rawJoints_) {
            if (!linkEls_.count(j.parent))
                xml::fail(doc_, j.el, "joint '" + j.name + "': unknown parent link '" + j.parent + "'");
            if (!linkEls_.count(j.child))
                xml::fail(doc_, j.el, "joint '" + j.name + "': unknown child link '" + j.child + "'");
            if (j.parent == j.child)
                xml::fail(doc_, j.el, "joint '" + j.name + "' connects link '" + j.child + "' to itself");
            if (parentOf.count(j.child))
                xml::fail(doc_, j.el, "loop in standard joints: link '" + j.child + "' is the child of joints '" +
                                          parentOf[j.child]->name + "' and '" + j.name +
                                          "'; URDF joints must form a tree, close loops with <bs:closure> "
                                          "or a loop-closing <bs:beam>");
            parentOf[j.child] = &j;
        }
        // Cycles: walking up from any link must end at a link without parent.
        // Links whose walk already ended are marked, so each is walked once.
        std::map<std::string, int> state;  // 1: on the current walk, 2: reaches a root
        for (const auto& name : linkOrder_) {
            std::vector<std::string> walk;
            std::string cur = name;
            while (true) {
                int& st = state[cur];
                if (st == 2) break;
                if (st == 1)
                    xml::fail(doc_, parentOf[cur]->el,
                              "loop in standard joints through link '" + cur +
                                  "'; URDF joints must form a tree, close loops with <bs:closure>");
                st = 1;
                walk.push_back(cur);
                auto up = parentOf.find(cur);
                if (up == parentOf.end()) break;
                cur = up->second->parent;
            }
            for (const auto& w : walk) state[w] = 2;
        }
        parentOf_ = parentOf;
    }

    // Links that are children of beams but have no URDF parent get a synthetic
    // fixed joint so that urdfdom sees one tree; the builder replaces it by the beam.
    void addSyntheticJoints(TiXmlElement* root) {
        std::set<std::string> hasParent;
        std::map<std::string, const TiXmlElement*> beamOfChild;
        for (const auto& j : rawJoints_) hasParent.insert(j.child);
        for (const TiXmlElement* el = root->FirstChildElement("bs:beam"); el;
             el = el->NextSiblingElement("bs:beam")) {
            std::string name = xml::requireString(doc_, el, "name");
            std::string parent = xml::requireString(doc_, el, "parent");
            std::string child = xml::optString(el, "child", "");
            if (!linkEls_.count(parent)) xml::fail(doc_, el, "beam '" + name + "': unknown parent link '" + parent + "'");
            if (child.empty()) continue;
            if (!linkEls_.count(child)) xml::fail(doc_, el, "beam '" + name + "': unknown child link '" + child + "'");
            if (child == parent) xml::fail(doc_, el, "beam '" + name + "' connects link '" + child + "' to itself");
            if (hasParent.count(child)) {
                loopBeams_.insert(name);
                continue;
            }
            hasParent.insert(child);
            beamTreeParent_[child] = parent;
            beamOfChild[child] = el;
            TiXmlElement j("joint");
            j.SetAttribute("name", syntheticJointName(name));
            j.SetAttribute("type", "fixed");
            TiXmlElement p("parent");
            p.SetAttribute("link", parent);
            TiXmlElement c("child");
            c.SetAttribute("link", child);
            j.InsertEndChild(p);
            j.InsertEndChild(c);
            root->InsertEndChild(j);
        }
        // A beam must not make a cycle of tree edges (its parent descending
        // from its child): one walk up from each link, each link walked once.
        {
            auto up = [&](const std::string& link, std::string& parent) {
                auto j = parentOf_.find(link);
                if (j != parentOf_.end()) {
                    parent = j->second->parent;
                    return true;
                }
                auto b = beamTreeParent_.find(link);
                if (b == beamTreeParent_.end()) return false;
                parent = b->second;
                return true;
            };
            std::map<std::string, int> state;  // 1: on the current walk, 2: reaches the root
            for (const auto& name : linkOrder_) {
                std::vector<std::string> walk;
                std::string cur = name, next;
                while (true) {
                    int& st = state[cur];
                    if (st == 2) break;
                    if (st == 1) {
                        // On a cycle, which has a beam edge (standard joints form a tree): name it.
                        std::string x = cur;
                        do {
                            if (beamOfChild.count(x)) {
                                const TiXmlElement* bel = beamOfChild.at(x);
                                xml::fail(doc_, bel, "beam '" + xml::optString(bel, "name", "") + "': link '" + x +
                                                         "' is an ancestor of '" + beamTreeParent_.at(x) +
                                                         "'; a beam cannot be the tree parent of its own ancestor");
                            }
                            up(x, next);
                            x = next;
                        } while (x != cur);
                        xml::fail(doc_, nullptr, "loop in the tree through link '" + cur + "'");
                    }
                    st = 1;
                    walk.push_back(cur);
                    if (!up(cur, next)) break;
                    cur = next;
                }
                for (const auto& w : walk) state[w] = 2;
            }
        }
        // Exactly one root.
        std::vector<std::string> roots;
        for (const auto& n : linkOrder_)
            if (!hasParent.count(n)) roots.push_back(n);
        if (roots.size() != 1) {
            std::string list;
            for (const auto& r : roots) list += (list.empty() ? "'" : ", '") + r + "'";
            throw InputError(doc_.file, "",
                             roots.empty() ? "no root link (every link has a parent)"
                                           : "links " + list +
                                                 " have no parent joint or beam; a model has exactly one root "
                                                 "link, which is fixed to the site frame");
        }
        spec_.rootLink = roots[0];
    }

    static std::string syntheticJointName(const std::string& beam) { return "__bs_beam__" + beam; }

    // Pass 2: urdfdom parses the standard elements.
    void parseStandard(TiXmlElement* root) {
        TiXmlPrinter printer;
        root->GetDocument()->Accept(&printer);
        urdf::ModelInterfaceSharedPtr model;
        std::vector<std::string> messages;
        {
            std::lock_guard<std::mutex> lock(urdfdomMutex());
            CaptureHandler handler;
            console_bridge::useOutputHandler(&handler);
            try {
                model = urdf::parseURDF(printer.CStr());
            } catch (const std::exception& e) {
                handler.messages.push_back(e.what());
            }
            console_bridge::restorePreviousOutputHandler();
            messages = handler.messages;
        }
        if (!model) {
            std::string why = messages.empty() ? "urdfdom rejected the file" : messages.front();
            for (std::size_t i = 1; i < messages.size(); ++i) why += "; " + messages[i];
            // urdfdom names elements as "Joint [name]" / "link [name]": point at the line.
            std::string where;
            for (std::size_t a = why.find('['); a != std::string::npos && where.empty(); a = why.find('[', a + 1)) {
                auto b = why.find(']', a);
                if (b == std::string::npos) break;
                const std::string name = why.substr(a + 1, b - a - 1);
                for (const auto& j : rawJoints_)
                    if (j.name == name) where = xml::describe(j.el);
                if (where.empty() && linkEls_.count(name)) where = xml::describe(linkEls_.at(name));
            }
            throw InputError(doc_.file, where, "invalid URDF: " + why);
        }

        for (const auto& name : linkOrder_) {
            auto link = model->getLink(name);
            const TiXmlElement* el = linkEls_.at(name);
            LinkSpec ls;
            ls.name = name;
            ls.line = el->Row();
            if (link->inertial) {
                const auto& in = *link->inertial;
                ls.hasInertial = true;
                ls.mass = in.mass;
                SimTK::Transform X_LI = toTransform(in.origin);
                ls.p_LC = X_LI.p();
                SimTK::Mat33 I_I(in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz);
                const SimTK::Mat33 R = X_LI.R().asMat33();
                ls.I_C_L = R * I_I * ~R;
            }
            // Visuals: walk the XML alongside urdfdom's list to get lines.
            std::vector<const TiXmlElement*> visualEls;
            for (const TiXmlElement* v = el->FirstChildElement("visual"); v; v = v->NextSiblingElement("visual"))
                visualEls.push_back(v);
            for (std::size_t i = 0; i < link->visual_array.size(); ++i) {
                const auto& vis = *link->visual_array[i];
                const TiXmlElement* vel = i < visualEls.size() ? visualEls[i] : el;
                if (!vis.geometry) continue;
                VisualSpec vs;
                vs.name = vis.name;
                vs.X_LV = toTransform(vis.origin);
                if (vis.material) {
                    const auto& c = vis.material->color;
                    vs.rgba = SimTK::Vec4(c.r, c.g, c.b, c.a);
                    vs.hasColor = true;
                }
                if (!convertGeometry(*vis.geometry, vel, name, vs.geometry)) continue;
                ls.visuals.push_back(vs);
            }
            spec_.links.push_back(std::move(ls));
        }

        for (const auto& rj : rawJoints_) {
            auto j = model->getJoint(rj.name);
            JointSpec js;
            js.name = rj.name;
            js.parent = rj.parent;
            js.child = rj.child;
            js.line = rj.el->Row();
            js.X_PJ = toTransform(j->parent_to_joint_origin_transform);
            switch (j->type) {
                case urdf::Joint::FIXED: js.type = JointType::Fixed; break;
                case urdf::Joint::REVOLUTE: js.type = JointType::Revolute; break;
                case urdf::Joint::CONTINUOUS: js.type = JointType::Continuous; break;
                case urdf::Joint::PRISMATIC: js.type = JointType::Prismatic; break;
                case urdf::Joint::FLOATING: js.type = JointType::Floating; break;
                case urdf::Joint::PLANAR:
                    xml::fail(doc_, rj.el, "joint type 'planar' is not supported (use floating or a chain)");
                default:
                    xml::fail(doc_, rj.el, "unknown joint type");
            }
            SimTK::Vec3 axis(j->axis.x, j->axis.y, j->axis.z);
            if (js.type == JointType::Revolute || js.type == JointType::Continuous ||
                js.type == JointType::Prismatic) {
                double n = axis.norm();
                if (!(n > 1e-12)) xml::fail(doc_, rj.el, "joint '" + rj.name + "': axis has zero length");
                js.axis = axis / n;
            }
            if (j->limits && js.type != JointType::Continuous) {
                js.hasLimits = js.type != JointType::Fixed && js.type != JointType::Floating;
                js.lower = j->limits->lower;
                js.upper = j->limits->upper;
                js.effort = j->limits->effort;
                js.velocity = j->limits->velocity;
            }
            if (j->dynamics) {
                js.damping = j->dynamics->damping;
                if (js.damping < 0) xml::fail(doc_, rj.el, "joint '" + rj.name + "': dynamics damping must be >= 0");
            }
            spec_.joints.push_back(js);
        }
    }

    bool convertGeometry(const urdf::Geometry& g, const TiXmlElement* el, const std::string& link,
                         GeometrySpec& out) {
        switch (g.type) {
            case urdf::Geometry::BOX: {
                const auto& b = static_cast<const urdf::Box&>(g);
                out.kind = GeometryKind::Box;
                out.boxSize = SimTK::Vec3(b.dim.x, b.dim.y, b.dim.z);
                if (!(b.dim.x > 0 && b.dim.y > 0 && b.dim.z > 0))
                    xml::fail(doc_, el, "link '" + link + "': box size must be > 0 in all three directions");
                return true;
            }
            case urdf::Geometry::CYLINDER: {
                const auto& c = static_cast<const urdf::Cylinder&>(g);
                out.kind = GeometryKind::Cylinder;
                out.radius = c.radius;
                out.length = c.length;
                if (!(c.radius > 0 && c.length > 0))
                    xml::fail(doc_, el, "link '" + link + "': cylinder radius and length must be > 0");
                return true;
            }
            case urdf::Geometry::SPHERE: {
                const auto& s = static_cast<const urdf::Sphere&>(g);
                out.kind = GeometryKind::Sphere;
                out.radius = s.radius;
                if (!(s.radius > 0)) xml::fail(doc_, el, "link '" + link + "': sphere radius must be > 0");
                return true;
            }
            case urdf::Geometry::MESH: {
                const auto& m = static_cast<const urdf::Mesh&>(g);
                out.kind = GeometryKind::Mesh;
                out.meshUri = m.filename;
                out.meshFile = resolveMesh(m.filename, baseDir_);
                requireInsideModelTree(el, "link '" + link + "': mesh '" + m.filename + "'", out.meshFile);
                out.meshScale = SimTK::Vec3(m.scale.x, m.scale.y, m.scale.z);
                if (!fs::is_regular_file(out.meshFile)) {
                    std::string msg = "link '" + link + "': mesh file '" + m.filename + "' not found (looked for " +
                                      out.meshFile + ")";
                    if (opt_.missingMeshes == MissingMeshPolicy::Error) xml::fail(doc_, el, msg);
                    if (opt_.missingMeshes == MissingMeshPolicy::Warn)
                        std::cerr << "boresight: warning: " << doc_.file << ": " << xml::describe(el) << ": " << msg
                                  << "; visual dropped\n";
                    return false;
                }
                return true;
            }
        }
        return false;
    }

    /// Files a model references (meshes, superelement data) must lie inside
    /// the model's folder tree, symlinks resolved: a model from elsewhere
    /// must not make the program read /etc/passwd or a device. The folders of
    /// BORESIGHT_EXTRA_MODEL_FOLDERS (allowedModelFileFolders) are allowed too.
    void requireInsideModelTree(const TiXmlElement* el, const std::string& what, const std::string& path) const {
        std::error_code ec;
        const fs::path root = fs::weakly_canonical(fs::absolute(baseDir_), ec);
        if (ec) xml::fail(doc_, el, what + ": cannot resolve the model folder " + baseDir_ + ": " + ec.message());
        const fs::path resolved = fs::weakly_canonical(fs::path(path), ec);
        if (ec) xml::fail(doc_, el, what + ": cannot resolve " + path + ": " + ec.message());
        if (isInsideFolder(resolved, root)) return;
        const std::vector<std::string> extra = allowedModelFileFolders();
        for (const std::string& folder : extra)
            if (isInsideFolder(resolved, fs::path(folder))) return;
        std::string also;
        for (const std::string& folder : extra) also += (also.empty() ? "" : ", ") + folder;
        xml::fail(doc_, el,
                  what + " resolves to " + resolved.string() + ", outside the model's folder " + root.string() +
                      (also.empty() ? std::string() : " and the folders of " + std::string(kExtraModelFoldersVariable) + " (" + also + ")") +
                      "; a model may only reference files inside its own folder tree (or, for shared meshes, a folder "
                      "listed in " + kExtraModelFoldersVariable + ")");
    }

    /// True if the resolved path lies in the resolved folder's tree.
    static bool isInsideFolder(const fs::path& resolved, const fs::path& folder) {
        auto r = folder.begin(), p = resolved.begin();
        for (; r != folder.end() && p != resolved.end(); ++r, ++p)
            if (*r != *p) break;
        return r == folder.end() || (r->empty() && std::next(r) == folder.end());
    }

    // Pass 3: bs: extension elements.
    void parseExtensions(const TiXmlElement* root) {
        std::map<std::string, const TiXmlElement*> complianceEls, driveEls, encoderEls;
        std::vector<const TiXmlElement*> aeroEls;
        for (const TiXmlElement* el = root->FirstChildElement(); el; el = el->NextSiblingElement()) {
            const std::string& tag = el->ValueStr();
            if (tag == "bs:beam") spec_.beams.push_back(parseBeam(el));
            else if (tag == "bs:closure") spec_.closures.push_back(parseClosure(el));
            else if (tag == "bs:compliance") attachCompliance(el, complianceEls);
            else if (tag == "bs:drive") attachDrive(el, driveEls);
            else if (tag == "bs:encoder") encoderEls_.push_back(el);
            else if (tag == "bs:optics") parseOptics(el);
            else if (tag == "bs:superelement") spec_.superelements.push_back(parseSuperelement(el));
            else if (tag == "bs:balance") parseBalance(el);
            else if (tag == "bs:section" || tag == "bs:material") {
                // Property cards: read through the beams that name them; checked here even if unused.
                if (tag == "bs:section") parseSection(el);
                else parseMaterial(el);
            } else if (tag == "bs:aero") {
                spec_.aero.push_back(parseAero(el));
                aeroEls.push_back(el);
            }
        }
        // A member load belongs to a beam (of any position in the file).
        for (std::size_t i = 0; i < spec_.aero.size(); ++i) {
            const AeroSpec& a = spec_.aero[i];
            if (a.kind != AeroKind::Member) continue;
            bool found = false;
            for (const auto& b : spec_.beams) found = found || b.name == a.beam;
            if (!found) xml::fail(doc_, aeroEls[i], "'" + a.beam + "' is not a <bs:beam>; a member load acts on a beam");
        }
        // A dish on a superelement's output points: the superelement exists
        // (any position in the file) and deforms relative to the aero link.
        for (std::size_t i = 0; i < spec_.aero.size(); ++i) {
            const AeroSpec& a = spec_.aero[i];
            if (a.superelement.empty()) continue;
            const SuperelementSpec* se = nullptr;
            std::string known;
            for (const SuperelementSpec& s : spec_.superelements) {
                if (s.name == a.superelement) se = &s;
                known += (known.empty() ? "" : ", ") + s.name;
            }
            if (!se)
                xml::failAttr(doc_, aeroEls[i], "superelement",
                              "no superelement named '" + a.superelement + "'" +
                                  (known.empty() ? " (the model has none)" : " (known: " + known + ")"));
            if (se->link != a.link)
                xml::failAttr(doc_, aeroEls[i], "superelement",
                              "superelement '" + se->name + "' has the reference link '" + se->link +
                                  "' but the dish element is on link '" + a.link +
                                  "': its output points must deform relative to the aero frame's link");
        }
        for (const TiXmlElement* el : encoderEls_) {
            xml::checkAttributes(doc_, el, {"joint", "side"});
            std::string jn = xml::requireString(doc_, el, "joint");
            JointSpec* j = findJoint(jn);
            if (!j) xml::fail(doc_, el, "unknown joint '" + jn + "'");
            if (!j->drive) xml::fail(doc_, el, "joint '" + jn + "' has no <bs:drive>; encoders belong to driven axes");
            if (encoderEls.count(jn))
                xml::fail(doc_, el, "second encoder for joint '" + jn + "' (first at line " +
                                        std::to_string(encoderEls[jn]->Row()) + ")");
            encoderEls[jn] = el;
            std::string side = xml::requireString(doc_, el, "side");
            if (side == "motor") j->drive->encoderSide = EncoderSide::Motor;
            else if (side == "load") j->drive->encoderSide = EncoderSide::Load;
            else xml::fail(doc_, el, "side must be 'motor' or 'load', got '" + side + "'");
            j->drive->encoderLine = el->Row();
        }
    }

    JointSpec* findJoint(const std::string& n) {
        for (auto& j : spec_.joints)
            if (j.name == n) return &j;
        return nullptr;
    }

    /// The element holding a beam's section or material: its own <section> /
    /// <material> child, or the named card <bs:section name> / <bs:material
    /// name> that its section="NAME" / material="NAME" attribute refers to.
    const TiXmlElement* propertyElement(const TiXmlElement* user, const std::string& kind) {
        const TiXmlElement* own = xml::child(user, kind.c_str());
        const char* ref = user->Attribute(kind.c_str());
        const auto& cards = kind == "section" ? sectionCards_ : materialCards_;
        if (ref && own)
            xml::fail(doc_, own, "<" + kind + "> given here and " + kind + "=\"" + ref + "\" on <" + user->ValueStr() +
                                     ">; give one of them");
        if (ref) {
            auto it = cards.find(ref);
            if (it == cards.end()) {
                std::string known;
                for (const auto& kv : cards) known += (known.empty() ? "" : ", ") + kv.first;
                xml::failAttr(doc_, user, kind.c_str(),
                              "no <bs:" + kind + " name=\"" + ref + "\"> in the model" +
                                  (known.empty() ? "" : " (known: " + known + ")"));
            }
            return it->second;
        }
        if (!own)
            xml::fail(doc_, user, "missing <" + kind + "> (or " + kind + "=\"NAME\" naming a <bs:" + kind + ">)");
        return own;
    }

    SectionSpec parseSection(const TiXmlElement* sec) {
        if (sec->ValueStr() == "bs:section") xml::checkAttributes(doc_, sec, {"name", "area", "iy", "iz", "j", "shear_y", "shear_z"});
        else xml::checkAttributes(doc_, sec, {"area", "iy", "iz", "j", "shear_y", "shear_z"});
        xml::checkChildren(doc_, sec, {});
        SectionSpec c;
        c.area = xml::requireNumber(doc_, sec, "area");
        c.iy = xml::requireNumber(doc_, sec, "iy");
        c.iz = xml::requireNumber(doc_, sec, "iz");
        c.j = xml::requireNumber(doc_, sec, "j");
        c.shearY = xml::optNumber(doc_, sec, "shear_y", 5.0 / 6.0);
        c.shearZ = xml::optNumber(doc_, sec, "shear_z", 5.0 / 6.0);
        return c;
    }

    MaterialSpec parseMaterial(const TiXmlElement* mat) {
        if (mat->ValueStr() == "bs:material") xml::checkAttributes(doc_, mat, {"name", "young", "shear", "density"});
        else xml::checkAttributes(doc_, mat, {"young", "shear", "density"});
        xml::checkChildren(doc_, mat, {});
        MaterialSpec m;
        m.young = xml::requireNumber(doc_, mat, "young");
        m.shear = xml::requireNumber(doc_, mat, "shear");
        m.density = xml::requireNumber(doc_, mat, "density");
        return m;
    }

    BeamSpec parseBeam(const TiXmlElement* el) {
        xml::checkAttributes(doc_, el, {"name", "parent", "child", "segments", "section", "material"});
        xml::checkChildren(doc_, el, {"origin", "line", "length", "section", "material", "added_mass", "damping",
                                      "child_origin"});
        BeamSpec b;
        b.line = el->Row();
        b.name = xml::requireString(doc_, el, "name");
        b.parent = xml::requireString(doc_, el, "parent");
        b.child = xml::optString(el, "child", "");
        b.segments = xml::optInt(doc_, el, "segments", 1);
        if (b.segments < 1 || b.segments > 1000)
            xml::fail(doc_, el, "beam '" + b.name + "': segments must be between 1 and 1000, got " +
                                    std::to_string(b.segments));
        b.closesLoop = loopBeams_.count(b.name) > 0;

        const TiXmlElement* line = xml::child(el, "line");
        const TiXmlElement* origin = xml::child(el, "origin");
        const TiXmlElement* length = xml::child(el, "length");
        if (line && (origin || length))
            xml::fail(doc_, el, "beam '" + b.name + "': give either <line> or <origin> + <length>, not both");
        if (line) {
            xml::checkAttributes(doc_, line, {"start", "end", "up"});
            auto s = xml::requireNumbers(doc_, line, "start", 3);
            auto e = xml::requireNumbers(doc_, line, "end", 3);
            SimTK::Vec3 p0(s[0], s[1], s[2]), p1(e[0], e[1], e[2]);
            SimTK::Vec3 up(0, 0, 1);
            if (xml::hasAttr(line, "up")) {
                auto u = xml::requireNumbers(doc_, line, "up", 3);
                up = SimTK::Vec3(u[0], u[1], u[2]);
            }
            SimTK::Vec3 d = p1 - p0;
            b.length = d.norm();
            if (!(b.length > 0)) xml::fail(doc_, line, "beam '" + b.name + "': start and end coincide (zero length)");
            const SimTK::Vec3 x = d / b.length;
            SimTK::Vec3 zc = up - (~up * x) * x;
            if (zc.norm() < 1e-9 * std::max(1.0, up.norm())) {
                // 'up' parallel to the beam: fall back to any perpendicular direction.
                zc = SimTK::UnitVec3(x).perp().asVec3();
            }
            const SimTK::Vec3 z = zc / zc.norm();
            const SimTK::Vec3 y = SimTK::cross(z, x);
            SimTK::Rotation R(SimTK::Mat33(x[0], y[0], z[0], x[1], y[1], z[1], x[2], y[2], z[2]), true);
            b.X_PB = SimTK::Transform(R, p0);
        } else {
            if (!length) xml::fail(doc_, el, "beam '" + b.name + "': missing <length> (or give <line start end>)");
            xml::checkAttributes(doc_, length, {"value"});
            b.length = xml::requireNumber(doc_, length, "value");
            b.X_PB = parseOrigin(doc_, origin);
        }

        b.section = parseSection(propertyElement(el, "section"));
        b.material = parseMaterial(propertyElement(el, "material"));

        if (const TiXmlElement* am = xml::child(el, "added_mass")) {
            xml::checkAttributes(doc_, am, {"per_length"});
            b.addedMassPerLength = xml::requireNumber(doc_, am, "per_length");
        }
        if (const TiXmlElement* d = xml::child(el, "damping")) {
            xml::checkAttributes(doc_, d, {"ratio", "frequency"});
            b.dampingRatio = xml::requireNumber(doc_, d, "ratio");
            b.dampingFrequencyHz = xml::optNumber(doc_, d, "frequency", 2.0);
        }
        if (const TiXmlElement* co = xml::child(el, "child_origin")) {
            if (b.child.empty()) xml::fail(doc_, co, "beam '" + b.name + "': <child_origin> given but no child link");
            b.hasChildOrigin = true;
            b.X_EC = parseOrigin(doc_, co);
        }
        return b;
    }

    SuperelementSpec parseSuperelement(const TiXmlElement* el) {
        xml::checkAttributes(doc_, el, {"name", "link"});
        xml::checkChildren(doc_, el, {"origin", "interface", "modes", "damping", "node", "beam", "output", "data"});
        SuperelementSpec se;
        se.line = el->Row();
        se.name = xml::requireString(doc_, el, "name");
        se.link = xml::requireString(doc_, el, "link");
        const std::string what = "superelement '" + se.name + "': ";
        if (!linkEls_.count(se.link)) xml::fail(doc_, el, what + "unknown interface link '" + se.link + "'");
        se.X_LS = parseOrigin(doc_, xml::child(el, "origin"));
        const TiXmlElement* data = xml::child(el, "data");
        se.external = data != nullptr;
        if (const TiXmlElement* d = xml::child(el, "damping")) {
            xml::checkAttributes(doc_, d, {"ratio"});
            se.dampingRatio = xml::requireNumber(doc_, d, "ratio");
            se.dampingGiven = true;
            if (se.dampingRatio < 0) xml::fail(doc_, d, what + "damping ratio must be >= 0");
        }
        for (const TiXmlElement* o = el->FirstChildElement("output"); o; o = o->NextSiblingElement("output")) {
            xml::checkAttributes(doc_, o, {"name", "node", "point"});
            SeOutputSpec out;
            out.line = o->Row();
            out.name = xml::requireString(doc_, o, "name");
            out.node = xml::optString(o, se.external ? "point" : "node", out.name);
            for (const auto& prev : se.outputs)
                if (prev.name == out.name) xml::fail(doc_, o, what + "duplicate output '" + out.name + "'");
            se.outputs.push_back(out);
        }
        if (se.external) {
            for (const char* tag : {"node", "beam", "modes"})
                if (xml::child(el, tag))
                    xml::fail(doc_, xml::child(el, tag), what + "<" + tag + "> belongs to an inline mesh; this "
                                                           "superelement reads its matrices from <data>");
            xml::checkAttributes(doc_, data, {"file"});
            se.dataFile = xml::requireString(doc_, data, "file");
            fs::path p(se.dataFile);
            se.dataPath = (p.is_absolute() ? p : fs::path(baseDir_) / p).lexically_normal().string();
            requireInsideModelTree(data, what + "data file '" + se.dataFile + "'", se.dataPath);
            if (const TiXmlElement* itf = xml::child(el, "interface")) se.interfaceLine = itf->Row();
            return se;
        }
        const TiXmlElement* itf = xml::requireChild(doc_, el, "interface");
        xml::checkAttributes(doc_, itf, {"node"});
        se.interfaceNode = xml::requireString(doc_, itf, "node");
        se.interfaceLine = itf->Row();
        const TiXmlElement* modes = xml::requireChild(doc_, el, "modes");
        xml::checkAttributes(doc_, modes, {"count", "cutoff"});
        se.modeCount = xml::optInt(doc_, modes, "count", 0);
        se.cutoffHz = xml::optNumber(doc_, modes, "cutoff", 0.0);
        if (se.modeCount < 0 || se.cutoffHz < 0 || (se.modeCount == 0 && se.cutoffHz == 0))
            xml::fail(doc_, modes, what + "give count > 0 and/or cutoff > 0 (Hz)");
        for (const TiXmlElement* n = el->FirstChildElement("node"); n; n = n->NextSiblingElement("node")) {
            xml::checkAttributes(doc_, n, {"name", "xyz"});
            SeNodeSpec node;
            node.line = n->Row();
            node.name = xml::requireString(doc_, n, "name");
            auto v = xml::requireNumbers(doc_, n, "xyz", 3);
            node.p_S = SimTK::Vec3(v[0], v[1], v[2]);
            se.nodes.push_back(node);
        }
        for (const TiXmlElement* b = el->FirstChildElement("beam"); b; b = b->NextSiblingElement("beam")) {
            xml::checkAttributes(doc_, b, {"name", "from", "to", "up", "section", "material"});
            xml::checkChildren(doc_, b, {"section", "material", "added_mass"});
            SeBeamSpec e;
            e.line = b->Row();
            e.name = xml::requireString(doc_, b, "name");
            e.from = xml::requireString(doc_, b, "from");
            e.to = xml::requireString(doc_, b, "to");
            if (xml::hasAttr(b, "up")) {
                auto u = xml::requireNumbers(doc_, b, "up", 3);
                e.up = SimTK::Vec3(u[0], u[1], u[2]);
            }
            e.section = parseSection(propertyElement(b, "section"));
            e.material = parseMaterial(propertyElement(b, "material"));
            if (const TiXmlElement* am = xml::child(b, "added_mass")) {
                xml::checkAttributes(doc_, am, {"per_length"});
                e.addedMassPerLength = xml::requireNumber(doc_, am, "per_length");
            }
            se.beams.push_back(e);
        }
        return se;
    }

    ClosureSpec parseClosure(const TiXmlElement* el) {
        xml::checkAttributes(doc_, el, {"name", "parent", "child", "stiffness", "damping", "damping_ratio",
                                        "damping_frequency"});
        xml::checkChildren(doc_, el, {"origin", "child_origin"});
        ClosureSpec c;
        c.line = el->Row();
        c.name = xml::requireString(doc_, el, "name");
        c.parent = xml::requireString(doc_, el, "parent");
        c.child = xml::requireString(doc_, el, "child");
        if (!linkEls_.count(c.parent)) xml::fail(doc_, el, "closure '" + c.name + "': unknown parent link '" + c.parent + "'");
        if (!linkEls_.count(c.child)) xml::fail(doc_, el, "closure '" + c.name + "': unknown child link '" + c.child + "'");
        if (c.parent == c.child) xml::fail(doc_, el, "closure '" + c.name + "' connects link '" + c.child + "' to itself");
        c.X_PF = parseOrigin(doc_, xml::child(el, "origin"));
        if (const TiXmlElement* co = xml::child(el, "child_origin")) {
            c.hasChildOrigin = true;
            c.X_CM = parseOrigin(doc_, co);
        }
        c.compliance = parseComplianceAttrs(doc_, el);
        return c;
    }

    void attachCompliance(const TiXmlElement* el, std::map<std::string, const TiXmlElement*>& seen) {
        xml::checkAttributes(doc_, el, {"joint", "stiffness", "damping", "damping_ratio", "damping_frequency"});
        xml::checkChildren(doc_, el, {});
        std::string jn = xml::requireString(doc_, el, "joint");
        JointSpec* j = findJoint(jn);
        if (!j) xml::fail(doc_, el, "unknown joint '" + jn + "'");
        if (j->type != JointType::Fixed && j->type != JointType::Floating)
            xml::fail(doc_, el, "joint '" + jn + "' is " + jointTypeName(j->type) +
                                    "; <bs:compliance> applies to fixed or floating joints");
        if (seen.count(jn))
            xml::fail(doc_, el, "second <bs:compliance> for joint '" + jn + "' (first at line " +
                                    std::to_string(seen[jn]->Row()) + ")");
        seen[jn] = el;
        j->compliance = parseComplianceAttrs(doc_, el);
    }

    void attachDrive(const TiXmlElement* el, std::map<std::string, const TiXmlElement*>& seen) {
        xml::checkAttributes(doc_, el, {"joint", "axis", "motor_inertia", "stiffness", "damping", "torque_limit",
                                        "gear_ratio", "acceleration_limit", "jerk_limit"});
        xml::checkChildren(doc_, el, {});
        std::string jn = xml::requireString(doc_, el, "joint");
        JointSpec* j = findJoint(jn);
        if (!j) xml::fail(doc_, el, "unknown joint '" + jn + "'");
        if (j->type != JointType::Revolute && j->type != JointType::Continuous)
            xml::fail(doc_, el, "joint '" + jn + "' is " + jointTypeName(j->type) +
                                    "; a drive needs a revolute or continuous joint");
        if (seen.count(jn))
            xml::fail(doc_, el, "second <bs:drive> for joint '" + jn + "' (first at line " +
                                    std::to_string(seen[jn]->Row()) + ")");
        seen[jn] = el;
        DriveSpec d;
        d.line = el->Row();
        d.axis = xml::requireString(doc_, el, "axis");
        if (d.axis != "az" && d.axis != "el")
            xml::fail(doc_, el, "axis must be 'az' or 'el', got '" + d.axis + "'");
        for (const auto& other : spec_.joints)
            if (other.drive && other.drive->axis == d.axis)
                xml::fail(doc_, el, "axis '" + d.axis + "' already driven by joint '" + other.name + "' (line " +
                                        std::to_string(other.drive->line) + ")");
        d.motorInertia = xml::requireNumber(doc_, el, "motor_inertia");
        d.stiffness = xml::requireNumber(doc_, el, "stiffness");
        d.damping = xml::optNumber(doc_, el, "damping", 0.0);
        d.torqueLimit = xml::optNumber(doc_, el, "torque_limit", 0.0);
        d.gearRatio = xml::optNumber(doc_, el, "gear_ratio", 1000.0);
        d.accelerationLimit = xml::optNumber(doc_, el, "acceleration_limit", 0.0);
        d.jerkLimit = xml::optNumber(doc_, el, "jerk_limit", 0.0);
        if (d.accelerationLimit < 0) xml::fail(doc_, el, "acceleration_limit must be >= 0 rad/s^2 (0: none)");
        if (d.jerkLimit < 0) xml::fail(doc_, el, "jerk_limit must be >= 0 rad/s^3 (0: none)");
        j->drive = d;
    }

    OpticalFrameSpec parseOpticalFrame(const TiXmlElement* el, const std::vector<std::string>& extraAttrs,
                                       const std::vector<std::string>& extraChildren = {}) {
        std::vector<std::string> allowed = {"link"};
        allowed.insert(allowed.end(), extraAttrs.begin(), extraAttrs.end());
        xml::checkAttributes(doc_, el, allowed);
        std::vector<std::string> children = {"origin"};
        children.insert(children.end(), extraChildren.begin(), extraChildren.end());
        xml::checkChildren(doc_, el, children);
        OpticalFrameSpec f;
        f.line = el->Row();
        f.link = xml::requireString(doc_, el, "link");
        if (!linkEls_.count(f.link)) xml::fail(doc_, el, "unknown link '" + f.link + "'");
        f.X_LS = parseOrigin(doc_, xml::child(el, "origin"));
        return f;
    }

    AeroSpec parseAero(const TiXmlElement* el) {
        AeroSpec a;
        a.line = el->Row();
        const std::string model = xml::requireString(doc_, el, "model");
        if (model == "dish") a.kind = AeroKind::Dish;
        else if (model == "bluff") a.kind = AeroKind::Bluff;
        else if (model == "member") a.kind = AeroKind::Member;
        else if (model == "drag") a.kind = AeroKind::Drag;
        else xml::fail(doc_, el, "model must be dish, bluff, member or drag, got '" + model + "'");
        if (a.kind == AeroKind::Drag) {
            xml::checkAttributes(doc_, el, {"link", "model", "area", "cd"});
            xml::checkChildren(doc_, el, {"origin"});
            a.link = xml::requireString(doc_, el, "link");
            if (!linkEls_.count(a.link)) xml::fail(doc_, el, "unknown link '" + a.link + "'");
            a.area = xml::requireNumber(doc_, el, "area");
            a.dragCoefficient = xml::requireNumber(doc_, el, "cd");
            if (!(a.area > 0)) xml::fail(doc_, el, "area must be > 0 m^2");
            if (a.dragCoefficient < 0) xml::fail(doc_, el, "cd must be >= 0");
            a.X_LA = parseOrigin(doc_, xml::child(el, "origin"));
            return a;
        }
        if (a.kind == AeroKind::Member) {
            xml::checkAttributes(doc_, el, {"beam", "model", "width", "cd"});
            xml::checkChildren(doc_, el, {});
            a.beam = xml::requireString(doc_, el, "beam");
            if (!extNames_.count(a.beam)) xml::fail(doc_, el, "unknown beam '" + a.beam + "'");
            a.width = xml::requireNumber(doc_, el, "width");
            a.dragCoefficient = xml::requireNumber(doc_, el, "cd");
            if (!(a.width > 0)) xml::fail(doc_, el, "width must be > 0 m");
            if (a.dragCoefficient < 0) xml::fail(doc_, el, "cd must be >= 0");
            return a;
        }
        if (a.kind == AeroKind::Dish)
            xml::checkAttributes(doc_, el, {"link", "model", "area", "length", "rings", "sectors", "superelement", "outputs"});
        else xml::checkAttributes(doc_, el, {"link", "model", "area", "length"});
        xml::checkChildren(doc_, el, {"origin", "coefficients"});
        if (a.kind == AeroKind::Dish) {
            a.rings = xml::optInt(doc_, el, "rings", 1);
            a.sectors = xml::optInt(doc_, el, "sectors", 1);
            if (a.rings < 1 || a.rings > kMaxDishRings)
                xml::failAttr(doc_, el, "rings", "rings must be 1 to " + std::to_string(kMaxDishRings) + ", got " + std::to_string(a.rings));
            if (a.sectors < 1 || a.sectors > kMaxDishSectors)
                xml::failAttr(doc_, el, "sectors", "sectors must be 1 to " + std::to_string(kMaxDishSectors) + ", got " + std::to_string(a.sectors));
            if ((a.rings > 1 || a.sectors > 1) && a.sectors < 3)
                xml::failAttr(doc_, el, "sectors",
                              "sectors must be at least 3 when the dish has more than one panel (the panels must span the aperture "
                              "so that they carry the moment), got " + std::to_string(a.sectors));
            a.superelement = xml::optString(el, "superelement", "");
            if (el->Attribute("superelement")) {
                if (a.superelement.empty()) xml::failAttr(doc_, el, "superelement", "superelement must name a <bs:superelement>");
                if (el->Attribute("rings") || el->Attribute("sectors"))
                    xml::fail(doc_, el,
                              "rings/sectors and superelement are exclusive: the load points are either panels of the rigid "
                              "dish (rings x sectors) or the superelement's output points");
                a.outputs = xml::optString(el, "outputs", "*");
                if (a.outputs.empty()) xml::failAttr(doc_, el, "outputs", "outputs must be a name pattern (e.g. \"m1_*\")");
            } else if (el->Attribute("outputs")) {
                xml::failAttr(doc_, el, "outputs", "outputs selects the load points of a superelement: give superelement=\"...\" too");
            }
        }
        a.link = xml::requireString(doc_, el, "link");
        if (!linkEls_.count(a.link)) xml::fail(doc_, el, "unknown link '" + a.link + "'");
        a.area = xml::requireNumber(doc_, el, "area");
        a.length = xml::requireNumber(doc_, el, "length");
        if (!(a.area > 0)) xml::fail(doc_, el, "area must be > 0 m^2");
        if (!(a.length > 0)) xml::fail(doc_, el, "length must be > 0 m");
        a.X_LA = parseOrigin(doc_, xml::child(el, "origin"));
        const TiXmlElement* t = xml::requireChild(doc_, el, "coefficients");
        const std::vector<std::string> names = a.kind == AeroKind::Dish
                                                   ? std::vector<std::string>{"cx", "cn", "cm"}
                                                   : std::vector<std::string>{"cx", "cy", "cz", "cmx", "cmy", "cmz"};
        std::vector<std::string> allowed = names;
        allowed.push_back("angle_deg");
        xml::checkAttributes(doc_, t, allowed);
        std::vector<double> deg = xml::parseNumbers(doc_, t, "angle_deg", xml::requireString(doc_, t, "angle_deg"));
        if (deg.size() < 2) xml::fail(doc_, t, "angle_deg needs at least two angles");
        for (std::size_t i = 1; i < deg.size(); ++i)
            if (!(deg[i] > deg[i - 1])) xml::fail(doc_, t, "angle_deg must increase strictly");
        const double span = a.kind == AeroKind::Dish ? 180.0 : 360.0;
        if (std::abs(deg.front()) > 1e-9 || std::abs(deg.back() - span) > 1e-9)
            xml::fail(doc_, t, std::string("angle_deg must run from 0 to ") + (a.kind == AeroKind::Dish ? "180" : "360") +
                                   " deg" + (a.kind == AeroKind::Dish ? " (angle between the wind and the dish axis)"
                                                                        : " (wind direction around the aero frame z)"));
        for (double d : deg) a.angle.push_back(d * SimTK::Pi / 180.0);
        for (const auto& n : names) {
            std::vector<double> v = xml::parseNumbers(doc_, t, n.c_str(), xml::requireString(doc_, t, n.c_str()));
            if (v.size() != deg.size())
                xml::fail(doc_, t, "attribute '" + n + "' has " + std::to_string(v.size()) + " values for " +
                                       std::to_string(deg.size()) + " angles");
            a.c.push_back(v);
        }
        if (a.kind == AeroKind::Dish) {
            // The cross-wind direction is undefined along the axis: no normal force or moment there.
            for (std::size_t k : {std::size_t(1), std::size_t(2)})
                if (std::abs(a.c[k].front()) > 1e-12 || std::abs(a.c[k].back()) > 1e-12)
                    xml::fail(doc_, t, "'" + names[k] + "' must be 0 at 0 and 180 deg (wind along the axis)");
        } else {
            for (std::size_t k = 0; k < a.c.size(); ++k)
                if (std::abs(a.c[k].front() - a.c[k].back()) > 1e-12)
                    xml::fail(doc_, t, "'" + names[k] + "' must have the same value at 0 and 360 deg");
        }
        return a;
    }

    void parseBalance(const TiXmlElement* el) {
        xml::checkAttributes(doc_, el, {"link", "axis", "adjust"});
        xml::checkChildren(doc_, el, {});
        BalanceSpec b;
        b.line = el->Row();
        b.link = xml::requireString(doc_, el, "link");
        b.axis = xml::requireString(doc_, el, "axis");
        const std::string adjust = xml::optString(el, "adjust", "mass_and_position");
        if (adjust != "mass" && adjust != "mass_and_position")
            xml::failAttr(doc_, el, "adjust", "expected \"mass_and_position\" (default) or \"mass\", got \"" + adjust + "\"");
        b.movePosition = adjust == "mass_and_position";
        if (!linkEls_.count(b.link)) xml::failAttr(doc_, el, "link", "unknown link '" + b.link + "'");
        for (const BalanceSpec& o : spec_.balances)
            if (o.axis == b.axis)
                xml::fail(doc_, el, "second <bs:balance> for axis '" + b.axis + "' (first at line " +
                                        std::to_string(o.line) + ")");
        spec_.balances.push_back(b);
    }

    void parseOptics(const TiXmlElement* el) {
        if (spec_.optics.present) xml::fail(doc_, el, "second <bs:optics>; a model has one optical system");
        xml::checkAttributes(doc_, el, {"spacing"});
        xml::checkChildren(doc_, el, {"m1", "m2", "fold", "receiver"});
        OpticsSpec& o = spec_.optics;
        o.present = true;
        o.line = el->Row();
        o.spacing = xml::optNumber(doc_, el, "spacing", 0.0);
        const TiXmlElement* m1 = xml::requireChild(doc_, el, "m1");
        o.m1 = parseOpticalFrame(m1, {"focal_length", "conic", "diameter"}, {"surface"});
        o.m1FocalLength = xml::requireNumber(doc_, m1, "focal_length");
        o.m1Conic = xml::optNumber(doc_, m1, "conic", -1.0);
        o.m1Diameter = xml::requireNumber(doc_, m1, "diameter");
        if (const TiXmlElement* sf = xml::child(m1, "surface")) {
            if (sf->NextSiblingElement("surface")) xml::fail(doc_, sf->NextSiblingElement("surface"), "second <surface> in <m1>");
            xml::checkAttributes(doc_, sf, {"superelement", "outputs", "weighting", "taper_k"});
            xml::checkChildren(doc_, sf, {});
            ReflectorSurfaceSpec& r = o.m1Surface;
            r.present = true;
            r.line = sf->Row();
            r.superelement = xml::requireString(doc_, sf, "superelement");
            if (xml::hasAttr(sf, "outputs")) r.outputs = xml::requireString(doc_, sf, "outputs");
            if (xml::hasAttr(sf, "weighting")) {
                const std::string w = xml::requireString(doc_, sf, "weighting");
                if (w != "area" && w != "equal")
                    xml::fail(doc_, sf, "weighting=\"" + w + "\": expected \"area\" or \"equal\"");
                r.areaWeights = w == "area";
            }
            r.taperK = xml::optNumber(doc_, sf, "taper_k", 0.36);
            if (!(r.taperK >= 0 && r.taperK <= 1))
                xml::fail(doc_, sf, "taper_k must lie in [0, 1] (about 0.36 for a typical edge taper)");
            if (!(o.m1Diameter > 0)) xml::fail(doc_, m1, "diameter must be positive with a <surface>");
        }
        const TiXmlElement* m2 = xml::requireChild(doc_, el, "m2");
        o.m2 = parseOpticalFrame(m2, {"conic", "diameter"});
        o.m2ConicGiven = xml::hasAttr(m2, "conic");
        o.m2Conic = xml::optNumber(doc_, m2, "conic", 0.0);
        o.m2Diameter = xml::requireNumber(doc_, m2, "diameter");
        for (const TiXmlElement* f = el->FirstChildElement("fold"); f; f = f->NextSiblingElement("fold"))
            o.folds.push_back(parseOpticalFrame(f, {}));
        o.receiver = parseOpticalFrame(xml::requireChild(doc_, el, "receiver"), {});
    }

    Doc doc_;
    std::string baseDir_;
    const ParseOptions& opt_;
    ModelSpec spec_;
    std::map<std::string, const TiXmlElement*> linkEls_;
    std::vector<std::string> linkOrder_;
    std::map<std::string, int> jointNames_, extNames_;
    std::map<std::string, const TiXmlElement*> sectionCards_, materialCards_;  // <bs:section>, <bs:material> by name
    std::vector<RawJoint> rawJoints_;
    std::map<std::string, const RawJoint*> parentOf_;
    std::map<std::string, std::string> beamTreeParent_;
    std::set<std::string> loopBeams_;
    std::vector<const TiXmlElement*> encoderEls_;
};

}  // namespace

std::vector<std::string> allowedModelFileFolders() {
    std::vector<std::string> folders;
    const char* value = std::getenv(kExtraModelFoldersVariable);
    if (!value || !*value) return folders;
    const std::string list(value);
    std::size_t start = 0;
    while (start <= list.size()) {
        const std::size_t colon = std::min(list.find(':', start), list.size());
        const std::string entry = list.substr(start, colon - start);
        start = colon + 1;
        if (entry.empty()) continue;  // "a::b" or a trailing ':'
        std::error_code ec;
        if (!fs::is_directory(entry, ec))
            throw InputError(kExtraModelFoldersVariable, "entry '" + entry + "'",
                             "not a folder (the variable lists folders, separated by ':', that models may reference "
                             "files in)");
        const fs::path resolved = fs::weakly_canonical(fs::absolute(entry), ec);
        if (ec) throw InputError(kExtraModelFoldersVariable, "entry '" + entry + "'", "cannot resolve: " + ec.message());
        folders.push_back(resolved.string());
    }
    return folders;
}


Override parseOverride(const std::string& text, const std::string& origin) {
    auto eq = text.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 >= text.size() || text.find('@') == std::string::npos ||
        text.find('@') > eq)
        throw InputError(origin, "override '" + text + "'",
                         "expected ELEMENT[NAME]/...@ATTRIBUTE=VALUE, e.g. bs:beam[leg_*]/section@area=0.05");
    if (text[eq - 1] == '*') {
        Override o{text.substr(0, eq - 1), text.substr(eq + 1), origin, true, 1.0};
        if (parseDecimal(o.value, o.factor) != NumberText::Finite)
            throw InputError(origin, "override '" + text + "'", "the factor after *= must be a finite number");
        return o;
    }
    return {text.substr(0, eq), text.substr(eq + 1), origin};
}

ModelSpec loadModelSpecFromString(const std::string& xmlText, const std::string& label,
                                  const std::string& baseDir, const ParseOptions& options) {
    Parser parser(label, baseDir, options);
    ModelSpec spec = parser.parse(xmlText);
    validateSpec(spec, options.inertia);
    reduceSuperelements(spec);  // Craig-Bampton reduction or HDF5 data, at load time
    applyBalances(spec);        // counterweights from the rest of the model (needs the superelements' mass)
    return spec;
}

namespace {
/// Model files may be gzip-compressed (*.gz), as third-party URDFs often are.
std::string readModelText(const std::string& path) {
    if (path.size() < 3 || path.compare(path.size() - 3, 3, ".gz") != 0) return readInputFile(path);
    checkInputFile(path);  // same errors as plain files: no such file, not a regular file, too large
    gzFile gz = gzopen(path.c_str(), "rb");
    if (!gz) throw InputError(path, "", "cannot open gzip file");
    std::string text;
    char buf[65536];
    int n;
    while ((n = gzread(gz, buf, sizeof buf)) > 0) {
        if (text.size() + static_cast<std::size_t>(n) > kMaxInputFileBytes) {
            gzclose(gz);
            throw InputError(path, "", "decompresses to more than " + describeByteSize(kMaxInputFileBytes) +
                                           ", the limit of a model file");
        }
        text.append(buf, static_cast<std::size_t>(n));
    }
    int err = 0;
    const char* msg = gzerror(gz, &err);
    std::string why = err < 0 ? msg : "";
    gzclose(gz);
    if (n < 0 || err < 0) throw InputError(path, "", "corrupt gzip data: " + why);
    return text;
}
}  // namespace

ModelSpec loadModelSpec(const std::string& path, const ParseOptions& options) {
    std::string text = readModelText(path);
    fs::path dir = fs::path(path).parent_path();
    return loadModelSpecFromString(text, path, dir.empty() ? "." : dir.string(), options);
}

ModelSpec loadModel(const std::string& path, const std::vector<std::string>& overrides, const std::string& origin,
                    ParseOptions options) {
    for (std::size_t i = 0; i < overrides.size(); ++i)
        options.overrides.push_back(
            parseOverride(overrides[i], overrides.size() == 1 ? origin : origin + "[" + std::to_string(i) + "]"));
    return loadModelSpec(path, options);
}

}  // namespace boresight::model
