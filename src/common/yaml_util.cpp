#include "src/common/yaml_util.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "src/common/format.hpp"
#include "src/common/atomic_file.hpp"
#include "src/common/error.hpp"
#include "src/common/input_file.hpp"
#include "src/common/number.hpp"

namespace boresight {

YamlNode YamlNode::loadFile(const std::filesystem::path& path) {
    std::string text = readFile(path);
    return loadString(text, path.string());
}

namespace {

/// Limits of a YAML document with its aliases expanded (docs/reliability.md).
constexpr std::size_t kMaxYamlNodes = 2000000;
constexpr std::size_t kMaxYamlScalarBytes = std::size_t(256) << 20;

/// yaml-cpp shares an aliased node instead of copying it, so a few lines of
/// anchors and aliases can stand for billions of nodes that every later walk
/// (conversion to JSON, cloning, emitting) would visit. Count the nodes and
/// scalar bytes as those walks see them, aliases expanded, and stop at the
/// limits before any of them runs.
void checkExpandedSize(const YAML::Node& root, const std::string& label) {
    std::size_t nodes = 0, bytes = 0;
    std::vector<YAML::Node> stack{root};
    while (!stack.empty()) {
        YAML::Node n = stack.back();
        stack.pop_back();
        if (++nodes > kMaxYamlNodes)
            throw InputError(label, "line " + std::to_string(n.Mark().line + 1),
                             "the document expands to more than " + std::to_string(kMaxYamlNodes) +
                                 " nodes (aliases counted as copies); a YAML alias bomb?");
        switch (n.Type()) {
            case YAML::NodeType::Scalar:
                // Escapes can make invalid text of valid input ("\uD800", a lone surrogate).
                try {
                    checkUtf8(n.Scalar(), label);
                } catch (const InputError& e) {
                    throw InputError(label, "line " + std::to_string(n.Mark().line + 1),
                                     "a text value decodes to invalid text (" + e.reason() + ")");
                }
                bytes += n.Scalar().size();
                if (bytes > kMaxYamlScalarBytes)
                    throw InputError(label, "line " + std::to_string(n.Mark().line + 1),
                                     "the document expands to more than " + describeByteSize(kMaxYamlScalarBytes) +
                                         " of text (aliases counted as copies)");
                break;
            case YAML::NodeType::Sequence:
                for (const auto& c : n) stack.push_back(c);
                break;
            case YAML::NodeType::Map:
                for (const auto& kv : n) {
                    stack.push_back(kv.first);
                    stack.push_back(kv.second);
                }
                break;
            default: break;
        }
    }
}

}  // namespace

YamlNode YamlNode::loadString(const std::string& text, const std::string& label) {
    checkUtf8(text, label);
    try {
        YAML::Node root = YAML::Load(text);
        if (!root || root.IsNull()) throw InputError(label, "", "the file is empty");
        checkExpandedSize(root, label);
        return YamlNode(root, label, "");
    } catch (const YAML::Exception& e) {
        std::string where = e.mark.is_null() ? "" : "line " + std::to_string(e.mark.line + 1);
        throw InputError(label, where, "YAML syntax error: " + e.msg);
    }
}

YamlNode::YamlNode(YAML::Node node, std::string file, std::string keyPath)
    : node_(std::move(node)), file_(std::move(file)), path_(std::move(keyPath)) {}

int YamlNode::line() const {
    if (!node_) return 0;
    YAML::Mark m = node_.Mark();
    return m.is_null() ? 0 : m.line + 1;
}

std::string YamlNode::where() const {
    std::string s = path_.empty() ? std::string("top level") : "key '" + path_ + "'";
    int l = line();
    if (l > 0) s += " (line " + std::to_string(l) + ")";
    return s;
}

void YamlNode::fail(const std::string& reason) const { throw InputError(file_, where(), reason); }

std::string YamlNode::childPath(const std::string& key) const {
    return path_.empty() ? key : path_ + "." + key;
}

bool YamlNode::has(const std::string& key) const {
    return node_.IsMap() && node_[key] && !node_[key].IsNull();
}

YamlNode YamlNode::at(const std::string& key) const {
    if (!node_.IsMap()) fail("expected a mapping with key '" + key + "'");
    YAML::Node child = node_[key];
    if (!child || child.IsNull()) fail("missing required key '" + key + "'");
    return YamlNode(child, file_, childPath(key));
}

std::optional<YamlNode> YamlNode::find(const std::string& key) const {
    if (!has(key)) return std::nullopt;
    return YamlNode(node_[key], file_, childPath(key));
}

YamlNode YamlNode::operator[](std::size_t i) const {
    if (!node_.IsSequence()) fail("expected a list");
    if (i >= node_.size()) fail("index " + std::to_string(i) + " out of range");
    return YamlNode(node_[i], file_, path_ + "[" + std::to_string(i) + "]");
}

std::vector<std::string> YamlNode::keys() const {
    std::vector<std::string> k;
    if (!node_.IsMap()) return k;
    for (const auto& kv : node_) {
        if (!kv.first.IsScalar()) YamlNode(kv.first, file_, path_).fail("a key must be text, not a list or a mapping");
        k.push_back(kv.first.Scalar());
    }
    return k;
}

double YamlNode::asDouble() const {
    if (!node_.IsScalar()) fail("expected a number");
    const std::string& s = node_.Scalar();
    double v = 0;
    switch (parseDecimal(s, v)) {
        case NumberText::Finite: return v;
        case NumberText::OutOfRange: fail("the number " + quoteForMessage(s) + " is too large for a double");
        case NumberText::NotNumber: break;
    }
    fail("expected a number, got " + quoteForMessage(s));
}

long long YamlNode::asInt() const {
    if (!node_.IsScalar()) fail("expected an integer");
    const std::string& s = node_.Scalar();
    // [+-]? digits, at most 18 of them (every such value fits a long long).
    std::size_t i = (!s.empty() && (s[0] == '+' || s[0] == '-')) ? 1 : 0;
    const std::size_t digits = s.size() - i;
    bool ok = digits >= 1 && digits <= 18;
    long long v = 0;
    for (; ok && i < s.size(); ++i) {
        ok = s[i] >= '0' && s[i] <= '9';
        v = 10 * v + (s[i] - '0');
    }
    if (!ok) fail("expected an integer (at most 18 digits), got " + quoteForMessage(s));
    return s[0] == '-' ? -v : v;
}

bool YamlNode::asBool() const {
    if (!node_.IsScalar()) fail("expected true or false");
    std::string s = node_.Scalar();
    std::transform(s.begin(), s.end(), s.begin(), ::tolower);
    if (s == "true" || s == "yes" || s == "on") return true;
    if (s == "false" || s == "no" || s == "off") return false;
    fail("expected true or false, got " + quoteForMessage(node_.Scalar()));
}

std::string YamlNode::asString() const {
    if (!node_.IsScalar()) fail("expected a text value");
    return node_.Scalar();
}

std::vector<double> YamlNode::asDoubleList() const {
    std::vector<double> v;
    if (node_.IsScalar()) {
        v.push_back(asDouble());
        return v;
    }
    if (!node_.IsSequence()) fail("expected a list of numbers");
    for (std::size_t i = 0; i < node_.size(); ++i) v.push_back((*this)[i].asDouble());
    return v;
}

double YamlNode::getDouble(const std::string& key) const { return at(key).asDouble(); }
double YamlNode::getDouble(const std::string& key, double fallback) const {
    auto n = find(key);
    return n ? n->asDouble() : fallback;
}

namespace {
std::string fmt(double v) { return formatGeneral(v); }
}  // namespace

double YamlNode::getDoubleIn(const std::string& key, double lo, double hi) const {
    YamlNode n = at(key);
    double v = n.asDouble();
    if (v < lo || v > hi) {
        std::string range = std::isinf(hi) ? ">= " + fmt(lo) : "in [" + fmt(lo) + ", " + fmt(hi) + "]";
        n.fail("must be " + range + " (got " + fmt(v) + ")");
    }
    return v;
}

double YamlNode::getDoubleIn(const std::string& key, double fallback, double lo, double hi) const {
    if (!has(key)) return fallback;
    return getDoubleIn(key, lo, hi);
}

long long YamlNode::getInt(const std::string& key) const { return at(key).asInt(); }
long long YamlNode::getInt(const std::string& key, long long fallback) const {
    auto n = find(key);
    return n ? n->asInt() : fallback;
}
bool YamlNode::getBool(const std::string& key, bool fallback) const {
    auto n = find(key);
    return n ? n->asBool() : fallback;
}
std::string YamlNode::getString(const std::string& key) const { return at(key).asString(); }
std::string YamlNode::getString(const std::string& key, const std::string& fallback) const {
    auto n = find(key);
    return n ? n->asString() : fallback;
}

void YamlNode::rejectUnknownKeys(const std::vector<std::string>& allowed) const {
    if (!node_.IsMap()) return;
    for (const auto& kv : node_) {
        if (!kv.first.IsScalar()) YamlNode(kv.first, file_, path_).fail("a key must be text, not a list or a mapping");
        std::string k = kv.first.Scalar();
        if (std::find(allowed.begin(), allowed.end(), k) == allowed.end()) {
            std::string list;
            for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
            YamlNode(kv.first, file_, childPath(k)).fail("unknown key '" + k + "' (allowed: " + list + ")");
        }
    }
}

}  // namespace boresight
