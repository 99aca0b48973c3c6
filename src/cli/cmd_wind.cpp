// boresight wind: wind data — block statistics and classes of measured
// series (wind blocks), and synthetic turbulent wind (wind synth).
#include <cstdio>
#include <iostream>
#include <sstream>

#include "src/cli/common_options.hpp"
#include "src/cli/registry.hpp"
#include "src/cli/study_options.hpp"
#include "src/cli/output_checks.hpp"
#include "src/common/error.hpp"
#include "src/common/units.hpp"
#include "wind/wind_blocks.hpp"
#include "wind/wind_reader.hpp"
#include "wind/wind_synth.hpp"

namespace boresight::cli {
namespace {

struct BlocksArgs {
    std::vector<std::string> files;
    double blockS = 1000;
    double classStep = 1;
    double maxMissing = 0.05;
    std::string columns;
    std::string format = "auto";
    std::string json;
    double maxGapS = 1.0;
    double spikeK = 7.0;
    double spikeWindowS = 5.0;
    double spikeFloor = 0.5;
    bool keepSpikes = false;
    bool noDespike = false;
};

void runBlocks(const BlocksArgs& a) {
    wind::ReadOptions ro;
    ro.format = wind::parseFileFormat(a.format);
    ro.columns = wind::parseColumnMap(a.columns);
    ro.quality.maxGapS = a.maxGapS;
    ro.quality.spikes.enabled = !a.noDespike;
    ro.quality.spikes.k = a.spikeK;
    ro.quality.spikes.windowS = a.spikeWindowS;
    ro.quality.spikes.floorMs = a.spikeFloor;
    ro.quality.spikes.replace = !a.keepSpikes;
    if (!(a.maxGapS >= 0)) throw InputError("", "--max-gap-s", "must be zero or a positive number of seconds");
    if (!(a.spikeK > 0)) throw InputError("", "--spike-k", "must be positive");
    if (!(a.spikeWindowS > 0)) throw InputError("", "--spike-window-s", "must be positive");
    if (!(a.spikeFloor >= 0)) throw InputError("", "--spike-floor", "must be zero or positive");
    wind::BlockOptions bo;
    bo.blockS = a.blockS;
    bo.classStepMs = a.classStep;
    bo.maxMissingFraction = a.maxMissing;
    // Check the block options before the (longer) file reading.
    if (!(a.blockS > 0)) throw InputError("", "--block-s", "block length must be a positive number of seconds");
    wind::WindSeries s = wind::readWindFiles(a.files, ro);
    wind::BlockCatalog cat = wind::calcBlockCatalog(s, bo);
    // With --json - the table goes to stderr so that stdout is pure JSON.
    (a.json == "-" ? std::cerr : std::cout) << wind::formatBlockTable(s, cat);
    if (!a.json.empty()) {
        nlohmann::json j = wind::catalogToJson(s, cat);
        j["options"]["max_gap_s"] = a.maxGapS;
        j["options"]["format"] = a.format;
        j["options"]["columns"] = ro.columns;
        j["options"]["spikes"] = {{"enabled", ro.quality.spikes.enabled},
                                  {"k", ro.quality.spikes.k},
                                  {"window_s", ro.quality.spikes.windowS},
                                  {"max_run", ro.quality.spikes.maxRun},
                                  {"floor_ms", ro.quality.spikes.floorMs},
                                  {"replace", ro.quality.spikes.replace}};
        writeOutput(a.json, j.dump(2) + "\n");
        if (a.json != "-") std::cout << "\nCatalog written to " << a.json << "\n";
    }
}

struct SynthArgs {
    double speed = 0;
    double duration = 0;
    double rate = 20;
    std::string spectrum = "kaimal";
    double ti = 0;
    double lengthScale = 0;
    CLI::Option* tiOpt = nullptr;
    CLI::Option* lengthOpt = nullptr;
    double height = 10;
    double directionDeg = 270;
    std::uint64_t seed = 1;
    std::string out;
};

void runSynth(const SynthArgs& a) {
    wind::SynthOptions o;
    o.speedMs = a.speed;
    checkDurationOption(a.duration);
    o.durationS = a.duration;
    o.rateHz = a.rate;
    o.kind = wind::parseSpectrumKind(a.spectrum);
    if (a.tiOpt->count() > 0) o.turbulenceIntensity = a.ti;
    if (a.lengthOpt->count() > 0) o.lengthScaleM = a.lengthScale;
    o.heightM = a.height;
    o.directionRad = units::degToRad(a.directionDeg);
    o.seed = a.seed;
    wind::SynthResult r = wind::synthesizeWind(o);
    const std::vector<std::string> desc = wind::describeSynth(o, r);
    const std::string& params = desc[0];
    const std::string& params2 = desc[1];
    char buf[1024];
    std::vector<std::string> comments = {"boresight wind synth (x = east, y = north, z = up; m/s)", params, params2};
    writeOutput(a.out, wind::formatWindCsv(r.series, comments));
    if (a.out != "-") {
        wind::BlockStats b = wind::calcBlockStats(r.series, 0, r.series.size());
        std::snprintf(buf, sizeof buf,
                      "Synthetic wind written to %s: %zu samples at %g Hz\n  %s\n  %s\n"
                      "  realised: rms horizontal speed %.6f m/s, mean speed %.4f m/s, TI (horizontal speed) %.4f, "
                      "mean direction %.2f deg\n",
                      a.out.c_str(), r.series.size(), a.rate, params.c_str(), params2.c_str(), b.rmsSpeedMs,
                      b.meanSpeedMs, b.turbulenceIntensity, units::radToDeg(b.meanDirectionRad));
        std::cout << buf;
    }
}

CommandRegistrar reg(60, [](CLI::App& app) {
    CLI::App* wind = app.add_subcommand(
        "wind", "Wind data: block statistics and wind classes of measured sonic-anemometer files, and synthetic "
                "turbulent wind (see docs/wind-data.md).");
    wind->require_subcommand(1);

    auto b = std::make_shared<BlocksArgs>();
    CLI::App* blocks = wind->add_subcommand(
        "blocks",
        "Read wind files (Campbell TOA5 or CSV; several consecutive files are joined), clean them (short gaps "
        "interpolated, long gaps missing, spikes replaced), cut the series into blocks and assign each full, "
        "valid block to a class of RMS horizontal speed sqrt(mean(u^2+v^2)). Prints a table; --json writes the "
        "catalog.");
    blocks->add_option("FILES", b->files, "Wind files in time order (TOA5 .dat or CSV)")->required();
    blocks->add_option("--block-s", b->blockS, "Block length, s (default 1000)");
    blocks->add_option("--class-step", b->classStep,
                       "Class width, m/s (default 1): class k holds RMS speeds in [k*step, (k+1)*step) and is "
                       "labelled by its centre (k+0.5)*step");
    blocks->add_option("--max-missing", b->maxMissing,
                       "Reject blocks with more than this fraction of missing samples (default 0.05)");
    blocks->add_option("--columns", b->columns,
                       "Column mapping ROLE=NAME,... with roles time,u,v,w (or speed,direction), diag; defaults: "
                       "TOA5 time=TIMESTAMP,u=Ux,v=Uy,w=Uz,diag=diag_csat (if present); CSV time,u,v,w or "
                       "time,speed,direction. diag= (empty) ignores the diagnostic column");
    blocks->add_option("--format", b->format, "File format: auto (default; TOA5 if the first field is \"TOA5\"), "
                                              "toa5 or csv")
        ->check(CLI::IsMember({"auto", "toa5", "csv"}));
    blocks->add_option("--json", b->json,
                       "Write the block catalog as JSON to this file ('-' for stdout; the table then goes to stderr)");
    blocks->add_option("--max-gap-s", b->maxGapS,
                       "Gaps of absent data up to this duration are linearly interpolated; longer ones stay "
                       "missing (default 1 s)");
    blocks->add_option("--spike-k", b->spikeK,
                       "Spike threshold in robust standard deviations 1.4826*MAD about the running median "
                       "(default 7)");
    blocks->add_option("--spike-window-s", b->spikeWindowS, "Running median/MAD window for spikes, s (default 5)");
    blocks->add_option("--spike-floor", b->spikeFloor,
                       "Smallest deviation from the running median that can be a spike, m/s (default 0.5)");
    blocks->add_flag("--keep-spikes", b->keepSpikes, "Count spikes but keep their values (default: replace them)");
    blocks->add_flag("--no-despike", b->noDespike, "Do not look for spikes at all");
    blocks->callback([b]() { runBlocks(*b); });

    auto s = std::make_shared<SynthArgs>();
    CLI::App* synth = wind->add_subcommand(
        "synth",
        "Generate synthetic turbulent wind (u, v, w at one point) from a model spectrum by the spectral "
        "representation method (random phases, inverse FFT) and write it as CSV time,u,v,w (x = east, "
        "y = north, z = up). The RMS horizontal speed of the whole series equals --speed exactly.");
    synth->add_option("--speed", s->speed, "RMS horizontal wind speed sqrt(mean(u^2+v^2)), m/s")->required();
    synth->add_option("--duration", s->duration, "Duration, s")->required();
    synth->add_option("--rate", s->rate, "Sampling rate, Hz (default 20)");
    synth->add_option("--spectrum", s->spectrum,
                      "kaimal (default; IEC 61400-1 form), vonkarman (isotropic, IEC/ESDU) or davenport "
                      "(along-wind; v and w use Kaimal)")
        ->check(CLI::IsMember({"kaimal", "vonkarman", "davenport"}));
    s->tiOpt = synth->add_option("--turbulence-intensity", s->ti,
                      "sigma_u / mean speed of the along-wind component (default 1/ln(z/0.01 m), open flat "
                      "terrain, EN 1991-1-4: 0.145 at 10 m)");
    s->lengthOpt = synth->add_option("--length-scale", s->lengthScale,
                      "Kaimal and von Karman: along-wind integral length scale xLu, m (default 5.67*min(z, 60 m), "
                      "IEC 61400-1: 56.7 m at 10 m); Davenport: its length L_D (default 1200 m)");
    synth->add_option("--height", s->height, "Height above ground z, m, for the defaults (default 10)");
    synth->add_option("--direction", s->directionDeg,
                      "Direction the mean wind comes from, deg clockwise from north (default 270: from the west, "
                      "so u is along-wind and v lateral)");
    synth->add_option("--seed", s->seed, "Random seed (std::mt19937_64; default 1)");
    synth->add_option("--out", s->out, "Output CSV file ('-' for stdout)")->required();
    synth->callback([s]() { runSynth(*s); });

    struct SweepArgs {
        StudyArgs study;
        campaign::WindSweepOptions wind;
        std::string speeds = "3.5,9,15", angles = "0,45,90,135,180", budget;
        double budgetElevation = 20;
    };
    auto w = std::make_shared<SweepArgs>();
    CLI::App* sweep = wind->add_subcommand(
        "sweep",
        "Wind-loaded tracking over elevation x wind speed x angle of attack, run as a campaign (local worker "
        "processes, resumable; docs/campaigns.md, 'Wind and scan sweeps'). Each case tracks at the elevation in "
        "synthetic turbulent wind whose RMS horizontal speed is the class speed. Writes to --out: report.md with "
        "the mean dynamic PE and control contribution per elevation and speed (XEL, EL; mean over the angles of "
        "attack), the budget comparison at EL 20 with margin factors, and the plot of PE against wind speed; "
        "tables/*.md/.csv/.tex, results.csv, and the campaign folder campaign/.");
    addStudyOptions(*sweep, w->study, "20,60,90");
    sweep->add_option("--speeds", w->speeds, "RMS horizontal wind speeds, m/s (default 3.5,9,15: the budget speeds)");
    sweep->add_option("--angles", w->angles,
                      "Angles of attack, deg (default 0,45,90,135,180; 0 = wind into the aperture, docs/wind-loads.md)");
    sweep->add_option("--duration", w->wind.durationS, "Simulated seconds per case (default 1000: one wind block)")
        ->check(CLI::PositiveNumber);
    sweep->add_option("--settling", w->wind.settlingS,
                      "Seconds at the start of each case left out of the statistics (default 20)")
        ->check(CLI::NonNegativeNumber);
    sweep->add_option("--azimuth", w->wind.azimuthDeg, "Azimuth of the telescope, deg (default 0)");
    sweep->add_option("--spectrum", w->wind.spectrum, "Wind spectrum: kaimal (default), vonkarman or davenport")
        ->check(CLI::IsMember({"kaimal", "vonkarman", "davenport"}));
    sweep->add_option("--seed", w->wind.seed, "Seed of the synthetic wind (default 1; the same for every case)")
        ->check(CLI::NonNegativeNumber);
    sweep->add_option("--budget", w->budget,
                      "Allocations SPEED:ARCSEC,... for the budget table (default 3.5:0.30,9:2.0,15:5.5)");
    sweep->add_option("--budget-elevation", w->budgetElevation,
                      "Elevation of the budget comparison, deg (default 20); must be one of --elevations");
    sweep->callback([w, sweep]() {
        resolveStudyArgs(w->study);
        w->wind.elevationsDeg = campaign::parseNumberList(w->study.elevations, "--elevations");
        w->wind.speedsMs = campaign::parseNumberList(w->speeds, "--speeds");
        w->wind.anglesDeg = campaign::parseNumberList(w->angles, "--angles");
        if (sweep->count("--budget")) w->wind.budget = campaign::parseBudget(w->budget);
        if (sweep->count("--budget-elevation")) w->wind.budgetElevationDeg = w->budgetElevation;
        if (sweep->count("--duration")) checkDurationOption(w->wind.durationS);
        finishStudy(campaign::runWindSweep(w->study.options, w->wind), w->study.options.outDir);
    });
});

}  // namespace
}  // namespace boresight::cli
