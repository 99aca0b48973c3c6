// Count heap allocations while gCountAllocations is set: malloc is interposed
// for the test executable (glibc), so every allocation of the process, from
// Eigen or operator new, passes here. Under AddressSanitizer, which owns
// malloc (an interposed malloc that bypasses it breaks its start-up), the
// count comes from the sanitizer's allocation hook instead; a test asserts
// kAllocationHookInstalled != 0 there.
//
// Defines malloc: include it in exactly one source file of a test executable.
#pragma once

#include <cstddef>

#if defined(__SANITIZE_ADDRESS__)
#define BORESIGHT_TEST_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define BORESIGHT_TEST_ASAN 1
#endif
#endif
#ifdef BORESIGHT_TEST_ASAN
#include <sanitizer/allocator_interface.h>
#endif

namespace {
bool gCountAllocations = false;
long gAllocations = 0;
}  // namespace
#ifdef BORESIGHT_TEST_ASAN
namespace {
void countAllocation(const volatile void*, std::size_t) {
    if (gCountAllocations) ++gAllocations;
}
void ignoreFree(const volatile void*) {}
const int kAllocationHookInstalled = __sanitizer_install_malloc_and_free_hooks(countAllocation, ignoreFree);
}  // namespace
#else
extern "C" void* __libc_malloc(std::size_t);
extern "C" void* malloc(std::size_t n) {
    if (gCountAllocations) ++gAllocations;
    return __libc_malloc(n);
}
#endif
