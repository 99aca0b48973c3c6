#include "support/test_util.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <random>
#include <sstream>

namespace fs = std::filesystem;

namespace boresight::testing {

TempDir::TempDir() {
    std::random_device rd;
    std::mt19937_64 gen(rd() ^ static_cast<unsigned long>(::getpid()));
    for (int i = 0; i < 100; ++i) {
        fs::path p = fs::temp_directory_path() / ("boresight-test-" + std::to_string(gen()));
        if (fs::create_directory(p)) {
            path_ = p;
            return;
        }
    }
    throw std::runtime_error("cannot create a temporary directory");
}

TempDir::~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
}

fs::path TempDir::write(const std::string& name, const std::string& content) const {
    fs::path p = path_ / name;
    fs::create_directories(p.parent_path());
    std::ofstream(p, std::ios::binary) << content;
    return p;
}

int ffprobeInt(const std::string& file, const std::string& entry, std::string* text) {
    const std::string cmd = "ffprobe -v error -select_streams v:0 -count_frames -show_entries "
                            "stream=codec_name,width,height,nb_read_frames -of default=noprint_wrappers=1 '" +
                            file + "'";
    FILE* p = ::popen(cmd.c_str(), "r");
    if (!p) return -1;
    char buf[256];
    std::string out;
    while (std::fgets(buf, sizeof buf, p)) out += buf;
    ::pclose(p);
    const std::size_t at = out.find(entry + "=");
    if (at == std::string::npos) return -1;
    const std::string value = out.substr(at + entry.size() + 1, out.find('\n', at) - at - entry.size() - 1);
    if (text) *text = value;
    return std::atoi(value.c_str());
}

std::string readText(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

CliResult runCli(const std::vector<std::string>& args, const std::string& workDir) {
    TempDir io;
    const fs::path outPath = io / "stdout", errPath = io / "stderr";
    pid_t pid = ::fork();
    if (pid == 0) {
        if (!workDir.empty() && ::chdir(workDir.c_str()) != 0) ::_exit(127);
        FILE* o = std::freopen(outPath.c_str(), "w", stdout);
        FILE* e = std::freopen(errPath.c_str(), "w", stderr);
        (void)o;
        (void)e;
        std::vector<char*> argv;
        std::string bin = BORESIGHT_BINARY;
        argv.push_back(const_cast<char*>(bin.c_str()));
        for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
        argv.push_back(nullptr);
        ::execv(bin.c_str(), argv.data());
        ::_exit(127);
    }
    int status = 0;
    ::waitpid(pid, &status, 0);
    CliResult r;
    r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    r.out = readText(outPath);
    r.err = readText(errPath);
    return r;
}

std::string sourcePath(const std::string& relative) { return (fs::path(BORESIGHT_SOURCE_DIR) / relative).string(); }

std::filesystem::path writeMiniBusStepCase(const TempDir& dir) {
    return dir.write("bus.yaml", "name: mini-bus-step\nmodel: " + sourcePath("models/mini/mini.urdf") +
                                     "\npose: {azimuth_deg: 0, elevation_deg: 40}\nduration_s: 8\nsettling_s: 0.5\n"
                                     "output: {frames_hz: 0}\n"
                                     "overrides: ['bs:compliance[bus_mount]@damping_ratio=0.5']\n"
                                     "excitation:\n"
                                     "  - {type: torque_step, link: bus, axis: [0.766044443118978, 0, -0.642787609686539], "
                                     "torque_nm: 5000, time_s: 2}\n");
}

std::string writeMiniWithoutLegs(const TempDir& dir, const std::string& name, bool rigidMount) {
    std::string xml = readText(sourcePath("models/mini/mini.urdf"));
    auto cut = [&](const std::string& from, const std::string& to) {
        const auto a = xml.find(from), b = xml.find(to, a);
        xml.erase(a, b + to.size() - a);
    };
    if (rigidMount) cut("<bs:compliance joint=\"bus_mount\"", "/>");
    cut("<bs:beam name=\"leg_upper\"", "</bs:beam>");
    cut("<bs:beam name=\"leg_lower\"", "</bs:beam>");
    xml.insert(xml.find("<bs:drive"), "<joint name=\"m2_weld\" type=\"fixed\"><parent link=\"bus\"/><child "
                                      "link=\"m2_unit\"/><origin xyz=\"2.0 0 0\"/></joint>\n");
    dir.write("control.yaml", readText(sourcePath("models/mini/control.yaml")));
    return dir.write(name, xml).string();
}

}  // namespace boresight::testing
