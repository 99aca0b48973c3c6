#include "controllers/control_overrides.hpp"

#include <cctype>
#include <functional>

#include "src/common/error.hpp"
#include "src/common/format.hpp"
#include "src/common/number.hpp"
#include "src/common/yaml_util.hpp"

namespace boresight::control {
namespace {

std::string trim(const std::string& s) {
    const std::size_t a = s.find_first_not_of(" \t");
    if (a == std::string::npos) return "";
    const std::size_t b = s.find_last_not_of(" \t");
    return s.substr(a, b - a + 1);
}

bool isIndex(const std::string& s) {
    if (s.empty() || s.size() > 9) return false;
    for (char ch : s)
        if (!std::isdigit(static_cast<unsigned char>(ch))) return false;
    return true;
}

}  // namespace

std::vector<std::string> splitControlKeyPath(const std::string& given, const std::string& origin) {
    // filters[0] as the controller file's messages write it is filters.0.
    std::string path;
    for (std::size_t i = 0; i < given.size(); ++i) {
        if (given[i] == '[') path += '.';
        else if (given[i] != ']' || (i + 1 < given.size() && given[i + 1] != '.')) path += given[i];
    }
    if (path.empty())
        throw InputError(origin, "", "empty controller key path; expected e.g. axes.el.position.kp");
    std::vector<std::string> parts;
    std::size_t start = 0;
    while (true) {
        const std::size_t dot = path.find('.', start);
        const std::string part = path.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
        if (part.empty())
            throw InputError(origin, "'" + given + "'",
                             "not a controller key path (an empty part between dots); expected e.g. "
                             "axes.el.position.kp");
        parts.push_back(part);
        if (dot == std::string::npos) break;
        start = dot + 1;
    }
    return parts;
}

void applyControlOverrides(YAML::Node root, const std::vector<std::string>& overrides, const std::string& file,
                           const std::string& origin) {
    for (const std::string& ov : overrides) {
        const std::string where = "'" + ov + "'";
        const std::size_t eq = ov.find('=');
        if (eq == std::string::npos)
            throw InputError(origin, where, "expected KEYPATH=VALUE or KEYPATH*=FACTOR, e.g. axes.el.position.kp*=1.1");
        const bool scale = eq > 0 && ov[eq - 1] == '*';
        const std::string path = trim(ov.substr(0, scale ? eq - 1 : eq));
        const std::string text = trim(ov.substr(eq + 1));
        const std::vector<std::string> parts = splitControlKeyPath(path, origin);
        double value = 0;
        if (parseDecimal(text, value) != NumberText::Finite)
            throw InputError(origin, where, "the " + std::string(scale ? "factor" : "value") + " '" + text +
                                                "' is not a (finite, decimal) number");
        int matched = 0;
        std::function<void(YAML::Node, std::size_t, const std::string&)> walk = [&](YAML::Node n, std::size_t i,
                                                                                   const std::string& at) {
            if (i == parts.size()) {
                if (!n.IsScalar())
                    throw InputError(origin, where,
                                     "'" + at + "' of the controller file " + file +
                                         " is a section or a list, not a value");
                double v = value;
                if (scale) {
                    double old = 0;
                    if (parseDecimal(trim(n.Scalar()), old) != NumberText::Finite)
                        throw InputError(origin, where,
                                         "'" + at + "' of the controller file " + file + " is '" + n.Scalar() +
                                             "', not a number to scale");
                    v = old * value;
                }
                n = formatShortest(v);
                ++matched;
                return;
            }
            const std::string& p = parts[i];
            const std::string sep = at.empty() ? "" : ".";
            if (n.IsMap()) {
                if (p == "*") {
                    for (auto kv : n) walk(kv.second, i + 1, at + sep + kv.first.Scalar());
                } else if (static_cast<const YAML::Node&>(n)[p]) {   // const: a lookup adds no key
                    walk(n[p], i + 1, at + sep + p);
                }
            } else if (n.IsSequence()) {
                if (p == "*") {
                    for (std::size_t k = 0; k < n.size(); ++k) walk(n[k], i + 1, at + sep + std::to_string(k));
                } else if (isIndex(p) && std::stoul(p) < n.size()) {
                    walk(n[std::stoul(p)], i + 1, at + sep + p);
                }
            }
        };
        walk(root, 0, "");
        if (matched == 0)
            throw InputError(origin, where,
                             "the key path '" + path + "' matches nothing in the controller file " + file +
                                 " (keys as in its messages, e.g. axes.el.position.kp; a list item by its "
                                 "index, e.g. axes.el.filters.0.frequency_hz)");
    }
}

ControlConfig loadControlConfig(const std::string& path, const std::vector<std::string>& overrides,
                                const std::string& origin) {
    if (overrides.empty()) return loadControlConfig(path);
    const YamlNode file = YamlNode::loadFile(path);
    YAML::Node root = YAML::Clone(file.raw());
    applyControlOverrides(root, overrides, path, origin);
    return parseControlConfig(YamlNode(root, file.file(), ""));
}

}  // namespace boresight::control
