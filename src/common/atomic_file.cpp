#include "src/common/atomic_file.hpp"

#include <fcntl.h>
#include <openssl/evp.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include "src/common/error.hpp"
#include "src/common/input_file.hpp"

namespace fs = std::filesystem;

namespace boresight {
namespace {

fs::path makeTempPath(const fs::path& target) {
    static std::atomic<unsigned> counter{0};
    fs::path dir = target.parent_path();
    std::string name = "." + target.filename().string() + ".tmp." +
                       std::to_string(::getpid()) + "." + std::to_string(counter++);
    return dir.empty() ? fs::path(name) : dir / name;
}

void fsyncPath(const fs::path& p, bool directory) {
    int fd = ::open(p.c_str(), directory ? (O_RDONLY | O_DIRECTORY) : O_RDONLY);
    if (fd < 0) return;  // best effort (e.g. directory fsync unsupported)
    ::fsync(fd);
    ::close(fd);
}

void renameInto(const fs::path& from, const fs::path& to) {
    if (std::rename(from.c_str(), to.c_str()) != 0) {
        std::string err = std::strerror(errno);
        std::error_code ec;
        fs::remove(from, ec);
        throw RunError("cannot write " + to.string() + ": " + err);
    }
    fs::path dir = to.parent_path();
    fsyncPath(dir.empty() ? fs::path(".") : dir, true);
}

void ensureParent(const fs::path& path) {
    fs::path dir = path.parent_path();
    if (dir.empty()) return;
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) throw RunError("cannot create directory " + dir.string() + ": " + ec.message());
}

}  // namespace

void writeFileAtomic(const fs::path& path, const std::string& content) {
    ensureParent(path);
    fs::path tmp = makeTempPath(path);
    {
        std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
        if (!out) throw RunError("cannot write " + path.string() + ": cannot create temporary file");
        out.write(content.data(), static_cast<std::streamsize>(content.size()));
        out.flush();
        if (!out) {
            std::error_code ec;
            fs::remove(tmp, ec);
            throw RunError("cannot write " + path.string() + ": write failed (disk full?)");
        }
    }
    fsyncPath(tmp, false);
    renameInto(tmp, path);
}

AtomicFile::AtomicFile(fs::path target) : target_(std::move(target)) {
    ensureParent(target_);
    temp_ = makeTempPath(target_);
}

AtomicFile::~AtomicFile() {
    if (!committed_) {
        std::error_code ec;
        fs::remove(temp_, ec);
    }
}

void AtomicFile::commit() {
    if (committed_) return;
    if (!fs::exists(temp_)) throw RunError("cannot write " + target_.string() + ": nothing was written");
    fsyncPath(temp_, false);
    renameInto(temp_, target_);
    committed_ = true;
}

// The checked reader of src/common/input_file (regular file, bounded size).
std::string readFile(const fs::path& path) { return readInputFile(path); }

namespace {
std::string hexDigest(const unsigned char* md, unsigned len) {
    static const char* hex = "0123456789abcdef";
    std::string s;
    s.reserve(2 * len);
    for (unsigned i = 0; i < len; ++i) {
        s.push_back(hex[md[i] >> 4]);
        s.push_back(hex[md[i] & 15]);
    }
    return s;
}
}  // namespace

std::string sha256String(const std::string& data) {
    unsigned char md[EVP_MAX_MD_SIZE];
    unsigned len = 0;
    EVP_Digest(data.data(), data.size(), md, &len, EVP_sha256(), nullptr);
    return hexDigest(md, len);
}

std::string sha256File(const fs::path& path) { return sha256String(readFile(path)); }

}  // namespace boresight
