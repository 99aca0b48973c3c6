// The hostile-input regression corpus (tests/data/hostile/corpus.yaml,
// docs/reliability.md): every input that once crashed, hung, blew up memory,
// exited 1 or was silently accepted is replayed through the CLI; each must
// exit with its code and name the file, place and reason. Plus the inputs
// that cannot be committed as files: a FIFO, /dev/zero, a path too long, an
// impossible --out, the leftovers of a killed run.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "support/test_util.hpp"

namespace fs = std::filesystem;

namespace boresight::cli {
namespace {

const std::string kDir = std::string(BORESIGHT_TEST_DATA_DIR) + "/hostile";

/// Ceiling on one command of the corpus: each is refused before any work,
/// so this only tells a hang (a FIFO read, an endless parse) from an answer.
constexpr int kHangSeconds = 20;

/// runCli with a deadline: a command still running after kHangSeconds is
/// killed and reported as exit code -1 (a hang, whatever the input).
testing::CliResult runBounded(const std::vector<std::string>& args) {
    testing::TempDir io;
    const fs::path outPath = io / "stdout", errPath = io / "stderr";
    const pid_t pid = ::fork();
    if (pid == 0) {
        if (!std::freopen(outPath.c_str(), "w", stdout) || !std::freopen(errPath.c_str(), "w", stderr)) ::_exit(127);
        std::vector<char*> argv;
        std::string bin = BORESIGHT_BINARY;
        argv.push_back(bin.data());
        std::vector<std::string> copy = args;
        for (auto& a : copy) argv.push_back(a.data());
        argv.push_back(nullptr);
        ::execv(bin.c_str(), argv.data());
        ::_exit(127);
    }
    testing::CliResult r;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(kHangSeconds);
    int status = 0;
    while (true) {
        const pid_t done = ::waitpid(pid, &status, WNOHANG);
        if (done == pid) {
            r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
            break;
        }
        if (std::chrono::steady_clock::now() > deadline) {
            ::kill(pid, SIGKILL);
            ::waitpid(pid, &status, 0);
            r.exitCode = -1;
            break;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    r.out = testing::readText(outPath);
    r.err = testing::readText(errPath);
    return r;
}

std::string substitute(std::string s, const std::string& tmp) {
    for (const auto& [key, value] : {std::pair<std::string, std::string>{"{dir}", kDir}, {"{tmp}", tmp}})
        for (std::size_t p; (p = s.find(key)) != std::string::npos;) s.replace(p, key.size(), value);
    return s;
}

TEST(HostileInputs, CorpusEntriesGiveTheirExitCodeAndMessage) {
    const YAML::Node corpus = YAML::LoadFile(kDir + "/corpus.yaml");
    ASSERT_TRUE(corpus.IsSequence());
    ASSERT_GE(corpus.size(), 20u);
    for (const YAML::Node& e : corpus) {
        const std::string name = e["name"].as<std::string>();
        testing::TempDir tmp;
        std::vector<std::string> args;
        for (const YAML::Node& a : e["args"]) args.push_back(substitute(a.as<std::string>(), tmp.path().string()));
        const testing::CliResult r = runBounded(args);
        EXPECT_EQ(r.exitCode, e["exit"].as<int>()) << name << " (before the fix: " << e["before"].as<std::string>()
                                                    << "): " << r.err;
        const std::string output = r.out + r.err;
        for (const YAML::Node& s : e["output"]) {
            const std::string want = substitute(s.as<std::string>(), tmp.path().string());
            EXPECT_NE(output.find(want), std::string::npos) << name << ": expected '" << want << "' in: " << output;
        }
        EXPECT_EQ(r.err.find("internal error"), std::string::npos) << name << ": " << r.err;
    }
}

TEST(HostileInputs, FifoAndDeviceAsModelAreRefusedAtOnce) {
    testing::TempDir dir;
    const fs::path fifo = dir / "model.urdf";
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    testing::CliResult r = runBounded({"modes", fifo.string()});
    EXPECT_EQ(r.exitCode, 2) << r.err;  // -1: it blocked waiting for a writer
    EXPECT_NE(r.err.find(fifo.string()), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("a FIFO"), std::string::npos) << r.err;

    r = runBounded({"modes", "/dev/zero"});
    EXPECT_EQ(r.exitCode, 2) << r.err;  // -1 or a signal: it read until memory ran out
    EXPECT_NE(r.err.find("/dev/zero"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("a character device"), std::string::npos) << r.err;

    // A case whose model is /dev/zero: the case names its key.
    const fs::path c = dir.write("case.yaml", "model: /dev/zero\npose: {elevation_deg: 45}\n");
    r = runBounded({"run", c.string(), "--out", (dir / "run").string()});
    EXPECT_EQ(r.exitCode, 2) << r.err;
    EXPECT_NE(r.err.find("key 'model'"), std::string::npos) << r.err;
}

TEST(HostileInputs, PathTooLongIsAnInputError) {
    const std::string longPath = "/tmp/" + std::string(5000, 'x') + ".urdf";
    testing::CliResult r = runBounded({"modes", longPath});
    EXPECT_EQ(r.exitCode, 2) << r.err;
    EXPECT_NE(r.err.find("too long"), std::string::npos) << r.err;
    testing::TempDir dir;
    const fs::path c = dir.write("case.yaml", "model: " + longPath + "\npose: {elevation_deg: 45}\n");
    r = runBounded({"run", c.string(), "--out", (dir / "run").string()});
    EXPECT_EQ(r.exitCode, 2) << r.err;
    EXPECT_NE(r.err.find("key 'model'"), std::string::npos) << r.err;
}

TEST(HostileInputs, ImpossibleOutIsRefusedBeforeTheRun) {
    // A 1000 s case: refused before the model is even built.
    testing::TempDir dir;
    const fs::path c = dir.write("case.yaml", "model: " + testing::sourcePath("models/mini/mini.urdf") +
                                                  "\npose: {elevation_deg: 45}\nduration_s: 1000\n");
    const fs::path file = dir.write("a-file", "x");
    for (const std::string& out : {(file / "run").string(), std::string("/proc/boresight-run")}) {
        const testing::CliResult r = runBounded({"run", c.string(), "--out", out});
        EXPECT_EQ(r.exitCode, 2) << out << ": " << r.err;
        EXPECT_NE(r.err.find("--out"), std::string::npos) << r.err;
    }
    // A campaign: refused before any case runs.
    const fs::path sweep = dir.write("sweep.yaml", "campaign: c\nbase: " + c.string() +
                                                       "\naxes:\n  pose.elevation_deg: [30, 40]\n");
    testing::CliResult r = runBounded({"campaign", sweep.string(), "--out", (file / "campaign").string()});
    EXPECT_EQ(r.exitCode, 2) << r.err;
    EXPECT_NE(r.err.find("is a file, not a folder"), std::string::npos) << r.err;
    // A render: refused before anything is drawn.
    r = runBounded({"render-model", testing::sourcePath("models/mini/mini.urdf"), "--out", (file / "m.png").string()});
    EXPECT_EQ(r.exitCode, 2) << r.err;
    EXPECT_NE(r.err.find("is a file, not a folder"), std::string::npos) << r.err;
}

/// A PID that is surely not alive: a child that has exited and been reaped.
pid_t deadPid() {
    const pid_t pid = ::fork();
    if (pid == 0) ::_exit(0);
    int status = 0;
    ::waitpid(pid, &status, 0);
    return pid;
}

TEST(HostileInputs, LeftoversOfKilledRunsAreRemovedBeforeANewRun) {
    testing::TempDir dir;
    const fs::path c = dir.write("case.yaml", "model: " + testing::sourcePath("models/mini/mini.urdf") +
                                                  "\npose: {elevation_deg: 45}\nduration_s: 0.2\n");
    const pid_t dead = deadPid();
    const fs::path partial = dir / (".run.partial." + std::to_string(dead));
    const fs::path old = dir / (".run.old." + std::to_string(dead));
    const fs::path live = dir / (".run.partial." + std::to_string(::getpid()));  // ours, alive: kept
    const fs::path other = dir / (".other.partial." + std::to_string(dead));     // another run's: kept
    for (const fs::path& p : {partial, old, live, other}) {
        fs::create_directories(p);
        std::ofstream(p / "timeseries.h5") << "half";
    }
    std::ofstream(old / "summary.json") << "{}";
    fs::create_directories(dir / "run");
    std::ofstream(dir / "run" / "summary.json") << "{}";  // the previous run is in place: .old is garbage
    const testing::CliResult r = runBounded({"run", c.string(), "--out", (dir / "run").string(), "--quiet"});
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_FALSE(fs::exists(partial));
    EXPECT_FALSE(fs::exists(old));
    EXPECT_TRUE(fs::exists(live));
    EXPECT_TRUE(fs::exists(other));
    EXPECT_TRUE(fs::exists(dir / "run" / "timeseries.h5"));
}

}  // namespace
}  // namespace boresight::cli
