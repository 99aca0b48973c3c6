#include "src/model/xml_util.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include <map>

#include "src/common/error.hpp"
#include "src/common/format.hpp"
#include "src/common/input_file.hpp"
#include "src/common/number.hpp"

namespace boresight::model::xml {

std::string describe(const TiXmlElement* el) {
    if (!el) return "";
    std::string s = "line " + std::to_string(el->Row()) + ": <" + el->ValueStr();
    for (const char* key : {"name", "joint", "link"}) {
        if (const char* v = el->Attribute(key)) {
            s += std::string(" ") + key + "=\"" + v + "\"";
            break;
        }
    }
    return s + ">";
}

void fail(const Doc& doc, const TiXmlElement* el, const std::string& reason) {
    throw InputError(doc.file, describe(el), reason);
}

void failAttr(const Doc& doc, const TiXmlElement* el, const char* attr, const std::string& reason) {
    const auto it = doc.overridden.find({el, attr});
    if (it == doc.overridden.end()) fail(doc, el, reason);
    throw InputError(it->second.first, "override '" + it->second.second + "'",
                     "sets " + describe(el) + " in " + doc.file + ": " + reason);
}

bool hasAttr(const TiXmlElement* el, const char* name) { return el->Attribute(name) != nullptr; }

std::string requireString(const Doc& doc, const TiXmlElement* el, const char* name) {
    const char* v = el->Attribute(name);
    if (!v) fail(doc, el, std::string("missing attribute '") + name + "'");
    std::string s(v);
    if (s.empty()) fail(doc, el, std::string("attribute '") + name + "' is empty");
    return s;
}

std::string optString(const TiXmlElement* el, const char* name, const std::string& fallback) {
    const char* v = el->Attribute(name);
    return v ? std::string(v) : fallback;
}

double parseNumber(const Doc& doc, const TiXmlElement* el, const char* attr, const std::string& text) {
    auto space = [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; };
    std::size_t b = 0, e = text.size();
    while (b < e && space(text[b])) ++b;
    while (e > b && space(text[e - 1])) --e;
    double v = 0;
    switch (parseDecimal(std::string_view(text).substr(b, e - b), v)) {
        case NumberText::Finite: return v;
        case NumberText::OutOfRange:
            failAttr(doc, el, attr, std::string("attribute '") + attr + "': " + quoteForMessage(text) +
                                        " is too large for a double");
        case NumberText::NotNumber: break;
    }
    failAttr(doc, el, attr, std::string("attribute '") + attr + "': " + quoteForMessage(text) + " is not a finite number");
}

std::vector<double> parseNumbers(const Doc& doc, const TiXmlElement* el, const char* attr,
                                 const std::string& text) {
    std::istringstream ss(text);
    std::vector<double> out;
    std::string tok;
    while (ss >> tok) out.push_back(parseNumber(doc, el, attr, tok));
    return out;
}

double requireNumber(const Doc& doc, const TiXmlElement* el, const char* name) {
    return parseNumber(doc, el, name, requireString(doc, el, name));
}

double optNumber(const Doc& doc, const TiXmlElement* el, const char* name, double fallback) {
    const char* v = el->Attribute(name);
    return v ? parseNumber(doc, el, name, v) : fallback;
}

namespace {
int toInt(const Doc& doc, const TiXmlElement* el, const char* name, const std::string& s) {
    char* end = nullptr;
    errno = 0;
    long v = std::strtol(s.c_str(), &end, 10);
    if (end == s.c_str() || *end != '\0' || errno == ERANGE || v < -1000000000L || v > 1000000000L)
        failAttr(doc, el, name, std::string("attribute '") + name + "': " + quoteForMessage(s) + " is not an integer");
    return static_cast<int>(v);
}
}  // namespace

int requireInt(const Doc& doc, const TiXmlElement* el, const char* name) {
    return toInt(doc, el, name, requireString(doc, el, name));
}

int optInt(const Doc& doc, const TiXmlElement* el, const char* name, int fallback) {
    const char* v = el->Attribute(name);
    return v ? toInt(doc, el, name, v) : fallback;
}

std::vector<double> requireNumbers(const Doc& doc, const TiXmlElement* el, const char* name,
                                   std::size_t n) {
    auto v = parseNumbers(doc, el, name, requireString(doc, el, name));
    if (v.size() != n)
        fail(doc, el, std::string("attribute '") + name + "' needs " + std::to_string(n) +
                          " numbers, got " + std::to_string(v.size()));
    return v;
}

void checkAttributes(const Doc& doc, const TiXmlElement* el, const std::vector<std::string>& allowed) {
    for (const TiXmlAttribute* a = el->FirstAttribute(); a; a = a->Next()) {
        if (std::find(allowed.begin(), allowed.end(), a->Name()) == allowed.end()) {
            std::string list;
            for (const auto& s : allowed) list += (list.empty() ? "" : ", ") + s;
            fail(doc, el, std::string("unknown attribute '") + a->Name() + "' (allowed: " + list + ")");
        }
    }
}

void checkChildren(const Doc& doc, const TiXmlElement* el, const std::vector<std::string>& allowed) {
    for (const TiXmlElement* c = el->FirstChildElement(); c; c = c->NextSiblingElement()) {
        if (std::find(allowed.begin(), allowed.end(), c->ValueStr()) == allowed.end()) {
            std::string list;
            for (const auto& s : allowed) list += (list.empty() ? "" : ", ") + ("<" + s + ">");
            fail(doc, c, "unexpected element <" + c->ValueStr() + "> inside <" + el->ValueStr() +
                             "> (allowed: " + list + ")");
        }
    }
}

void checkDocumentShape(const Doc& doc, const std::string& text) {
    const std::size_t n = text.size();
    std::size_t i = text.compare(0, 3, "\xEF\xBB\xBF") == 0 ? 3 : 0, line = 1, elements = 0;  // past a UTF-8 BOM
    int depth = 0;
    bool rootSeen = false, rootClosed = false;
    auto where = [&](std::size_t l) { return "line " + std::to_string(l); };
    // Advance to just past `end` (counting lines); false if it never comes.
    auto skipPast = [&](const char* end) {
        const std::size_t at = text.find(end, i);
        const std::size_t stop = at == std::string::npos ? n : at + std::char_traits<char>::length(end);
        for (; i < stop; ++i)
            if (text[i] == '\n') ++line;
        return at != std::string::npos;
    };
    while (i < n) {
        const char c = text[i];
        if (c != '<') {
            if (depth == 0 && !(c == ' ' || c == '\t' || c == '\r' || c == '\n'))
                throw InputError(doc.file, where(line),
                                 rootClosed ? "text after the root element </robot>; a model file ends there"
                                            : "text before the root element <robot>");
            if (c == '\n') ++line;
            ++i;
            continue;
        }
        if (text.compare(i, 4, "<!--") == 0) {
            if (!skipPast("-->")) return;
        } else if (text.compare(i, 9, "<![CDATA[") == 0) {
            if (!skipPast("]]>")) return;
        } else if (text.compare(i, 2, "<?") == 0) {
            if (!skipPast("?>")) return;
        } else if (text.compare(i, 2, "<!") == 0) {  // <!DOCTYPE ...>, with an internal subset [...]
            int brackets = 0;
            for (; i < n; ++i) {
                if (text[i] == '\n') ++line;
                else if (text[i] == '[') ++brackets;
                else if (text[i] == ']') --brackets;
                else if (text[i] == '>' && brackets <= 0) break;
            }
            if (i == n) return;
            ++i;
        } else {
            const bool closing = i + 1 < n && text[i + 1] == '/';
            const std::size_t startLine = line;
            char quote = 0;
            std::size_t j = i + 1;
            for (; j < n; ++j) {
                const char d = text[j];
                if (d == '\n') ++line;
                if (quote) {
                    if (d == quote) quote = 0;
                } else if (d == '"' || d == '\'') {
                    quote = d;
                } else if (d == '>') {
                    break;
                }
            }
            if (j == n) return;  // unterminated tag: the parser reports it
            const bool selfClosing = !closing && text[j - 1] == '/';
            i = j + 1;
            if (closing) {
                if (depth == 0) return;  // unbalanced: the parser reports it
                if (--depth == 0) rootClosed = true;
                continue;
            }
            if (depth == 0) {
                if (rootSeen)
                    throw InputError(doc.file, where(startLine),
                                     "a second root element after </robot>; a model file has exactly one <robot>");
                rootSeen = true;
            }
            if (++elements > kMaxElements)
                throw InputError(doc.file, where(startLine),
                                 "more than " + std::to_string(kMaxElements) + " elements in one model file");
            if (!selfClosing && ++depth > kMaxDepth)
                throw InputError(doc.file, where(startLine),
                                 "elements nested more than " + std::to_string(kMaxDepth) +
                                     " levels deep (a model needs about 5)");
            if (selfClosing && depth == 0) rootClosed = true;
        }
    }
}

void checkNumericAttributes(const Doc& doc, const TiXmlElement* root) {
    struct Bound {
        double max;        // |value| <= max
        const char* unit;  // for the message
    };
    // (element, attribute) -> plausible magnitude. Documented in docs/model-format.md ("Plausible ranges").
    static const std::map<std::pair<std::string, std::string>, Bound> table = {
        {{"origin", "xyz"}, {1e4, "m"}},
        {{"origin", "rpy"}, {100, "rad"}},
        {{"mass", "value"}, {1e9, "kg"}},
        {{"inertia", "ixx"}, {1e13, "kg m^2"}},
        {{"inertia", "iyy"}, {1e13, "kg m^2"}},
        {{"inertia", "izz"}, {1e13, "kg m^2"}},
        {{"inertia", "ixy"}, {1e13, "kg m^2"}},
        {{"inertia", "ixz"}, {1e13, "kg m^2"}},
        {{"inertia", "iyz"}, {1e13, "kg m^2"}},
        {{"axis", "xyz"}, {1e6, ""}},
        {{"limit", "lower"}, {1e4, "rad or m"}},
        {{"limit", "upper"}, {1e4, "rad or m"}},
        {{"limit", "effort"}, {1e12, "N m or N"}},
        {{"limit", "velocity"}, {1e6, "rad/s or m/s"}},
        {{"dynamics", "damping"}, {1e15, "N m s/rad or N s/m"}},
        {{"dynamics", "friction"}, {1e12, "N m or N"}},
        {{"box", "size"}, {1e4, "m"}},
        {{"cylinder", "radius"}, {1e4, "m"}},
        {{"cylinder", "length"}, {1e4, "m"}},
        {{"sphere", "radius"}, {1e4, "m"}},
        {{"mesh", "scale"}, {1e4, ""}},
        {{"line", "start"}, {1e4, "m"}},
        {{"line", "end"}, {1e4, "m"}},
        {{"line", "up"}, {1e6, ""}},
        {{"length", "value"}, {1e4, "m"}},
        {{"section", "area"}, {1e3, "m^2"}},
        {{"section", "iy"}, {1e4, "m^4"}},
        {{"section", "iz"}, {1e4, "m^4"}},
        {{"section", "j"}, {1e4, "m^4"}},
        {{"section", "shear_y"}, {1e3, ""}},
        {{"section", "shear_z"}, {1e3, ""}},
        {{"material", "young"}, {1e13, "Pa"}},
        {{"material", "shear"}, {1e13, "Pa"}},
        {{"material", "density"}, {1e5, "kg/m^3"}},
        {{"added_mass", "per_length"}, {1e7, "kg/m"}},
        {{"damping", "ratio"}, {1e3, ""}},
        {{"damping", "frequency"}, {1e6, "Hz"}},
        {{"bs:compliance", "stiffness"}, {1e15, "N/m or N m/rad"}},
        {{"bs:compliance", "damping"}, {1e15, "N s/m or N m s/rad"}},
        {{"bs:compliance", "damping_ratio"}, {1e3, ""}},
        {{"bs:compliance", "damping_frequency"}, {1e6, "Hz"}},
        {{"bs:closure", "stiffness"}, {1e15, "N/m or N m/rad"}},
        {{"bs:closure", "damping"}, {1e15, "N s/m or N m s/rad"}},
        {{"bs:closure", "damping_ratio"}, {1e3, ""}},
        {{"bs:closure", "damping_frequency"}, {1e6, "Hz"}},
        {{"bs:drive", "motor_inertia"}, {1e9, "kg m^2"}},
        {{"bs:drive", "stiffness"}, {1e15, "N m/rad"}},
        {{"bs:drive", "damping"}, {1e15, "N m s/rad"}},
        {{"bs:drive", "torque_limit"}, {1e12, "N m"}},
        {{"bs:drive", "gear_ratio"}, {1e7, ""}},
        {{"bs:drive", "acceleration_limit"}, {1e6, "rad/s^2"}},
        {{"bs:drive", "jerk_limit"}, {1e9, "rad/s^3"}},
        {{"bs:optics", "spacing"}, {1e4, "m"}},
        {{"m1", "focal_length"}, {1e4, "m"}},
        {{"m1", "conic"}, {1e6, ""}},
        {{"m1", "diameter"}, {1e3, "m"}},
        {{"m2", "conic"}, {1e6, ""}},
        {{"m2", "diameter"}, {1e3, "m"}},
        {{"bs:aero", "area"}, {1e6, "m^2"}},
        {{"bs:aero", "length"}, {1e4, "m"}},
        {{"bs:aero", "width"}, {1e3, "m"}},
        {{"bs:aero", "cd"}, {1e3, ""}},
        {{"coefficients", "angle_deg"}, {1e3, "deg"}},
        {{"coefficients", "cx"}, {1e4, ""}},
        {{"coefficients", "cy"}, {1e4, ""}},
        {{"coefficients", "cz"}, {1e4, ""}},
        {{"coefficients", "cn"}, {1e4, ""}},
        {{"coefficients", "cm"}, {1e4, ""}},
        {{"coefficients", "cmx"}, {1e4, ""}},
        {{"coefficients", "cmy"}, {1e4, ""}},
        {{"coefficients", "cmz"}, {1e4, ""}},
        {{"node", "xyz"}, {1e4, "m"}},
        {{"beam", "up"}, {1e6, ""}},
        {{"modes", "cutoff"}, {1e7, "Hz"}},
    };
    std::vector<const TiXmlElement*> stack{root};
    while (!stack.empty()) {
        const TiXmlElement* el = stack.back();
        stack.pop_back();
        for (const TiXmlElement* c = el->FirstChildElement(); c; c = c->NextSiblingElement()) stack.push_back(c);
        for (const TiXmlAttribute* a = el->FirstAttribute(); a; a = a->Next()) {
            const auto it = table.find({el->ValueStr(), a->Name()});
            if (it == table.end()) continue;
            const Bound& b = it->second;
            for (double v : parseNumbers(doc, el, a->Name(), a->ValueStr()))
                if (!(std::abs(v) <= b.max))
                    failAttr(doc, el, a->Name(),
                             std::string("attribute '") + a->Name() + "': " + formatGeneral(v) +
                                 (*b.unit ? std::string(" ") + b.unit : std::string()) +
                                 " is outside the plausible range [-" + formatGeneral(b.max) + ", " +
                                 formatGeneral(b.max) + "]");
        }
    }
}

void checkSingletonChildren(const Doc& doc, const TiXmlElement* root) {
    // Parent element -> children that may appear at most once.
    static const std::map<std::string, std::vector<std::string>> singletons = {
        {"link", {"inertial"}},
        {"inertial", {"origin", "mass", "inertia"}},
        {"visual", {"origin", "geometry", "material"}},
        {"collision", {"origin", "geometry"}},
        {"material", {"color", "texture"}},
        {"joint", {"origin", "parent", "child", "axis", "calibration", "dynamics", "limit", "safety_controller",
                   "mimic"}},
        {"bs:beam", {"origin", "line", "length", "section", "material", "added_mass", "damping", "child_origin"}},
        {"bs:superelement", {"origin", "interface", "modes", "damping", "data"}},
        {"beam", {"section", "material", "added_mass"}},
        {"bs:optics", {"m1", "m2", "receiver"}},
        {"bs:closure", {"origin", "child_origin"}},
        {"bs:aero", {"origin", "coefficients"}},
        {"m1", {"origin"}},
        {"m2", {"origin"}},
        {"fold", {"origin"}},
        {"receiver", {"origin"}},
    };
    std::vector<const TiXmlElement*> stack{root};
    while (!stack.empty()) {
        const TiXmlElement* el = stack.back();
        stack.pop_back();
        const auto it = singletons.find(el->ValueStr());
        std::map<std::string, const TiXmlElement*> first;
        int shapes = 0;
        for (const TiXmlElement* c = el->FirstChildElement(); c; c = c->NextSiblingElement()) {
            stack.push_back(c);
            if (el->ValueStr() == "geometry" && ++shapes == 2)
                fail(doc, c, "a second shape in <geometry> (line " + std::to_string(el->Row()) +
                                 "); a geometry has exactly one of box, cylinder, sphere, mesh");
            if (it == singletons.end()) continue;
            const std::vector<std::string>& once = it->second;
            if (std::find(once.begin(), once.end(), c->ValueStr()) == once.end()) continue;
            auto [prev, fresh] = first.emplace(c->ValueStr(), c);
            if (!fresh)
                fail(doc, c, "a second <" + c->ValueStr() + "> in " + describe(el) + " (first at line " +
                                 std::to_string(prev->second->Row()) + "); it may appear once");
        }
    }
}

const TiXmlElement* child(const TiXmlElement* el, const char* name) { return el->FirstChildElement(name); }

const TiXmlElement* requireChild(const Doc& doc, const TiXmlElement* el, const char* name) {
    const TiXmlElement* c = el->FirstChildElement(name);
    if (!c) fail(doc, el, std::string("missing child element <") + name + ">");
    return c;
}

}  // namespace boresight::model::xml
