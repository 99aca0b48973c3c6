#pragma once
// Checks of option values that commands run before any work starts, so that
// a bad value is refused in a second, not after an hour of simulation:
// durations (finite, positive, bounded) and output locations (creatable,
// writable, with room). docs/reliability.md.
#include <cstdint>
#include <string>

namespace boresight::cli {

/// Longest simulated time a --duration may ask for: the bound of a case's
/// duration_s (docs/case-format.md).
inline constexpr double kMaxDurationOptionS = 1e7;

/// Throws InputError naming `option` unless v is finite, > 0 and <= kMaxDurationOptionS.
void checkDurationOption(double v, const std::string& option = "--duration");

enum class OutputKind { Folder, File };

/// Least free space an output location must have (the outputs of one run
/// of the reference model are a few MiB).
inline constexpr std::uint64_t kMinFreeOutputBytes = 64ull << 20;

/// Throws InputError naming `option` unless `path` can receive the output:
/// a Folder that exists as a folder or can be created (its nearest existing
/// ancestor is a writable folder), or a File whose folder is such; on a file
/// system with at least max(needBytes, kMinFreeOutputBytes) free. Writability
/// is tried by creating and removing a hidden probe file (permission bits
/// alone do not tell a read-only mount or root's rights). Nothing else is
/// created.
void checkOutputLocation(const std::string& path, const std::string& option, OutputKind kind,
                         std::uint64_t needBytes = 0);

/// A run directory: checkOutputLocation, then removes the leftovers of killed
/// runs beside it (sim::removeStaleRunFolders).
void prepareRunOutput(const std::string& dir, const std::string& option);

}  // namespace boresight::cli
