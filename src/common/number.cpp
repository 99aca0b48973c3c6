#include "src/common/number.hpp"

#include <cmath>
#include <cstdlib>
#include <string>

namespace boresight {

bool isDecimalNumber(std::string_view s) {
    std::size_t i = 0;
    const std::size_t n = s.size();
    auto digits = [&] {
        const std::size_t start = i;
        while (i < n && s[i] >= '0' && s[i] <= '9') ++i;
        return i - start;
    };
    if (i < n && (s[i] == '+' || s[i] == '-')) ++i;
    const std::size_t intDigits = digits();
    std::size_t fracDigits = 0;
    if (i < n && s[i] == '.') {
        ++i;
        fracDigits = digits();
    }
    if (intDigits == 0 && fracDigits == 0) return false;
    if (i < n && (s[i] == 'e' || s[i] == 'E')) {
        ++i;
        if (i < n && (s[i] == '+' || s[i] == '-')) ++i;
        if (digits() == 0) return false;
    }
    return i == n;
}

NumberText parseDecimal(std::string_view s, double& value) {
    if (!isDecimalNumber(s)) return NumberText::NotNumber;
    // strtod is linear in the length and exact; the syntax is already checked,
    // so it consumes the whole (NUL-terminated) copy.
    const std::string copy(s);
    const double v = std::strtod(copy.c_str(), nullptr);
    if (!std::isfinite(v)) return NumberText::OutOfRange;
    value = v;
    return NumberText::Finite;
}

}  // namespace boresight
