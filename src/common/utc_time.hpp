#pragma once
// Wall-clock time stamps for provenance and databases.
#include <string>

namespace boresight {

/// Current UTC time, ISO 8601 with seconds ("2025-01-31T12:00:00Z").
std::string utcNow();

}  // namespace boresight
