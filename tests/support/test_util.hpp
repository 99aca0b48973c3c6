#pragma once
// Helpers shared by the test executables: temporary folders, running the CLI.
#include <filesystem>
#include <string>
#include <vector>

namespace boresight::testing {

/// A fresh directory under the system temp dir, removed at destruction.
class TempDir {
public:
    TempDir();
    ~TempDir();
    const std::filesystem::path& path() const { return path_; }
    std::filesystem::path operator/(const std::string& name) const { return path_ / name; }
    /// Write a file in the directory and return its path.
    std::filesystem::path write(const std::string& name, const std::string& content) const;

private:
    std::filesystem::path path_;
};

struct CliResult {
    int exitCode = -1;
    std::string out, err;
};

/// Run the boresight binary with arguments (no shell), capturing output.
CliResult runCli(const std::vector<std::string>& args, const std::string& workDir = "");

/// The whole content of a file ("" if it cannot be read).
std::string readText(const std::filesystem::path& p);

/// One entry (codec_name, width, height, nb_read_frames) of the first video
/// stream of `file` as ffprobe reports it: the integer value, -1 if absent;
/// `text` (optional) gets the value as text.
int ffprobeInt(const std::string& file, const std::string& entry, std::string* text = nullptr);

/// Absolute path of a file in the source tree.
std::string sourcePath(const std::string& relative);

}  // namespace boresight::testing
