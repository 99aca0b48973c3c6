#include "src/cli/output_checks.hpp"

#include <fcntl.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>

#include "src/common/error.hpp"
#include "src/common/format.hpp"
#include "src/common/input_file.hpp"
#include "src/sim/run_output.hpp"

namespace fs = std::filesystem;

namespace boresight::cli {

void checkDurationOption(double v, const std::string& option) {
    if (!std::isfinite(v) || !(v > 0) || v > kMaxDurationOptionS)
        throw InputError("", option,
                         "must be a finite number of seconds in (0, " + formatGeneral(kMaxDurationOptionS) + "], got " +
                             formatGeneral(v));
}

void checkOutputLocation(const std::string& pathIn, const std::string& option, OutputKind kind,
                         std::uint64_t needBytes) {
    if (pathIn.empty()) throw InputError("", option, "empty path");
    const fs::path path = fs::absolute(fs::path(pathIn)).lexically_normal();
    std::error_code ec;
    const fs::file_status st = fs::status(path, ec);
    // Missing, or below a file (ENOTDIR): the walk up below names the file.
    auto absent = [](const std::error_code& e) {
        return e == std::errc::no_such_file_or_directory || e == std::errc::not_a_directory;
    };
    if (ec && !absent(ec)) throw InputError(option, pathIn, "cannot be used: " + ec.message());
    if (fs::exists(st)) {
        if (kind == OutputKind::Folder && !fs::is_directory(st))
            throw InputError(option, pathIn, "exists and is not a folder");
        if (kind == OutputKind::File && fs::is_directory(st))
            throw InputError(option, pathIn, "is a folder; a file name is needed");
    }
    // The folder that will hold the output, or its nearest existing ancestor.
    fs::path dir = (kind == OutputKind::Folder && fs::is_directory(st)) ? path : path.parent_path();
    while (true) {
        const fs::file_status ds = fs::status(dir, ec);
        if (!ec && fs::exists(ds)) {
            if (!fs::is_directory(ds))
                throw InputError(option, pathIn, "cannot be created: " + dir.string() + " is a file, not a folder");
            break;
        }
        if (ec && !absent(ec))
            throw InputError(option, pathIn, "cannot be created: " + dir.string() + ": " + ec.message());
        if (!dir.has_parent_path() || dir.parent_path() == dir)
            throw InputError(option, pathIn, "cannot be created: no existing folder above it");
        dir = dir.parent_path();
    }
    // Writable: a probe file, created and removed.
    const fs::path probe = dir / (".boresight-probe." + std::to_string(::getpid()));
    const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
    if (fd < 0) {
        const int err = errno;
        throw InputError(option, pathIn, "cannot write in " + dir.string() + ": " + std::strerror(err));
    }
    ::close(fd);
    ::unlink(probe.c_str());
    struct statvfs vfs {};
    if (::statvfs(dir.c_str(), &vfs) == 0) {
        const std::uint64_t freeBytes = static_cast<std::uint64_t>(vfs.f_bavail) * vfs.f_frsize;
        const std::uint64_t need = std::max(needBytes, kMinFreeOutputBytes);
        if (freeBytes < need)
            throw InputError(option, pathIn, "the file system of " + dir.string() + " has " +
                                                 describeByteSize(freeBytes) + " free, less than the " +
                                                 describeByteSize(need) + " the output needs");
    }
}

void prepareRunOutput(const std::string& dir, const std::string& option) {
    checkOutputLocation(dir, option, OutputKind::Folder);
    sim::removeStaleRunFolders(dir);
}

}  // namespace boresight::cli
