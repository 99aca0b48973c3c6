#include "src/campaign/sweep.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>

#include "src/common/atomic_file.hpp"
#include "src/common/error.hpp"
#include "src/common/format.hpp"
#include "src/common/yaml_json.hpp"
#include "controllers/control_config.hpp"
#include "src/model/parser.hpp"
#include "src/scan/scan_spec.hpp"
#include "src/sim/case_keys.hpp"
#include "src/sim/prepare.hpp"
#include "src/sim/scan_case.hpp"
#include "wind/wind_case.hpp"

namespace fs = std::filesystem;

namespace boresight::campaign {
namespace {

constexpr std::size_t kMaxAxisValues = 100000;
constexpr std::size_t kMaxCases = 1000000;
constexpr std::size_t kMaxNameLength = 120;
constexpr std::size_t kMaxExpandedBytes = std::size_t(256) << 20;  // all expanded case texts together

// --- names and paths ---------------------------------------------------------------

/// A number formatted the way it appears in labels and generated YAML.
std::string formatNumber(double v) {
    return canonicalNumber(std::strtod(formatGeneral(v, 12).c_str(), nullptr)).dump();
}

/// Text of a value in a name: numbers as JSON numbers, booleans on/off.
std::string valueText(const nlohmann::json& j) {
    if (j.is_string()) return j.get<std::string>();
    if (j.is_boolean()) return j.get<bool>() ? "on" : "off";
    if (j.is_null()) return "none";
    return j.dump();
}

std::string sanitizeName(const std::string& s) {
    std::string out;
    for (char ch : s) {
        const bool ok = std::isalnum(static_cast<unsigned char>(ch)) || ch == '.' || ch == '_' || ch == '+' || ch == '-';
        out += ok ? ch : '_';
    }
    if (out.size() > kMaxNameLength) out.resize(kMaxNameLength);
    return out;
}

std::vector<std::string> splitPath(const std::string& p) {
    std::vector<std::string> segs;
    std::size_t start = 0;
    while (true) {
        std::size_t dot = p.find('.', start);
        segs.push_back(p.substr(start, dot == std::string::npos ? std::string::npos : dot - start));
        if (dot == std::string::npos) break;
        start = dot + 1;
    }
    return segs;
}

bool isIndex(const std::string& s) {
    return !s.empty() && s.size() < 7 && std::all_of(s.begin(), s.end(), ::isdigit);
}

std::string joinList(const std::vector<std::string>& v) {
    std::string s;
    for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
    return s;
}

// --- case key paths ------------------------------------------------------------

/// Case keys a sweep axis may set: the case-key schema (src/sim/case_keys.hpp)
/// without `name` and `overrides`, which have their own mechanisms.
std::vector<std::string> sweepCaseKeys() {
    std::vector<std::string> out;
    for (const std::string& k : sim::caseKeyNames())
        if (k != "name" && k != "overrides") out.push_back(k);
    return out;
}

/// Throws (at `where`) unless `path` addresses a case key the runner knows.
/// wind.* and scan.* are open: their keys belong to the wind and scan
/// modules and are checked when each case is validated.
void checkCasePath(const std::string& path, const YamlNode& where) {
    const std::vector<std::string> s = splitPath(path);
    for (const auto& seg : s)
        if (seg.empty()) where.fail("'" + path + "' is not a valid key path (empty part between dots)");
    const std::string& top = s[0];
    if (top == "name")
        where.fail("the case name is generated from the parameters; set the template with 'case_name'");
    if (top == "overrides")
        where.fail("model overrides are varied by an override axis: NAME: {override: \"ELEMENT[NAME]/...@ATTR={value}\", "
                   "values: [...]} or NAME: {overrides: [[...], [...]]}");
    const sim::CaseKey* key = sim::findCaseKey(top);
    if (!key) where.fail("unknown case key '" + top + "' in '" + path + "' (case keys: " + joinList(sweepCaseKeys()) + ")");
    switch (key->kind) {
        case sim::CaseKeyKind::Open: return;
        case sim::CaseKeyKind::Section:
            if (s.size() > 2) where.fail("'" + path + "': '" + top + "." + s[1] + "' is a value, not a mapping");
            if (s.size() == 2 && std::find(key->keys.begin(), key->keys.end(), s[1]) == key->keys.end())
                where.fail("unknown key '" + s[1] + "' in '" + path + "' (keys of '" + top + "': " + joinList(key->keys) +
                           ")");
            return;
        case sim::CaseKeyKind::Entries: {
            const std::vector<std::string> entryKeys = sim::allExcitationKeys();
            if (s.size() >= 2 && !isIndex(s[1]))
                where.fail("'" + path + "': excitation entries are addressed by index, e.g. excitation.0.amplitude_arcsec");
            if (s.size() == 3 && std::find(entryKeys.begin(), entryKeys.end(), s[2]) == entryKeys.end())
                where.fail("unknown excitation key '" + s[2] + "' in '" + path + "' (" + joinList(entryKeys) + ")");
            if (s.size() > 3) where.fail("'" + path + "' is too deep for an excitation entry");
            return;
        }
        case sim::CaseKeyKind::Value: break;
    }
    if (s.size() > 1) where.fail("'" + path + "': '" + top + "' is a value, not a mapping");
}

/// Set `value` at `segs[i..]` under `node`, creating mappings on the way.
void setAt(YAML::Node node, const std::vector<std::string>& segs, std::size_t i, const YAML::Node& value,
           const std::string& path, const YamlNode& where) {
    const std::string& seg = segs[i];
    const bool last = i + 1 == segs.size();
    if (node.IsSequence()) {
        if (!isIndex(seg)) where.fail("'" + path + "': '" + seg + "' addresses a list; use an index");
        const std::size_t k = std::stoul(seg);
        if (k >= node.size())
            where.fail("'" + path + "': index " + seg + " but the base case's list has " + std::to_string(node.size()) +
                       " entries");
        if (last) node[k] = YAML::Clone(value);
        else setAt(node[k], segs, i + 1, value, path, where);
        return;
    }
    if (!node.IsMap() && !node.IsNull())
        where.fail("'" + path + "': the base case has a value where '" + seg + "' needs a mapping");
    if (last) {
        node[seg] = YAML::Clone(value);
        return;
    }
    if (!node[seg] || node[seg].IsNull()) {
        if (isIndex(segs[i + 1]))
            where.fail("'" + path + "': the base case has no list '" + seg + "' to index");
        node[seg] = YAML::Node(YAML::NodeType::Map);
    }
    setAt(node[seg], segs, i + 1, value, path, where);
}

// --- axes ---------------------------------------------------------------------------

/// Short prefix of a key path in default labels.
std::string shortKey(const std::string& path) {
    static const std::map<std::string, std::string> known = {
        {"pose.elevation_deg", "el"},  {"pose.azimuth_deg", "az"},   {"wind.speed_ms", "v"},
        {"wind.angle_of_attack_deg", "aoa"}, {"duration_s", "T"},    {"settling_s", "settle"},
        {"scan.feedforward", "ff"},    {"scan.pattern", ""},          {"wind.spectrum", ""},
        {"wind.source", ""},           {"integrator.method", ""},     {"type", ""},
        {"integrator.accuracy", "acc"}, {"integrator.max_step_s", "hmax"}, {"seed", "seed"},
        {"wind.seed", "seed"}};
    auto it = known.find(path);
    if (it != known.end()) return it->second;
    std::string last = splitPath(path).back();
    for (const char* suffix : {"_deg_s2", "_deg_s", "_deg", "_ms", "_m_s", "_arcsec", "_hz", "_nm", "_s", "_m"}) {
        const std::string sx = suffix;
        if (last.size() > sx.size() && last.compare(last.size() - sx.size(), sx.size(), sx) == 0) {
            last.resize(last.size() - sx.size());
            break;
        }
    }
    return last;
}

struct Assignment {
    bool isOverride = false;
    std::string path;                    // case key path (set)
    std::vector<std::string> overrides;  // override strings (append)
    YAML::Node value;
    YamlNode where{YAML::Node(), "", ""};  // for errors
};

/// One value of one dimension of the product: what it sets, its parameters and label.
struct Point {
    std::vector<Assignment> assigns;
    std::vector<std::pair<std::string, nlohmann::json>> params;
    std::vector<std::string> labels;
    std::map<std::string, std::string> placeholders;  // axis key -> value text
    std::string origin;                               // for duplicate messages
};

struct AxisDef {
    std::string key;
    bool isOverride = false;
    std::vector<Point> points;
    YamlNode node{YAML::Node(), "", ""};
};

/// Expand a range mapping {start, stop, step} or {start, stop, count}.
std::vector<YAML::Node> expandRange(const YamlNode& r) {
    r.rejectUnknownKeys({"start", "stop", "step", "count", "label", "labels"});
    const double start = r.getDouble("start"), stop = r.getDouble("stop");
    std::vector<YAML::Node> out;
    if (r.has("step") == r.has("count")) r.fail("a range needs 'step' or 'count' (one of them)");
    if (r.has("count")) {
        const long long n = r.getInt("count");
        if (n < 1) r.at("count").fail("count must be >= 1");
        if (static_cast<std::size_t>(n) > kMaxAxisValues) r.at("count").fail("more than 100000 values");
        if (n == 1 && start != stop) r.at("count").fail("count 1 needs start == stop");
        for (long long i = 0; i < n; ++i) {
            const double v = n == 1 ? start : start + (stop - start) * static_cast<double>(i) / static_cast<double>(n - 1);
            out.emplace_back(formatNumber(v));
        }
        return out;
    }
    const double step = r.getDouble("step");
    if (step == 0) r.at("step").fail("step must not be zero");
    const double span = (stop - start) / step;
    if (span < -1e-9)
        r.at("step").fail("the range runs from " + formatNumber(start) + " away from " + formatNumber(stop) +
                          " (step " + formatNumber(step) + " has the wrong sign)");
    const double n = std::floor(span + 1e-9) + 1;
    if (n > static_cast<double>(kMaxAxisValues)) r.fail("the range has more than 100000 values");
    for (long long i = 0; i < static_cast<long long>(n); ++i) out.emplace_back(formatNumber(start + static_cast<double>(i) * step));
    return out;
}

bool isRangeMap(const YamlNode& n) { return n.isMap() && n.has("start"); }

/// Values of an axis: a list (entries may be ranges), a range, or {values: [...]}.
std::vector<std::pair<YAML::Node, YamlNode>> axisValues(const YamlNode& spec) {
    std::vector<std::pair<YAML::Node, YamlNode>> vals;
    auto addList = [&](const YamlNode& list) {
        if (!list.isSequence()) list.fail("expected a list of values");
        for (std::size_t i = 0; i < list.size(); ++i) {
            YamlNode item = list[i];
            if (isRangeMap(item)) {
                for (auto& v : expandRange(item)) vals.emplace_back(v, item);
            } else {
                vals.emplace_back(item.raw(), item);
            }
        }
    };
    if (spec.isSequence()) addList(spec);
    else if (isRangeMap(spec)) {
        for (auto& v : expandRange(spec)) vals.emplace_back(v, spec);
    } else if (spec.isMap() && spec.has("values")) {
        addList(spec.at("values"));
    } else if (spec.isMap() && spec.raw()["values"]) {
        spec.fail("empty axis: 'values' has no values");
    } else {
        spec.fail("expected a list of values, a range {start, stop, step}, {values: [...]}, or an override axis "
                  "{override: TEMPLATE, values: [...]} / {overrides: [...]}");
    }
    if (vals.empty()) spec.fail("empty axis: no values");
    if (vals.size() > kMaxAxisValues) spec.fail("more than 100000 values");
    return vals;
}

std::string applyLabelTemplate(const std::string& tmpl, const std::string& value) {
    std::string out = tmpl;
    for (std::size_t p; (p = out.find("{value}")) != std::string::npos;) out.replace(p, 7, value);
    return out;
}

AxisDef parseAxis(const std::string& key, const YamlNode& spec) {
    AxisDef ax;
    ax.key = key;
    ax.node = spec;
    std::string labelTmpl;
    std::vector<std::string> labels;
    if (spec.isMap()) {
        if (auto l = spec.find("label")) {
            labelTmpl = l->asString();
            if (labelTmpl.find("{value}") == std::string::npos)
                l->fail("a label template needs '{value}', e.g. \"el{value}\"");
        }
        if (auto ls = spec.find("labels")) {
            if (!ls->isSequence()) ls->fail("expected a list of labels, one per value");
            for (std::size_t i = 0; i < ls->size(); ++i) labels.push_back((*ls)[i].asString());
        }
    }
    const bool overrideTemplate = spec.isMap() && spec.has("override");
    const bool overrideList = spec.isMap() && spec.has("overrides");
    ax.isOverride = overrideTemplate || overrideList;
    if (overrideTemplate && overrideList) spec.fail("an override axis has either 'override' (a template) or 'overrides'");

    std::vector<std::pair<YAML::Node, YamlNode>> vals;
    std::string tmpl;
    if (overrideTemplate) {
        spec.rejectUnknownKeys({"override", "values", "start", "stop", "step", "count", "label", "labels"});
        tmpl = spec.getString("override");
        if (tmpl.find("{value}") == std::string::npos)
            spec.at("override").fail("the override template needs '{value}', e.g. \"bs:beam[leg_*]/section@iz={value}\"");
        if (spec.has("values")) {
            vals = axisValues(spec);
        } else if (spec.has("start")) {
            YAML::Node r;
            for (const char* k : {"start", "stop", "step", "count"})
                if (spec.has(k)) r[k] = spec.at(k).raw();
            for (auto& v : expandRange(YamlNode(r, spec.file(), spec.keyPath()))) vals.emplace_back(v, spec);
        } else {
            spec.fail("an override axis needs 'values' or a range (start, stop, step)");
        }
        for (const auto& [v, where] : vals)
            if (!v.IsScalar()) where.fail("override values must be numbers or text");
    } else if (overrideList) {
        spec.rejectUnknownKeys({"overrides", "label", "labels"});
        YamlNode list = spec.at("overrides");
        if (!list.isSequence()) list.fail("expected a list of variants: each an override string or a list of them");
        if (list.size() == 0) list.fail("empty axis: no values");
        for (std::size_t i = 0; i < list.size(); ++i) vals.emplace_back(list[i].raw(), list[i]);
    } else {
        checkCasePath(key, spec);
        if (spec.isMap() && !spec.raw()["values"] && !spec.raw()["start"])
            spec.fail("expected a list of values, a range {start, stop, step}, {values: [...]}, or an override axis "
                      "{override: TEMPLATE, values: [...]} / {overrides: [...]} (a mapping value for '" + key +
                      "' goes inside a list: [{...}, {...}])");
        if (spec.isMap()) spec.rejectUnknownKeys({"values", "start", "stop", "step", "count", "label", "labels"});
        vals = axisValues(spec);
    }
    if (!labels.empty() && labels.size() != vals.size())
        spec.at("labels").fail("has " + std::to_string(labels.size()) + " labels for " + std::to_string(vals.size()) +
                               " values");

    std::map<std::string, std::size_t> seen;
    const std::string sk = ax.isOverride ? key : shortKey(key);
    for (std::size_t i = 0; i < vals.size(); ++i) {
        const auto& [v, where] = vals[i];
        Point p;
        Assignment a;
        a.where = where;
        nlohmann::json paramValue;
        std::string text;
        if (overrideTemplate) {
            paramValue = canonicalJson(v);
            text = v.Scalar();
            a.isOverride = true;
            a.overrides.push_back(applyLabelTemplate(tmpl, v.Scalar()));
        } else if (overrideList) {
            a.isOverride = true;
            YamlNode item(v, where.file(), where.keyPath());
            if (item.isScalar()) a.overrides.push_back(item.asString());
            else if (item.isSequence())
                for (std::size_t k = 0; k < item.size(); ++k) a.overrides.push_back(item[k].asString());
            else if (!item.isNull()) item.fail("expected an override string or a list of them");
            paramValue = a.overrides;
            text = a.overrides.empty() ? "none" : std::to_string(i + 1);
        } else {
            a.path = key;
            a.value = v;
            paramValue = canonicalJson(v);
            text = (v.IsScalar() || v.IsNull()) ? valueText(paramValue) : std::to_string(i + 1);
        }
        const std::string dupKey = paramValue.dump();
        auto [it, fresh] = seen.emplace(dupKey, i);
        if (!fresh)
            where.fail("duplicate value " + dupKey + " in axis '" + key + "' (values " + std::to_string(it->second + 1) +
                       " and " + std::to_string(i + 1) + " are the same)");
        p.assigns.push_back(a);
        p.params.emplace_back(key, paramValue);
        std::string label;
        if (!labels.empty()) label = labels[i];
        else if (!labelTmpl.empty()) label = applyLabelTemplate(labelTmpl, text);
        else if (paramValue.is_boolean()) label = (sk.empty() ? key : sk) + (paramValue.get<bool>() ? "-on" : "-off");
        else label = sk + text;
        p.labels.push_back(label);
        p.placeholders[key] = text;
        p.origin = "axis '" + key + "' value " + std::to_string(i + 1);
        ax.points.push_back(std::move(p));
    }
    return ax;
}

/// The explicit `cases:` list as one dimension.
std::vector<Point> parseExplicitCases(const YamlNode& list) {
    if (!list.isSequence()) list.fail("expected a list of cases, each a mapping of key paths to values");
    if (list.size() == 0) list.fail("empty list of cases");
    std::vector<Point> pts;
    for (std::size_t i = 0; i < list.size(); ++i) {
        YamlNode entry = list[i];
        if (!entry.isMap() || entry.size() == 0) entry.fail("expected a mapping of key paths to values");
        Point p;
        std::string customLabel;
        for (const std::string& key : entry.keys()) {
            YamlNode v = entry.at(key);
            if (key == "label") {
                customLabel = v.asString();
                continue;
            }
            Assignment a;
            a.where = v;
            if (key == "overrides") {
                a.isOverride = true;
                if (v.isScalar()) a.overrides.push_back(v.asString());
                else if (v.isSequence())
                    for (std::size_t k = 0; k < v.size(); ++k) a.overrides.push_back(v[k].asString());
                else v.fail("expected an override string or a list of them");
                p.params.emplace_back("overrides", a.overrides);
                p.labels.push_back("ov" + std::to_string(i + 1));
            } else {
                checkCasePath(key, v);
                a.path = key;
                a.value = v.raw();
                nlohmann::json pv = canonicalJson(v.raw());
                p.params.emplace_back(key, pv);
                const std::string text = v.isScalar() ? valueText(pv) : std::to_string(i + 1);
                const std::string sk = shortKey(key);
                p.labels.push_back(pv.is_boolean() ? (sk.empty() ? key : sk) + (pv.get<bool>() ? "-on" : "-off")
                                                   : sk + text);
                p.placeholders[key] = text;
            }
            p.assigns.push_back(a);
        }
        if (!customLabel.empty()) p.labels = {customLabel};
        p.origin = "cases[" + std::to_string(i) + "]";
        pts.push_back(std::move(p));
    }
    return pts;
}

// --- base cases --------------------------------------------------------------------

YAML::Node mergeNodes(const YAML::Node& a, const YAML::Node& b) {
    if (!a || a.IsNull()) return YAML::Clone(b);
    if (!a.IsMap() || !b.IsMap()) return YAML::Clone(b);
    YAML::Node out = YAML::Clone(a);
    for (const auto& kv : b) {
        const std::string k = kv.first.Scalar();
        YAML::Node prev = out[k];
        out[k] = mergeNodes(prev ? YAML::Node(prev) : YAML::Node(), kv.second);
    }
    return out;
}

std::string relativeTo(const fs::path& p, const fs::path& fromDir, const fs::path& toDir) {
    if (p.is_absolute()) return p.string();
    const fs::path abs = fs::absolute(fromDir / p).lexically_normal();
    const fs::path rel = abs.lexically_relative(fs::absolute(toDir.empty() ? fs::path(".") : toDir).lexically_normal());
    return rel.empty() ? abs.string() : rel.string();
}

/// A base case: an inline mapping or a case file (whose relative paths are
/// rewritten relative to the sweep folder; its name is dropped).
YAML::Node loadBase(const YamlNode& n, const std::string& sweepDir) {
    if (n.isMap()) {
        if (n.has("name")) n.at("name").fail("the case name is generated from the parameters; use 'case_name'");
        return YAML::Clone(n.raw());
    }
    if (!n.isScalar()) n.fail("expected a case file path or an inline case mapping");
    fs::path p = n.asString();
    if (p.is_relative()) p = fs::path(sweepDir) / p;
    std::error_code ec;
    if (!fs::exists(p, ec)) n.fail("base case file '" + p.string() + "' does not exist" + (ec ? " (" + ec.message() + ")" : ""));
    YamlNode root = YamlNode::loadFile(p);
    if (!root.isMap()) root.fail("a case file must be a mapping");
    YAML::Node base = YAML::Clone(root.raw());
    base.remove("name");
    const fs::path caseDir = p.parent_path();
    for (const char* k : {"model", "control"})
        if (base[k] && base[k].IsScalar()) base[k] = relativeTo(base[k].Scalar(), caseDir, sweepDir);
    if (base["scan"] && base["scan"].IsMap() && base["scan"]["file"] && base["scan"]["file"].IsScalar())
        base["scan"]["file"] = relativeTo(base["scan"]["file"].Scalar(), caseDir, sweepDir);
    return base;
}

// --- ids -----------------------------------------------------------------------------

std::string fileFingerprint(const std::string& path, std::map<std::string, std::string>& cache) {
    auto it = cache.find(path);
    if (it != cache.end()) return it->second;
    std::error_code ec;
    std::string fp = fs::is_regular_file(path, ec) ? "sha256:" + sha256File(path) : "missing:" + path;
    cache[path] = fp;
    return fp;
}

std::string caseIdCached(const nlohmann::json& caseJson, const std::string& dir,
                         std::map<std::string, std::string>& cache) {
    nlohmann::json j = caseJson;
    j.erase("name");
    auto resolve = [&](const std::string& p) {
        fs::path path(p);
        if (path.is_relative() && !dir.empty()) path = fs::path(dir) / path;
        return path.lexically_normal().string();
    };
    std::string modelPath;
    if (j.contains("model") && j["model"].is_string()) {
        modelPath = resolve(j["model"].get<std::string>());
        j["model"] = fileFingerprint(modelPath, cache);
    }
    if (j.contains("control") && j["control"].is_string()) {
        j["control"] = fileFingerprint(resolve(j["control"].get<std::string>()), cache);
    } else if (!modelPath.empty()) {
        j["control"] = fileFingerprint((fs::path(modelPath).parent_path() / "control.yaml").string(), cache);
    }
    return sha256String(j.dump()).substr(0, 12);
}

// --- expansion -------------------------------------------------------------------

struct Group {
    std::string name;
    YAML::Node base;
    std::vector<std::vector<Point>> dims;
    std::optional<YamlNode> nameTemplate;
};

Group parseGroup(const YamlNode& g, const std::string& groupName, const YAML::Node& base) {
    Group grp;
    grp.name = groupName;
    grp.base = base;
    std::vector<AxisDef> axes;
    if (auto ax = g.find("axes")) {
        if (!ax->isMap()) ax->fail("expected a mapping of key paths (or override-axis names) to values");
        if (ax->size() == 0) ax->fail("no axes");
        for (const std::string& key : ax->keys()) axes.push_back(parseAxis(key, ax->at(key)));
    } else if (g.has("zip")) {
        g.at("zip").fail("'zip' groups axes listed under 'axes'");
    }
    // Zip groups: axes varied together.
    std::map<std::string, std::size_t> zipOf;
    std::vector<std::vector<std::string>> zips;
    if (auto z = g.find("zip")) {
        if (!z->isSequence()) z->fail("expected a list of groups, each a list of axis keys, e.g. [[wind.speed_ms, seed]]");
        for (std::size_t i = 0; i < z->size(); ++i) {
            YamlNode grpNode = (*z)[i];
            if (!grpNode.isSequence() || grpNode.size() < 2) grpNode.fail("a zip group lists two or more axis keys");
            std::vector<std::string> keys;
            std::size_t n = 0;
            for (std::size_t k = 0; k < grpNode.size(); ++k) {
                const std::string key = grpNode[k].asString();
                auto it = std::find_if(axes.begin(), axes.end(), [&](const AxisDef& a) { return a.key == key; });
                if (it == axes.end()) grpNode[k].fail("'" + key + "' is not an axis under 'axes'");
                if (zipOf.count(key)) grpNode[k].fail("axis '" + key + "' is in two zip groups");
                if (k == 0) n = it->points.size();
                else if (it->points.size() != n)
                    grpNode[k].fail("zip group axes must have the same number of values: '" + keys[0] + "' has " +
                                    std::to_string(n) + ", '" + key + "' has " + std::to_string(it->points.size()));
                zipOf[key] = i;
                keys.push_back(key);
            }
            zips.push_back(keys);
        }
    }
    std::set<std::size_t> zipDone;
    for (const AxisDef& a : axes) {
        auto z = zipOf.find(a.key);
        if (z == zipOf.end()) {
            grp.dims.push_back(a.points);
            continue;
        }
        if (zipDone.count(z->second)) continue;
        zipDone.insert(z->second);
        std::vector<Point> merged;
        for (std::size_t i = 0; i < a.points.size(); ++i) {
            Point p;
            for (const std::string& key : zips[z->second]) {
                const AxisDef& other = *std::find_if(axes.begin(), axes.end(), [&](const AxisDef& x) { return x.key == key; });
                const Point& q = other.points[i];
                p.assigns.insert(p.assigns.end(), q.assigns.begin(), q.assigns.end());
                p.params.insert(p.params.end(), q.params.begin(), q.params.end());
                p.labels.insert(p.labels.end(), q.labels.begin(), q.labels.end());
                p.placeholders.insert(q.placeholders.begin(), q.placeholders.end());
                p.origin += (p.origin.empty() ? "" : ", ") + q.origin;
            }
            merged.push_back(std::move(p));
        }
        grp.dims.push_back(std::move(merged));
    }
    if (auto c = g.find("cases")) grp.dims.push_back(parseExplicitCases(*c));
    // A key path set by two dimensions would be ambiguous.
    std::map<std::string, std::size_t> setBy;
    for (std::size_t d = 0; d < grp.dims.size(); ++d)
        for (const Point& p : grp.dims[d])
            for (const Assignment& a : p.assigns) {
                if (a.isOverride) continue;
                for (const auto& [other, od] : setBy) {
                    if (od == d) continue;
                    const bool nested = other == a.path || a.path.rfind(other + ".", 0) == 0 || other.rfind(a.path + ".", 0) == 0;
                    if (nested) a.where.fail("'" + a.path + "' is also set by another axis ('" + other + "')");
                }
                setBy.emplace(a.path, d);
            }
    grp.nameTemplate = g.find("case_name");
    return grp;
}

std::string expandNameTemplate(const YamlNode& tmplNode, const std::string& campaign, const std::string& group,
                               const std::vector<std::string>& labels, const std::map<std::string, std::string>& ph) {
    const std::string tmpl = tmplNode.asString();
    std::string out;
    std::size_t i = 0;
    while (i < tmpl.size()) {
        if (tmpl[i] != '{') {
            out += tmpl[i++];
            continue;
        }
        const std::size_t close = tmpl.find('}', i);
        if (close == std::string::npos) tmplNode.fail("unclosed '{' in the name template");
        const std::string key = tmpl.substr(i + 1, close - i - 1);
        if (key == "campaign") out += campaign;
        else if (key == "group") out += group;
        else if (key == "labels") {
            for (std::size_t k = 0; k < labels.size(); ++k) out += (k ? "-" : "") + labels[k];
        } else {
            auto it = ph.find(key);
            if (it == ph.end()) {
                std::vector<std::string> known = {"campaign", "group", "labels"};
                for (const auto& kv : ph) known.push_back(kv.first);
                tmplNode.fail("unknown placeholder '{" + key + "}' (known: " + joinList(known) + ")");
            }
            out += it->second;
        }
        i = close + 1;
    }
    return out;
}

void expandGroup(const Group& g, Sweep& sw, std::map<std::string, std::string>& fileCache,
                 std::map<std::string, std::string>& originOf, std::size_t& expandedBytes) {
    std::size_t total = 1;
    for (const auto& d : g.dims) {
        total *= d.size();
        if (total > kMaxCases) throw InputError(sw.file, "sweep '" + g.name + "'", "more than 1000000 cases");
    }
    std::vector<std::size_t> idx(g.dims.size(), 0);
    for (std::size_t n = 0; n < total; ++n) {
        YAML::Node node = YAML::Clone(g.base);
        std::vector<std::string> labels;
        std::map<std::string, std::string> ph;
        nlohmann::json params = nlohmann::json::object();
        std::string origin;
        for (std::size_t d = 0; d < g.dims.size(); ++d) {
            const Point& p = g.dims[d][idx[d]];
            for (const Assignment& a : p.assigns) {
                if (a.isOverride) {
                    YAML::Node ov = node["overrides"];
                    if (ov && !ov.IsNull() && !ov.IsSequence())
                        a.where.fail("the base case's 'overrides' is not a list");
                    if (!ov || ov.IsNull()) node["overrides"] = YAML::Node(YAML::NodeType::Sequence);
                    for (const auto& o : a.overrides) node["overrides"].push_back(o);
                } else {
                    setAt(node, splitPath(a.path), 0, a.value, a.path, a.where);
                }
            }
            for (const auto& [k, v] : p.params) params[k] = v;
            labels.insert(labels.end(), p.labels.begin(), p.labels.end());
            ph.insert(p.placeholders.begin(), p.placeholders.end());
            origin += (origin.empty() ? "" : ", ") + p.origin;
        }
        std::string name;
        if (g.nameTemplate) name = expandNameTemplate(*g.nameTemplate, sw.name, g.name, labels, ph);
        else {
            name = g.name;
            for (const auto& l : labels) name += "-" + l;
        }
        name = sanitizeName(name);
        if (name.empty()) name = "case";

        YAML::Node full(YAML::NodeType::Map);
        full["name"] = name;
        for (const auto& kv : node) full[kv.first.Scalar()] = kv.second;

        SweepCase c;
        c.seq = sw.cases.size();
        c.name = name;
        c.group = g.name;
        c.parameters = params;
        c.caseJson = canonicalJson(full);
        c.caseYaml = emitYaml(full);
        // Cases x base size is bounded too (a large base in a million cases).
        expandedBytes += c.caseYaml.size();
        if (expandedBytes > kMaxExpandedBytes)
            throw InputError(sw.file, "sweep '" + g.name + "'",
                             "the expanded cases exceed " + std::to_string(kMaxExpandedBytes >> 20) +
                                 " MiB of case text (at case " + std::to_string(n + 1) + "); split the campaign");
        // A type that is not text (type: [1]) is refused when the case is checked; here it is no scan.
        const nlohmann::json typeJson = c.caseJson.value("type", nlohmann::json("tracking"));
        const std::string type = typeJson.is_string() ? typeJson.get<std::string>() : "";
        if (c.caseJson.contains("duration_s") && c.caseJson["duration_s"].is_number())
            c.durationS = c.caseJson["duration_s"].get<double>();
        else c.durationS = (type == "scan" || type == "both") ? 0.0 : 10.0;  // scans: the scan's duration
        c.id = caseIdCached(c.caseJson, sw.dir, fileCache);
        const std::string here = "sweep '" + g.name + "' case " + std::to_string(n + 1) + " '" + name + "' (" +
                                 (origin.empty() ? "base case" : origin) + ")";
        auto [it, fresh] = originOf.emplace(c.id, here);
        if (!fresh)
            throw InputError(sw.file, "", here + " is the same case as " + it->second + " (id " + c.id +
                                              "); every case of a campaign must differ");
        sw.cases.push_back(std::move(c));
        // odometer: last dimension fastest
        for (std::size_t d = g.dims.size(); d-- > 0;) {
            if (++idx[d] < g.dims[d].size()) break;
            idx[d] = 0;
        }
    }
}

}  // namespace

std::string caseId(const nlohmann::json& caseJson, const std::string& dir) {
    std::map<std::string, std::string> cache;
    return caseIdCached(caseJson, dir, cache);
}

nlohmann::json findKeyPath(const nlohmann::json& caseJson, const std::string& path) {
    const nlohmann::json* cur = &caseJson;
    for (const std::string& seg : splitPath(path)) {
        if (cur->is_object()) {
            auto it = cur->find(seg);
            if (it == cur->end()) return nullptr;
            cur = &*it;
        } else if (cur->is_array() && isIndex(seg)) {
            const std::size_t k = std::stoul(seg);
            if (k >= cur->size()) return nullptr;
            cur = &(*cur)[k];
        } else {
            return nullptr;
        }
    }
    return *cur;
}

Sweep parseSweep(const std::string& text, const std::string& label, const std::string& dir) {
    Sweep sw;
    sw.file = label;
    sw.dir = dir;
    sw.text = text;
    sw.sha256 = sha256String(text);
    YamlNode root = YamlNode::loadString(text, label);
    if (!root.isMap()) root.fail("a sweep file is a mapping (campaign, base, axes, ... see docs/campaigns.md)");
    root.rejectUnknownKeys({"campaign", "description", "base", "axes", "zip", "cases", "case_name", "sweeps", "estimate"});
    sw.name = sanitizeName(root.getString("campaign", fs::path(label).stem().string()));
    if (sw.name.empty()) root.fail("empty campaign name");
    sw.description = root.getString("description", "");
    if (auto est = root.find("estimate")) {
        est->rejectUnknownKeys({"real_time_factor"});
        sw.statedRealTimeFactor = est->getDoubleIn("real_time_factor", 1e-6, 1e9);
    }
    YAML::Node topBase;
    bool haveTopBase = false;
    if (auto b = root.find("base")) {
        topBase = loadBase(*b, dir);
        haveTopBase = true;
    }

    std::vector<Group> groups;
    if (auto subs = root.find("sweeps")) {
        for (const char* k : {"axes", "zip", "cases", "case_name"})
            if (root.has(k)) root.at(k).fail(std::string("with 'sweeps', '") + k + "' belongs inside each sweep");
        if (!subs->isSequence() || subs->size() == 0) subs->fail("expected a non-empty list of sweeps");
        std::set<std::string> names;
        for (std::size_t i = 0; i < subs->size(); ++i) {
            YamlNode s = (*subs)[i];
            if (!s.isMap()) s.fail("expected a mapping (name, base, axes, zip, cases, case_name)");
            s.rejectUnknownKeys({"name", "base", "axes", "zip", "cases", "case_name"});
            const std::string gname = sanitizeName(s.getString("name", sw.name + "-" + std::to_string(i + 1)));
            if (!names.insert(gname).second) s.at("name").fail("two sweeps are named '" + gname + "'");
            YAML::Node base = haveTopBase ? YAML::Clone(topBase) : YAML::Node();
            if (auto b = s.find("base")) base = mergeNodes(base, loadBase(*b, dir));
            if (!base || !base.IsMap()) s.fail("no base case: give 'base' here or at the top level");
            groups.push_back(parseGroup(s, gname, base));
        }
    } else {
        if (!haveTopBase) root.fail("missing required key 'base' (a case file path or an inline case)");
        groups.push_back(parseGroup(root, sw.name, topBase));
    }
    std::map<std::string, std::string> fileCache, originOf;
    std::size_t expandedBytes = 0;
    for (const Group& g : groups) expandGroup(g, sw, fileCache, originOf, expandedBytes);
    return sw;
}

Sweep loadSweep(const std::string& path) {
    const std::string text = readFile(path);
    std::string dir = fs::path(path).parent_path().string();
    return parseSweep(text, path, dir);
}

std::string caseLabel(const Sweep& sweep, const SweepCase& c) {
    const std::string base = sweep.file.empty() ? "sweep" : fs::path(sweep.file).filename().string();
    return (fs::path(sweep.dir) / (base + "#" + c.id)).string();
}

sim::CaseSpec parseCaseText(const std::string& caseYaml, const std::string& label, const std::string& dir) {
    YamlNode root = YamlNode::loadString(caseYaml, label);
    sim::CaseSpec c = sim::parseCase(root, dir);
    c.yamlText = caseYaml;
    return c;
}

sim::CaseSpec makeCaseSpec(const Sweep& sweep, const SweepCase& c) {
    return parseCaseText(c.caseYaml, caseLabel(sweep, c), sweep.dir);
}

struct CaseChecker::Cache {
    sim::ModelCache models;  // each model, controller file and built system once
};

CaseChecker::CaseChecker() : cache_(std::make_unique<Cache>()) {}
CaseChecker::~CaseChecker() = default;

std::string CaseChecker::check(const Sweep& sweep, const SweepCase& c, double* durationS) {
    try {
        return sim::checkCase(makeCaseSpec(sweep, c), &cache_->models, durationS);
    } catch (const InputError& e) {
        return e.what();
    }
}

std::string validateCase(const Sweep& sweep, const SweepCase& c) {
    CaseChecker checker;
    return checker.check(sweep, c);
}

std::vector<std::string> validateCases(const Sweep& sweep) {
    CaseChecker checker;
    std::vector<std::string> out;
    for (const SweepCase& c : sweep.cases) out.push_back(checker.check(sweep, c));
    return out;
}

void resolveScanDurations(Sweep& sweep) {
    CaseChecker checker;
    for (SweepCase& c : sweep.cases) {
        if (c.durationS > 0) continue;
        double d = 0;
        if (checker.check(sweep, c, &d).empty() && d > 0) c.durationS = d;
    }
}

void setCaseSolver(Sweep& sw, const std::string& solver) {
    sim::Solver parsed;
    if (!sim::parseSolverName(solver, parsed))
        throw InputError("", "--solver", "must be nonlinear or modal, got '" + solver + "'");
    std::map<std::string, std::string> seen;
    for (SweepCase& c : sw.cases) {
        YAML::Node node = YAML::Load(c.caseYaml);
        node["solver"] = solver;
        c.caseJson = canonicalJson(node);
        c.caseYaml = emitYaml(node);
        c.id = caseId(c.caseJson, sw.dir);
        auto [it, fresh] = seen.emplace(c.id, c.name);
        if (!fresh)
            throw InputError("", "--solver", "cases '" + it->second + "' and '" + c.name + "' become the same case with solver " +
                                                 solver + " (the sweep varies the solver: drop --solver)");
    }
    // The stored sweep text says how its cases were made.
    sw.text = "# boresight campaign --solver " + solver + ": every case's solver set to " + solver + "\n" + sw.text;
    sw.sha256 = sha256String(sw.text);
}

}  // namespace boresight::campaign
