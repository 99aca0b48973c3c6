#pragma once
// Strict reading of XML attributes for the model parser: every failure names
// the file, the line and the element, and says what was expected.
#include <tinyxml.h>

#include <map>
#include <string>
#include <utility>
#include <vector>

namespace boresight::model::xml {

/// Context for messages: the document label (file path) and the attributes
/// that overrides set (element, attribute) -> (origin, "PATH=VALUE"), so that
/// a bad value names the override and the case entry that made it.
struct Doc {
    std::string file;
    std::map<std::pair<const TiXmlElement*, std::string>, std::pair<std::string, std::string>> overridden;
};

/// Limits of a model document (docs/reliability.md): element nesting depth
/// and element count, checked on the raw text before TinyXML (whose parser
/// recurses once per level) sees it.
inline constexpr int kMaxDepth = 64;
inline constexpr std::size_t kMaxElements = 2000000;

/// Pre-scan of the raw XML text: throws InputError (file, line) if elements
/// nest deeper than kMaxDepth, there are more than kMaxElements, there is a
/// second root element, or text or elements follow the root element. Syntax
/// errors are left to the XML parser.
void checkDocumentShape(const Doc& doc, const std::string& text);

/// Throws on a child element given twice where the format allows one
/// (<mass> in <inertial>, <origin> in <joint>, <section> in <bs:beam>, ...)
/// anywhere under `root`; the table is in xml_util.cpp.
void checkSingletonChildren(const Doc& doc, const TiXmlElement* root);

/// "line 12: <bs:beam name="leg_1">"
std::string describe(const TiXmlElement* el);

[[noreturn]] void fail(const Doc& doc, const TiXmlElement* el, const std::string& reason);

/// Like fail, for a bad value of attribute `attr`: if an override set it,
/// the message names the override and its origin first.
[[noreturn]] void failAttr(const Doc& doc, const TiXmlElement* el, const char* attr, const std::string& reason);

/// Every numeric attribute of the elements in the table of xml_util.cpp
/// (URDF and bs:) anywhere under `root` must be finite numbers of plausible
/// magnitude (|x| <= a bound per quantity: 1e4 m for positions and lengths,
/// 1e9 kg for masses, ...; docs/model-format.md lists them). Signs and lower
/// bounds are checked by validateSpec.
void checkNumericAttributes(const Doc& doc, const TiXmlElement* root);

bool hasAttr(const TiXmlElement* el, const char* name);
std::string requireString(const Doc& doc, const TiXmlElement* el, const char* name);
std::string optString(const TiXmlElement* el, const char* name, const std::string& fallback);

/// Parse a finite number; whole string must be consumed.
double parseNumber(const Doc& doc, const TiXmlElement* el, const char* attr, const std::string& text);
std::vector<double> parseNumbers(const Doc& doc, const TiXmlElement* el, const char* attr,
                                 const std::string& text);

double requireNumber(const Doc& doc, const TiXmlElement* el, const char* name);
double optNumber(const Doc& doc, const TiXmlElement* el, const char* name, double fallback);
int requireInt(const Doc& doc, const TiXmlElement* el, const char* name);
int optInt(const Doc& doc, const TiXmlElement* el, const char* name, int fallback);
/// Exactly n numbers separated by spaces.
std::vector<double> requireNumbers(const Doc& doc, const TiXmlElement* el, const char* name,
                                   std::size_t n);

/// Fail on attributes not in `allowed` (typo protection for bs: elements).
void checkAttributes(const Doc& doc, const TiXmlElement* el, const std::vector<std::string>& allowed);
/// Fail on child elements not in `allowed`.
void checkChildren(const Doc& doc, const TiXmlElement* el, const std::vector<std::string>& allowed);

const TiXmlElement* child(const TiXmlElement* el, const char* name);
const TiXmlElement* requireChild(const Doc& doc, const TiXmlElement* el, const char* name);

}  // namespace boresight::model::xml
