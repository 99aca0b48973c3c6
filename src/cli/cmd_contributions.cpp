// boresight contributions: where a case's dynamic pointing error comes from,
// mode by mode (the case run with the modal solver; docs/modal.md).
#include <filesystem>
#include <iostream>

#include "src/cli/common_options.hpp"
#include "src/cli/output_checks.hpp"
#include "src/cli/progress.hpp"
#include "src/cli/registry.hpp"
#include "src/common/atomic_file.hpp"
#include "src/common/error.hpp"
#include "src/common/format.hpp"
#include "src/sim/contributions.hpp"
#include "src/sim/modal_run.hpp"
#include "src/sim/prepare.hpp"

namespace fs = std::filesystem;

namespace boresight::cli {
namespace {

struct ContributionsArgs {
    std::string casePath, out;
    DurationOption duration;
    double minSharePercent = 0.5;
    bool quiet = false;
};

void run(const ContributionsArgs& a) {
    const sim::CaseSpec c = sim::loadCase(a.casePath);
    sim::PrepareOptions po;
    po.solver = sim::Solver::Modal;
    po.durationS = a.duration.get();
    if (!(a.minSharePercent >= 0) || !(a.minSharePercent <= 100))
        throw InputError("", "--min-share", "must be a percentage in [0, 100]");
    if (!a.out.empty()) checkOutputLocation(a.out, "--out", OutputKind::Folder);
    const sim::PreparedCase p = sim::prepareCase(c, po);
    Progress progress(c.name, a.quiet);
    sim::Contributions k;
    const sim::RunResult r = sim::simulateModal(
        p, [&](double t, double total, double) { progress.update(t / total, "", -1); }, &k);
    progress.finish(c.name + ": " + sim::runStatusName(r.status) + ", " + formatShortest(r.simulatedS) +
                    " s simulated with the modal solver in " + formatFixed(r.wallS, 1) + " s");
    if (!r.ok()) throw RunError(c.name + ": the modal run diverged: " + r.error);
    const std::string md = sim::contributionsMarkdown(c.name, r, k, a.minSharePercent / 100);
    std::cout << md << std::flush;
    if (!a.out.empty()) {
        fs::create_directories(a.out);
        writeFileAtomic(fs::path(a.out) / "contributions.json", sim::contributionsJson(c.name, r, k).dump(2) + "\n");
        writeFileAtomic(fs::path(a.out) / "contributions.md", md);
    }
    for (const auto& w : r.warnings) std::cerr << "boresight: warning: " << w << "\n";
}

CommandRegistrar reg(45, [](CLI::App& app) {
    auto args = std::make_shared<ContributionsArgs>();
    CLI::App* cmd = app.add_subcommand(
        "contributions",
        "Where the dynamic pointing error of a tracking case comes from: the case run with the modal solver, the "
        "variance of PE, control and residual (XEL, EL) over the statistics window split into one share per "
        "structural mode (drives free), the servo-controlled axis modes, the static correction of the truncated "
        "modes and the command. share = cov(part, PE) / var(PE): the shares add up to 100 %; 'own' = var(part) / "
        "var(PE), whose sum shows the size of the cross terms. Prints a table; --out writes contributions.json and "
        "contributions.md. docs/modal.md, \"Per-mode contributions\".");
    cmd->add_option("CASE", args->casePath, "Case file (YAML; a tracking case: the modal solver is linear about one pose)")
        ->required();
    cmd->add_option("--out", args->out, "Folder for contributions.json and contributions.md (created)");
    args->duration.addTo(*cmd);
    cmd->add_option("--min-share", args->minSharePercent,
                    "Table rows: modes whose share or own share of XEL or EL reaches this many percent (default 0.5; "
                    "the rest in one line; the JSON has every mode)");
    cmd->add_flag("--quiet", args->quiet, "No progress bar");
    cmd->callback([args]() { run(*args); });
});

}  // namespace
}  // namespace boresight::cli
