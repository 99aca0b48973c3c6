#include "src/common/yaml_json.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>

#include "src/common/number.hpp"

namespace boresight {
namespace {

nlohmann::json canonicalScalar(const YAML::Node& n) {
    const std::string& s = n.Scalar();
    if (n.Tag() == "!") return s;  // quoted: always text
    if (s.empty() || s == "~" || s == "null" || s == "Null" || s == "NULL") return nullptr;
    std::string lower = s;
    std::transform(lower.begin(), lower.end(), lower.begin(), ::tolower);
    if (lower == "true" || lower == "yes" || lower == "on") return true;
    if (lower == "false" || lower == "no" || lower == "off") return false;
    double v = 0;
    // A number too large for a double stays text: the typed check that reads
    // it (YamlNode::asDouble) then names it.
    if (parseDecimal(s, v) == NumberText::Finite) return canonicalNumber(v);
    return s;
}

void emitNode(YAML::Emitter& e, const YAML::Node& n) {
    switch (n.Type()) {
        case YAML::NodeType::Map:
            e << YAML::BeginMap;
            for (const auto& kv : n) {
                e << YAML::Key << kv.first.Scalar() << YAML::Value;
                emitNode(e, kv.second);
            }
            e << YAML::EndMap;
            break;
        case YAML::NodeType::Sequence:
            e << YAML::BeginSeq;
            for (const auto& v : n) emitNode(e, v);
            e << YAML::EndSeq;
            break;
        case YAML::NodeType::Scalar:
            if (n.Tag() == "!") e << YAML::DoubleQuoted << n.Scalar();
            else e << n.Scalar();
            break;
        default:
            e << YAML::Null;
    }
}

}  // namespace

nlohmann::json canonicalNumber(double v) {
    if (v == 0) return 0;  // also -0
    if (std::floor(v) == v && std::fabs(v) < 1e15) return static_cast<long long>(v);
    return v;
}

nlohmann::json canonicalJson(const YAML::Node& node) {
    if (!node) return nullptr;
    switch (node.Type()) {
        case YAML::NodeType::Map: {
            nlohmann::json o = nlohmann::json::object();
            for (const auto& kv : node) o[kv.first.Scalar()] = canonicalJson(kv.second);
            return o;
        }
        case YAML::NodeType::Sequence: {
            nlohmann::json a = nlohmann::json::array();
            for (const auto& v : node) a.push_back(canonicalJson(v));
            return a;
        }
        case YAML::NodeType::Scalar: return canonicalScalar(node);
        default: return nullptr;
    }
}

std::string emitYaml(const YAML::Node& node) {
    YAML::Emitter e;
    e.SetIndent(2);
    emitNode(e, node);
    return std::string(e.c_str()) + "\n";
}

}  // namespace boresight
