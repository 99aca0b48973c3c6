// Benchmark of `boresight render RUN_DIR`: frames per second at 1280x720 for
// the reference model, with the default settings (4x multisampling, shadows)
// and with --samples 1 --no-shadows. Measures, never asserts.
//
// A short run of the model (EL 60, a torque step on the dish) is made first
// in a temporary directory; then, per setting, (a) the whole command path
// (frame states, drawing, read-back, H.264 encoding by ffmpeg) and (b) the
// drawing and read-back alone.
//
// Usage (from the repository root): build/bench/bench_render [--model FILE]
//        [--frames N] [--size WxH] [--repeat R] [--keep DIR]
// Each measurement is repeated R times (default 2) and the fastest is
// reported with all values: the machine may be shared (the load average is
// printed).
#include <unistd.h>

#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <thread>

#include "src/common/atomic_file.hpp"
#include "src/common/error.hpp"
#include "src/sim/case_spec.hpp"
#include "src/sim/run_case.hpp"
#include "src/sim/run_output.hpp"
#include "viz/render_run.hpp"
#include "viz/renderer.hpp"

#include "bench/machine.hpp"

namespace fs = std::filesystem;
using namespace boresight;

namespace {

using bench::cpuModel;
using bench::loadAverage;
using bench::seconds;

struct Setting {
    const char* name;
    int samples;
    bool shadows;
    const char* flags;
};

}  // namespace

