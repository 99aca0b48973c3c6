// No heap allocation per step from our code: the global operator new of this
// test binary is replaced by one that, while counting, attributes every
// allocation to its nearest caller that is either ours (a function of
// namespace boresight) or Simbody's (a frame inside a libSimTK library).
// Frames of templates (std::, Eigen::, SimTK:: instantiated in this binary)
// and of libstdc++ are looked through. 1000 integrator steps of a wind run
// on the reference model, after warm-up, must allocate nothing of ours;
// Simbody's own count is printed (docs/performance.md).
#include <gtest/gtest.h>

#include <dlfcn.h>
#include <execinfo.h>

#include <atomic>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <new>
#include <string>

#include "src/common/error.hpp"
#include "src/sim/run_case.hpp"
#include "support/test_util.hpp"

namespace {

constexpr int kMaxFrames = 24;
constexpr std::size_t kFrameCacheSize = 1 << 14;  // classified return addresses (open addressing)
constexpr int kKeptStacks = 4;

struct Counter {
    std::atomic<bool> counting{false};
    bool inHook = false;
    long ours = 0, simbody = 0, unknown = 0;
    void* stacks[kKeptStacks][kMaxFrames];
    int depth[kKeptStacks] = {};
};
Counter g;

enum class Owner { Ours, Simbody, Unknown };
enum class FrameKind : char { Unseen = 0, Ours, Simbody, LookThrough };

/// What one return address belongs to (dladdr is slow: results are cached).
FrameKind frameKind(void* addr) {
    static void* keys[kFrameCacheSize];
    static FrameKind kinds[kFrameCacheSize];
    std::size_t h = (reinterpret_cast<std::uintptr_t>(addr) >> 2) & (kFrameCacheSize - 1);
    for (std::size_t probe = 0; probe < kFrameCacheSize; ++probe, h = (h + 1) & (kFrameCacheSize - 1)) {
        if (kinds[h] != FrameKind::Unseen && keys[h] != addr) continue;
        if (kinds[h] != FrameKind::Unseen) return kinds[h];
        FrameKind k = FrameKind::LookThrough;
        Dl_info info;
        if (dladdr(addr, &info)) {
            const char* obj = info.dli_fname ? info.dli_fname : "";
            // A function of namespace boresight (also const members, lambdas
            // and local statics in one); not a template of another namespace
            // that merely has a boresight type as argument (SimTK::Value<...>).
            const char* sym = info.dli_sname;
            if (std::strstr(obj, "libSimTK")) k = FrameKind::Simbody;
            else if (sym)
                for (const char* prefix : {"_ZN9boresight", "_ZNK9boresight", "_ZZN9boresight", "_ZZNK9boresight"})
                    if (std::strncmp(sym, prefix, std::strlen(prefix)) == 0) k = FrameKind::Ours;
        }
        keys[h] = addr;
        kinds[h] = k;
        return k;
    }
    return FrameKind::LookThrough;  // table full: not expected
}

Owner classify(void* const* frames, int n) {
    // frames[0] is this hook, frames[1] operator new.
    for (int i = 2; i < n; ++i) {
        const FrameKind k = frameKind(frames[i]);
        if (k == FrameKind::Ours) return Owner::Ours;
        if (k == FrameKind::Simbody) return Owner::Simbody;
    }
    return Owner::Unknown;
}

void note() {
    if (!g.counting.load(std::memory_order_relaxed) || g.inHook) return;
    g.inHook = true;
    void* frames[kMaxFrames];
    const int n = backtrace(frames, kMaxFrames);
    switch (classify(frames, n)) {
        case Owner::Ours:
            if (g.ours < kKeptStacks) {
                std::memcpy(g.stacks[g.ours], frames, sizeof frames);
                g.depth[g.ours] = n;
            }
            ++g.ours;
            break;
        case Owner::Simbody: ++g.simbody; break;
        case Owner::Unknown: ++g.unknown; break;
    }
    g.inHook = false;
}

}  // namespace

void* operator new(std::size_t n) {
    note();
    if (void* p = std::malloc(n ? n : 1)) return p;
    throw std::bad_alloc();
}
void* operator new[](std::size_t n) {
    note();
    if (void* p = std::malloc(n ? n : 1)) return p;
    throw std::bad_alloc();
}
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
    note();
    return std::malloc(n ? n : 1);
}
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept {
    note();
    return std::malloc(n ? n : 1);
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace {

using namespace boresight;
namespace fs = std::filesystem;

TEST(StepAllocations, NoneOfOursInAThousandStepsOfAWindRun) {
    boresight::testing::TempDir dir;
    const fs::path c = dir.write(
        "alloc.yaml", "name: alloc\nmodel: " + boresight::testing::sourcePath("models/atlast50-lumped/atlast50-lumped.urdf") +
                          "\npose: {azimuth_deg: 0, elevation_deg: 20}\nduration_s: 12\nsettling_s: 1\n"
                          "output: {rate_hz: 50, frames_hz: 25}\n"
                          "wind: {source: synthetic, speed_ms: 9, spectrum: kaimal, angle_of_attack_deg: 0}\n");
    // The attribution works: an allocation of ours is seen as ours (this
    // needs the binary's symbols, linked with -rdynamic).
    g.counting = true;
    const std::string probe = formatLocation("a file name longer than the small-string buffer", "", "reason");
    g.counting = false;
    ASSERT_GE(g.ours, 1) << "allocations of ours are not recognised: is tests_sim linked with -rdynamic?";
    g.ours = g.simbody = g.unknown = 0;

    const sim::PreparedCase p = sim::prepareCase(sim::loadCase(c.string()));
    sim::Run run(p);
    run.advanceTo(2.0);  // warm-up: first samples, first recorded frame, lazily built caches
    {
        void* warm[4];
        backtrace(warm, 4);  // backtrace loads libgcc on first use (allocates): not while counting
    }
    const long steps0 = run.snapshot().partial.integratorSteps;
    g.counting = true;
    run.advanceTo(7.0);
    g.counting = false;
    const long steps = run.snapshot().partial.integratorSteps - steps0;
    ASSERT_FALSE(run.diverged());
    ASSERT_GE(steps, 1000) << "fewer steps than meant";
    std::printf("[ allocations ] %ld integrator steps: %ld allocations by Simbody, %ld ours, %ld unattributed\n", steps,
                g.simbody, g.ours, g.unknown);
    for (long i = 0; i < std::min<long>(g.ours, kKeptStacks); ++i) {
        std::printf("allocation %ld of ours:\n", i + 1);
        std::fflush(stdout);
        backtrace_symbols_fd(g.stacks[i], g.depth[i], 1);
    }
    EXPECT_EQ(g.ours, 0);
    EXPECT_EQ(g.unknown, 0);
    const sim::RunResult r = run.finish();
    EXPECT_TRUE(r.ok()) << r.error;
}

}  // namespace
