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

/// A case file `bus.yaml` in `dir`: the mini model at AZ 0, EL 40 with a
/// torque step on the bus about the horizontal site axis perpendicular to
/// both drive axes (the bus frame's (cos 40, 0, -sin 40)): the bearings take
/// it, not the drives, so the servo hardly moves (control XEL 0.006" of
/// 0.32"), and the bus tilts on its mount compliance (heavily damped here, so
/// the tilt follows the load quasi-statically). The XEL pointing error is that
/// tilt, ~ 1 / stiffness (the sensitivity tests' known elasticity).
std::filesystem::path writeMiniBusStepCase(const TempDir& dir);

/// The mini telescope (models/mini/mini.urdf) without its two M2 legs, the
/// M2 unit welded to the BUS, written as `name` into `dir` with the mini
/// control.yaml beside it; returns its path. With `rigidMount` the BUS mount
/// compliance goes too (a rigid structure: the line of sight is fixed by the
/// encoders); without, the BUS sags on it under gravity (4.6" cos EL) and,
/// without the stiff legs, the integrator takes long steps.
std::string writeMiniWithoutLegs(const TempDir& dir, const std::string& name, bool rigidMount);

/// Absolute path of a file in the source tree.
std::string sourcePath(const std::string& relative);

}  // namespace boresight::testing