int main(int argc, char** argv) {
    std::string modelPath = "models/atlast50/atlast50.urdf", keep, size = "1280x720";
    int frames = 45, repeat = 2;
    CLI::App app("Frames per second of `boresight render` at a size, default and fast settings (docs/performance.md)");
    app.add_option("--model", modelPath, "Model file (default models/atlast50/atlast50.urdf)");
    app.add_option("--frames", frames, "Frames per measurement (default 45)");
    app.add_option("--size", size, "Frame size WxH (default 1280x720)");
    app.add_option("--keep", keep, "Keep the run and the videos in this folder");
    app.add_option("--repeat", repeat, "Measurements per setting, the fastest reported (default 2)");
    CLI11_PARSE(app, argc, argv);
    repeat = std::max(1, repeat);
    if (frames < 2) frames = 2;
    try {
        if (!fs::exists(modelPath)) throw InputError(modelPath, "", "no such model file (run from the repository root "
                                                                    "or pass --model)");
        const fs::path dir = keep.empty() ? fs::temp_directory_path() / ("bench-render-" + std::to_string(::getpid()))
                                          : fs::path(keep);
        fs::create_directories(dir);
        const double fps = 30;
        const double runS = frames / fps + 0.5;
        char caseText[1024];
        std::snprintf(caseText, sizeof caseText,
                      "name: bench-render\nmodel: %s\ntype: tracking\npose: {azimuth_deg: 0, elevation_deg: 60}\n"
                      "duration_s: %.3f\nsettling_s: 0.2\n"
                      "excitation:\n  - {type: torque_step, link: bus, axis: [0, 0, 1], torque_nm: 2e6, time_s: 0.2}\n",
                      fs::absolute(modelPath).c_str(), runS);
        const fs::path casePath = dir / "case.yaml";
        writeFileAtomic(casePath, caseText);

        const unsigned cores = std::thread::hardware_concurrency();
        std::printf("bench_render: machine: %u cores (nproc %ld), CPU %s, load average %s\n", cores,
                    ::sysconf(_SC_NPROCESSORS_ONLN), cpuModel().c_str(), loadAverage().c_str());
        auto t0 = std::chrono::steady_clock::now();
        const sim::CaseSpec c = sim::loadCase(casePath.string());
        const sim::CaseRun r = sim::runCase(c);
        const fs::path runDir = dir / "run";
        sim::writeRunDirectory(runDir.string(), c, r.result, r.provenance);
        std::printf("bench_render: run of %s, %.2f s simulated (status %s) in %.2f s\n", modelPath.c_str(), runS,
                    sim::runStatusName(r.result.status), seconds(t0));

        const viz::RunRecord run = viz::loadRunRecord(runDir.string());
        const viz::RunModel model = viz::loadRunModel(run, false);
        const model::BuiltSystem& sys = *model.system;

        const Setting settings[] = {{"default (4x MSAA, shadows)", 4, true, ""},
                                    {"--samples 1 --no-shadows", 1, false, " --samples 1 --no-shadows"},
                                    {"--samples 1 (shadows)", 1, true, " --samples 1"},
                                    {"--no-shadows (4x MSAA)", 4, false, " --no-shadows"}};
        std::string gl;
        for (const Setting& st : settings) {
            viz::RunRenderOptions o;
            const std::size_t x = size.find('x');
            o.sequence.render.width = std::atoi(size.substr(0, x).c_str());
            o.sequence.render.height = std::atoi(size.substr(x + 1).c_str());
            o.sequence.render.samples = st.samples;
            o.sequence.render.shadows = st.shadows;
            o.sequence.exaggeration = 1000;
            o.sequence.showTime = true;
            o.sequence.fps = fps;
            o.sequence.progressLabel = "bench_render";
            o.end = (frames - 1) / fps;

            // (a) the command path, to an MP4; (b) drawing and read-back only.
            const std::string out = (dir / "bench.mp4").string();
            viz::RunWindow w;
            w.end = o.end;
            w.fps = fps;
            const viz::RunFramePlan plan = viz::planRunFrames(run.frames.time, w);
            double bestCommand = 0, bestDraw = 0;
            std::string commandAll, drawAll;
            int nFrames = 0, width = 0, height = 0;
            for (int rep = 0; rep < repeat; ++rep) {
                const viz::RenderStats s = viz::renderRun(sys, run, o, out);
                gl = s.glRenderer;
                nFrames = s.frames;
                width = s.width;
                height = s.height;
                bestCommand = std::max(bestCommand, s.framesPerSecond);
                char b[32];
                std::snprintf(b, sizeof b, "%s%.2f", rep ? " " : "", s.framesPerSecond);
                commandAll += b;

                viz::Renderer renderer(sys, o.sequence.render);
                const viz::CameraPath path = viz::planRunCamera(sys, renderer.scene(), run.frames, plan, o.sequence);
                renderer.setSceneBounds(path.lo, path.hi);
                renderer.render(viz::calcBodyPoses(sys, viz::calcRunFrameState(sys, run.frames, plan.frames[0])),
                                path.cameras[0]);  // warm-up (shader compilation)
                t0 = std::chrono::steady_clock::now();
                for (std::size_t i = 0; i < plan.frames.size(); ++i) {
                    const SimTK::State fs = viz::calcRunFrameState(sys, run.frames, plan.frames[i]);
                    renderer.render(viz::calcDrawPoses(sys, fs, viz::DeformationReference::Rigid, nullptr, 1000),
                                    path.cameras[i]);
                }
                const double drawFps = plan.frames.size() / seconds(t0);
                bestDraw = std::max(bestDraw, drawFps);
                std::snprintf(b, sizeof b, "%s%.2f", rep ? " " : "", drawFps);
                drawAll += b;
            }
            std::printf("bench_render: %-28s %d frames %dx%d: command %.2f fps (%.1f ms/frame incl. H.264; runs: %s), "
                        "drawing+read-back %.2f fps (%.1f ms/frame; runs: %s)\n",
                        st.name, nFrames, width, height, bestCommand, 1e3 / bestCommand, commandAll.c_str(), bestDraw,
                        1e3 / bestDraw, drawAll.c_str());
            std::printf("bench_render:   command: boresight render RUN_DIR --out x.mp4 --size %s --fps %.0f --end %.4g "
                        "--exaggerate 1000%s\n",
                        size.c_str(), fps, *o.end, st.flags);
        }
        std::printf("bench_render: OpenGL: %s\n", gl.c_str());
        if (keep.empty()) fs::remove_all(dir);
    } catch (const InputError& e) {
        std::cerr << "bench_render: error: " << e.what() << "\n";
        return 2;
    } catch (const std::exception& e) {
        std::cerr << "bench_render: failed: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
