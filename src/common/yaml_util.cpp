#include "src/common/yaml_util.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "src/common/format.hpp"
#include "src/common/atomic_file.hpp"
#include "src/common/error.hpp"

namespace boresight {

YamlNode YamlNode::loadFile(const std::filesystem::path& path) {
    std::string text = readFile(path);
    return loadString(text, path.string());
}

YamlNode YamlNode::loadString(const std::string& text, const std::string& label) {
    try {
        YAML::Node root = YAML::Load(text);
        if (!root || root.IsNull()) throw InputError(label, "", "the file is empty");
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
    for (const auto& kv : node_) k.push_back(kv.first.as<std::string>());
    return k;
}

double YamlNode::asDouble() const {
    if (!node_.IsScalar()) fail("expected a number");
    const std::string s = node_.Scalar();
    try {
        std::size_t used = 0;
        double v = std::stod(s, &used);
        if (used != s.size() || !std::isfinite(v)) throw std::invalid_argument(s);
        return v;
    } catch (const std::exception&) {
        fail("expected a number, got '" + s + "'");
    }
}

long long YamlNode::asInt() const {
    if (!node_.IsScalar()) fail("expected an integer");
    const std::string s = node_.Scalar();
    try {
        std::size_t used = 0;
        long long v = std::stoll(s, &used);
        if (used != s.size()) throw std::invalid_argument(s);
        return v;
    } catch (const std::exception&) {
        fail("expected an integer, got '" + s + "'");
    }
}

bool YamlNode::asBool() const {
    if (!node_.IsScalar()) fail("expected true or false");
    std::string s = node_.Scalar();
    std::transform(s.begin(), s.end(), s.begin(), ::tolower);
    if (s == "true" || s == "yes" || s == "on") return true;
    if (s == "false" || s == "no" || s == "off") return false;
    fail("expected true or false, got '" + node_.Scalar() + "'");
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
        std::string k = kv.first.as<std::string>();
        if (std::find(allowed.begin(), allowed.end(), k) == allowed.end()) {
            std::string list;
            for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
            YamlNode(kv.first, file_, childPath(k)).fail("unknown key '" + k + "' (allowed: " + list + ")");
        }
    }
}

}  // namespace boresight
