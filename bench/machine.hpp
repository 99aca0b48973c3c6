#pragma once
// What every benchmark prints about the machine it ran on, and a wall clock.
#include <chrono>
#include <fstream>
#include <string>

namespace boresight::bench {

/// The three load averages of /proc/loadavg ("1.30 1.12 1.35").
inline std::string loadAverage() {
    std::ifstream in("/proc/loadavg");
    std::string a, b, c;
    in >> a >> b >> c;
    return a + " " + b + " " + c;
}

/// The CPU model name of /proc/cpuinfo.
inline std::string cpuModel() {
    std::ifstream in("/proc/cpuinfo");
    for (std::string line; std::getline(in, line);)
        if (line.rfind("model name", 0) == 0) {
            const auto colon = line.find(':');
            return colon == std::string::npos ? line : line.substr(colon + 2);
        }
    return "unknown";
}

/// Seconds since `a`.
inline double seconds(std::chrono::steady_clock::time_point a) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - a).count();
}

}  // namespace boresight::bench
