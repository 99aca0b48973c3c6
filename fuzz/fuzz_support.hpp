#pragma once
// Shared by the libFuzzer targets (fuzz/README.md): the source tree (for the
// shipped model, cases and wind files the inputs refer to) and the rule that
// decides a finding.
//
// Every target feeds its input to the library the way the CLI would and
// accepts exactly two outcomes: success, or InputError (exit code 2 in the
// CLI). Anything else (a crash, a sanitizer report, a timeout, memory beyond
// -rss_limit_mb, or any other exception escaping: RunError, std::bad_alloc,
// SimTK::Exception, YAML::Exception, nlohmann::json errors) is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "src/common/error.hpp"

#ifndef BORESIGHT_SOURCE_DIR
#error "BORESIGHT_SOURCE_DIR must be defined (fuzz/CMakeLists.txt)"
#endif

namespace boresight::fuzz {

inline std::string sourcePath(const std::string& relative) { return std::string(BORESIGHT_SOURCE_DIR) + "/" + relative; }

inline std::string asText(const std::uint8_t* data, std::size_t size) {
    return std::string(reinterpret_cast<const char*>(data), size);
}

}  // namespace boresight::fuzz

/// Run `body`; InputError is an accepted answer, anything else escapes to
/// libFuzzer (which reports an uncaught exception as a crash).
#define BORESIGHT_FUZZ_ACCEPT_INPUT_ERRORS(body) \
    try {                                        \
        body;                                    \
    } catch (const ::boresight::InputError&) {   \
    }
