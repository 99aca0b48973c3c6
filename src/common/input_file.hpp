#pragma once
// The one reader of input files (models, meshes, cases, sweeps, controller,
// scan and wind files, HDF5 data): every input must be a regular file of
// bounded size, checked before a byte is read, so that a directory, a FIFO,
// /dev/zero or a runaway file is refused at once with a message naming it
// (docs/reliability.md lists the limits).
#include <cstdint>
#include <filesystem>
#include <string>

namespace boresight {

/// Largest input file read whole (model, case, sweep, wind, controller, scan,
/// mesh, HDF5 data): 256 MiB. Also the limit of a decompressed *.gz model.
inline constexpr std::uint64_t kMaxInputFileBytes = 256ull << 20;

/// Throws InputError naming `path` unless it names an existing regular file
/// (symlinks followed) of at most `maxBytes` bytes; returns its size. The
/// reasons: no such file, a path too long, permission denied, a directory, a
/// FIFO/device/socket, too large. `what` ("model file", "mesh") leads the
/// reason when not empty.
std::uint64_t checkInputFile(const std::filesystem::path& path, std::uint64_t maxBytes = kMaxInputFileBytes,
                             const std::string& what = "");

/// Read a whole input file after the checks of checkInputFile, without ever
/// blocking (the file is opened non-blocking and checked on the open
/// descriptor) and never reading more than `maxBytes`.
std::string readInputFile(const std::filesystem::path& path, std::uint64_t maxBytes = kMaxInputFileBytes,
                          const std::string& what = "");

/// Throws InputError (file `label`, "line N") unless `text` is valid UTF-8
/// (no overlong forms, surrogates or code points above U+10FFFF) without
/// control characters other than tab, LF and CR (as YAML and XML require):
/// every text input becomes JSON, SQLite and HDF5 strings, which need it.
void checkUtf8(const std::string& text, const std::string& label);

/// `text` for a message: at most `maxChars` bytes (then "..." and the total
/// length), control and non-ASCII bytes as \xNN, in single quotes.
std::string quoteForMessage(const std::string& text, std::size_t maxChars = 60);

/// The same limit in words, "256 MiB", for messages and docs.
std::string describeByteSize(std::uint64_t bytes);

}  // namespace boresight
