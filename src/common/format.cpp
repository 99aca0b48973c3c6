#include "src/common/format.hpp"

#include <cstdio>
#include <cstdlib>

namespace boresight {

std::string formatFixed(double v, int decimals, bool dropSignOfZero) {
    char b[512];
    std::snprintf(b, sizeof b, "%.*f", decimals, v);
    std::string s = b;
    if (dropSignOfZero && s[0] == '-' && s.find_first_not_of("-0.") == std::string::npos) s.erase(0, 1);
    return s;
}

std::string formatGeneral(double v, int significant) {
    char b[64];
    std::snprintf(b, sizeof b, "%.*g", significant, v);
    return b;
}

std::string formatShortest(double v) {
    char b[40];
    for (int digits = 6; digits <= 17; ++digits) {
        std::snprintf(b, sizeof b, "%.*g", digits, v);
        if (std::strtod(b, nullptr) == v) break;  // strtod: no exception for subnormals
    }
    return b;
}

std::string formatPrintf(const char* format, double v) {
    char b[256];
    std::snprintf(b, sizeof b, format, v);
    return b;
}

}  // namespace boresight
