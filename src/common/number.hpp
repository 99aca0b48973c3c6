#pragma once
// The one parser of decimal numbers in text inputs (YAML scalars of case,
// sweep, controller and scan files; XML attributes of model files): a linear
// scan, no regular expression, no locale, bounded work for any length.
#include <string_view>

namespace boresight {

/// What a text reads as.
enum class NumberText {
    Finite,      ///< a decimal number whose value is a finite double
    OutOfRange,  ///< decimal syntax, but the magnitude overflows a double (1e400)
    NotNumber,   ///< anything else: empty, spaces, hex, inf, nan, trailing text
};

/// True if `s` is [+-]? (digits [. digits?] | . digits) ([eE] [+-]? digits)?,
/// the plain decimal form of YAML 1.2 floats and of URDF attributes.
bool isDecimalNumber(std::string_view s);

/// Parse `s` as a decimal number (syntax of isDecimalNumber). On Finite,
/// `value` is the nearest double (subnormals included, values below the
/// smallest subnormal read as 0); otherwise `value` is left as it was.
NumberText parseDecimal(std::string_view s, double& value);

}  // namespace boresight
