#pragma once
// Number formatting for text outputs (reports, tables, messages): the one
// place where numbers become text, so that the same number reads the same in
// every output. Each function is the printf conversion named; C locale.
#include <string>

namespace boresight {

/// printf "%.*f": `decimals` digits after the point. With dropSignOfZero a
/// value that rounds to zero prints as "0.00", not "-0.00".
std::string formatFixed(double v, int decimals, bool dropSignOfZero = false);

/// printf "%.*g": `significant` digits, trailing zeros removed (the same text
/// as an ostream with precision(significant); 6 is the ostream default).
std::string formatGeneral(double v, int significant = 6);

/// The shortest "%.*g" (6 to 17 digits) that reads back as the same double:
/// 60, not 59.99999999999999; 0.1, not 0.10000000000000001.
std::string formatShortest(double v);

/// printf with one double argument and an arbitrary format ("%.3f s").
std::string formatPrintf(const char* format, double v);

}  // namespace boresight
