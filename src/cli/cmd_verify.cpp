// boresight verify: one case with both solvers, compared.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>

#include "src/cli/common_options.hpp"
#include "src/cli/progress.hpp"
#include "src/cli/registry.hpp"
#include "src/common/error.hpp"
#include "src/sim/run_output.hpp"
#include "src/sim/verify.hpp"

namespace fs = std::filesystem;

namespace boresight::cli {
namespace {

struct VerifyArgs {
    std::string casePath, out, json, tolerance = "3%";
    DurationOption duration;
    bool quiet = false;
};

/// "3%" or "0.03" -> 0.03; InputError naming --tolerance otherwise.
double parseTolerance(const std::string& text) {
    std::string t = text;
    double scale = 1;
    if (!t.empty() && t.back() == '%') {
        t.pop_back();
        scale = 0.01;
    }
    char* end = nullptr;
    const double v = t.empty() ? NAN : std::strtod(t.c_str(), &end);
    if (t.empty() || *end != '\0' || !std::isfinite(v) || !(v > 0))
        throw InputError("", "--tolerance", "expected a positive fraction (0.03) or percentage (3%), got '" + text + "'");
    return v * scale;
}

void run(const VerifyArgs& a) {
    const double tol = parseTolerance(a.tolerance);
    const sim::CaseSpec c = sim::loadCase(a.casePath);
    sim::PrepareOptions po;
    po.durationS = a.duration.get();
    if (!a.out.empty()) {
        sim::checkRunDirectory((fs::path(a.out) / "nonlinear").string(), "--out");
        sim::checkRunDirectory((fs::path(a.out) / "modal").string(), "--out");
    }
    Progress progress(c.name + " (verify)", a.quiet);
    const sim::VerifyReport r = sim::verifySolvers(c, tol, po, [&](double t, double total, double wall) {
        char detail[96];
        std::snprintf(detail, sizeof detail, "t=%.1f/%.1f s", t, total);
        progress.update(t / total, detail, -1);
        (void)wall;
    });
    progress.finish(c.name + ": both solvers done");
    if (!a.out.empty()) {
        sim::writeRunDirectory((fs::path(a.out) / "nonlinear").string(), r.nonlinear.prepared.spec,
                               r.nonlinear.result, r.nonlinear.provenance);
        sim::writeRunDirectory((fs::path(a.out) / "modal").string(), r.modal.prepared.spec, r.modal.result,
                               r.modal.provenance);
    }
    std::cout << "Case " << c.name << " (" << c.file << "), " << r.nonlinear.prepared.spec.durationS
              << " s, statistics after " << r.nonlinear.prepared.spec.settlingS << " s\n"
              << sim::verifyTable(r);
    if (!a.json.empty()) writeOutput(a.json, sim::verifyJson(r).dump(2) + "\n");
    for (const sim::CaseRun* cr : {&r.nonlinear, &r.modal})
        if (!cr->result.ok())
            std::cerr << "boresight: " << sim::solverName(cr->result.solver) << " run: " << cr->result.error << "\n";
    if (!r.pass) exitCode() = kExitRunFailure;
}

CommandRegistrar reg(41, [](CLI::App& app) {
    auto args = std::make_shared<VerifyArgs>();
    CLI::App* cmd = app.add_subcommand(
        "verify",
        "Run one tracking case with the nonlinear and the modal solver and compare the static, dynamic and peak "
        "pointing error, control and residual, XEL and EL. Exit 0 if every dynamic value of the modal run is "
        "within the tolerance of the nonlinear one, 1 if not (or if a run failed), 2 for bad input. "
        "See docs/modal.md.");
    cmd->add_option("CASE", args->casePath, "Case file (YAML); its solver key is ignored")->required();
    args->duration.addTo(*cmd);
    cmd->add_option("--tolerance", args->tolerance,
                    "Largest relative difference of a dynamic value: a fraction (0.03) or a percentage (3%); "
                    "default 3%");
    cmd->add_option("--out", args->out, "Also write both run directories: OUT/nonlinear and OUT/modal");
    cmd->add_option("--json", args->json, "Write the comparison as JSON ('-' = stdout)");
    cmd->add_flag("--quiet", args->quiet, "No progress bar");
    cmd->callback([args]() { run(*args); });
});

}  // namespace
}  // namespace boresight::cli
