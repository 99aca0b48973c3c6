#include "src/common/input_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>

#include "src/common/error.hpp"
#include "src/common/format.hpp"

namespace fs = std::filesystem;

namespace boresight {
namespace {

std::string lead(const std::string& what, const std::string& reason) {
    return what.empty() ? reason : what + ": " + reason;
}

[[noreturn]] void failErrno(const fs::path& path, int err, const std::string& what) {
    std::string why;
    switch (err) {
        case ENOENT: why = "no such file"; break;
        case ENOTDIR: why = "no such file (a part of the path is not a folder)"; break;
        case ENAMETOOLONG: why = "the path is too long for the file system"; break;
        case EACCES: why = "permission denied"; break;
        case ELOOP: why = "too many levels of symbolic links"; break;
        default: why = std::string("cannot be read: ") + std::strerror(err);
    }
    throw InputError(path.string(), "", lead(what, why));
}

std::uint64_t checkStat(const fs::path& path, const struct stat& st, std::uint64_t maxBytes, const std::string& what) {
    if (S_ISDIR(st.st_mode)) throw InputError(path.string(), "", lead(what, "is a folder, not a file"));
    if (!S_ISREG(st.st_mode))
        throw InputError(path.string(), "",
                         lead(what, std::string("is not a regular file (") +
                                        (S_ISFIFO(st.st_mode)   ? "a FIFO"
                                         : S_ISCHR(st.st_mode)  ? "a character device"
                                         : S_ISBLK(st.st_mode)  ? "a block device"
                                         : S_ISSOCK(st.st_mode) ? "a socket"
                                                                : "not a file") +
                                        "); inputs must be ordinary files"));
    const std::uint64_t size = static_cast<std::uint64_t>(st.st_size);
    if (size > maxBytes)
        throw InputError(path.string(), "",
                         lead(what, "is " + describeByteSize(size) + ", larger than the limit of " +
                                        describeByteSize(maxBytes) + " for an input file"));
    return size;
}

}  // namespace

void checkUtf8(const std::string& text, const std::string& label) {
    const auto* p = reinterpret_cast<const unsigned char*>(text.data());
    const std::size_t n = text.size();
    std::size_t line = 1;
    for (std::size_t i = 0; i < n;) {
        const unsigned char c = p[i];
        if (c < 0x80) {
            if (c == '\n') ++line;
            // YAML and XML both exclude the C0 controls but tab, LF and CR
            // (yaml-cpp turned a NUL in a quoted scalar into invalid UTF-8).
            if ((c < 0x20 && c != '\t' && c != '\n' && c != '\r') || c == 0x7F) {
                char hex[8];
                std::snprintf(hex, sizeof hex, "0x%02X", c);
                throw InputError(label, "line " + std::to_string(line),
                                 std::string("control character ") + hex + " at offset " + std::to_string(i) +
                                     "; text inputs may hold tab, line feed and carriage return only");
            }
            ++i;
            continue;
        }
        std::size_t len = 0;
        unsigned cp = 0, min = 0;
        if ((c & 0xE0) == 0xC0) len = 2, cp = c & 0x1F, min = 0x80;
        else if ((c & 0xF0) == 0xE0) len = 3, cp = c & 0x0F, min = 0x800;
        else if ((c & 0xF8) == 0xF0) len = 4, cp = c & 0x07, min = 0x10000;
        bool ok = len != 0 && i + len <= n;
        for (std::size_t k = 1; ok && k < len; ++k) {
            ok = (p[i + k] & 0xC0) == 0x80;
            cp = (cp << 6) | (p[i + k] & 0x3F);
        }
        ok = ok && cp >= min && cp <= 0x10FFFF && !(cp >= 0xD800 && cp <= 0xDFFF);
        if (!ok) {
            char hex[8];
            std::snprintf(hex, sizeof hex, "0x%02X", c);
            throw InputError(label, "line " + std::to_string(line),
                             std::string("invalid UTF-8 (byte ") + hex + " at offset " + std::to_string(i) +
                                 "); text inputs must be UTF-8");
        }
        i += len;
    }
}

std::string quoteForMessage(const std::string& text, std::size_t maxChars) {
    std::string out = "'";
    const std::size_t shown = std::min(text.size(), maxChars);
    for (std::size_t i = 0; i < shown; ++i) {
        const unsigned char c = static_cast<unsigned char>(text[i]);
        if (c >= 0x20 && c < 0x7F) {
            out += static_cast<char>(c);
        } else {
            char hex[8];
            std::snprintf(hex, sizeof hex, "\\x%02X", c);
            out += hex;
        }
    }
    out += "'";
    if (shown < text.size()) out += "... (" + std::to_string(text.size()) + " characters)";
    return out;
}

std::string describeByteSize(std::uint64_t bytes) {
    const double b = static_cast<double>(bytes);
    if (bytes >= (1ull << 30)) return formatGeneral(b / (1ull << 30), 4) + " GiB";
    if (bytes >= (1ull << 20)) return formatGeneral(b / (1ull << 20), 4) + " MiB";
    if (bytes >= (1ull << 10)) return formatGeneral(b / (1ull << 10), 4) + " KiB";
    return std::to_string(bytes) + " bytes";
}

std::uint64_t checkInputFile(const fs::path& path, std::uint64_t maxBytes, const std::string& what) {
    if (path.empty()) throw InputError("", "", lead(what, "empty file name"));
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0) failErrno(path, errno, what);
    return checkStat(path, st, maxBytes, what);
}

std::string readInputFile(const fs::path& path, std::uint64_t maxBytes, const std::string& what) {
    if (path.empty()) throw InputError("", "", lead(what, "empty file name"));
    // O_NONBLOCK: opening a FIFO must not wait for a writer; the descriptor is
    // checked before anything is read from it.
    const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0) failErrno(path, errno, what);
    struct Closer {
        int fd;
        ~Closer() { ::close(fd); }
    } closer{fd};
    struct stat st {};
    if (::fstat(fd, &st) != 0) failErrno(path, errno, what);
    const std::uint64_t size = checkStat(path, st, maxBytes, what);
    std::string text;
    text.reserve(static_cast<std::size_t>(size));
    static constexpr std::size_t kChunk = 1 << 16;
    char buf[kChunk];
    while (true) {
        const ssize_t n = ::read(fd, buf, kChunk);
        if (n < 0) {
            if (errno == EINTR) continue;
            failErrno(path, errno, what);
        }
        if (n == 0) break;
        // A file that grows while being read is refused at the limit too.
        if (text.size() + static_cast<std::size_t>(n) > maxBytes)
            throw InputError(path.string(), "",
                             lead(what, "grew beyond the limit of " + describeByteSize(maxBytes) + " while being read"));
        text.append(buf, static_cast<std::size_t>(n));
    }
    return text;
}

}  // namespace boresight
