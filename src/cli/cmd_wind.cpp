// boresight wind: wind data — block statistics and classes of measured
// series (wind blocks), and synthetic turbulent wind (wind synth).
#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>

#include "src/cli/common_options.hpp"
#include "src/cli/registry.hpp"
#include "src/cli/study_options.hpp"
#include "src/cli/output_checks.hpp"
#include "src/common/error.hpp"
#include "src/common/units.hpp"
#include "src/campaign/studies.hpp"
#include "wind/coherent_field.hpp"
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

/// The wind-model options that `wind synth` and `wind sweep` share: one name
/// (after the case key), one set of values and one check each. What an option
/// left out means differs per command; the help texts say it.
struct WindModelArgs {
    std::string spectrum = "kaimal";
    std::string profile;          ///< "" = not given
    std::string lengthScaleLaw;   ///< "" = not given
    double roughnessM = 0.01;
    CLI::Option* roughnessOpt = nullptr;

    struct Help {
        std::string profile, lengthScaleLaw, roughness;
    };
    /// Adds --spectrum, --profile, --length-scale-law and --roughness-length
    /// (alias --roughness) to cmd.
    void addTo(CLI::App& cmd, const Help& help) {
        cmd.add_option("--spectrum", spectrum,
                       "Wind spectrum: kaimal (default; IEC 61400-1 form), vonkarman (isotropic, IEC/ESDU) or "
                       "davenport (along-wind; v and w use Kaimal)")
            ->check(CLI::IsMember({"kaimal", "vonkarman", "davenport"}));
        cmd.add_option("--profile", profile, help.profile)->check(CLI::IsMember({"power", "log"}));
        cmd.add_option("--length-scale-law", lengthScaleLaw, help.lengthScaleLaw);   // checked by the parser
        roughnessOpt = cmd.add_option("--roughness-length,--roughness", roughnessM, help.roughness);
    }
    bool hasRoughness() const { return roughnessOpt->count() > 0; }
    /// After parsing: the roughness length, checked (finite, positive, at most 10 m).
    double getRoughness() const {
        if (!std::isfinite(roughnessM) || roughnessM <= 0 || roughnessM > 10)
            throw InputError("", "--roughness-length", "the roughness length must be positive and at most 10 m");
        return roughnessM;
    }
};

struct SynthArgs {
    double speed = 0;
    double duration = 0;
    double rate = 20;
    WindModelArgs model;   // --spectrum, --profile, --length-scale-law, --roughness-length
    double ti = 0;
    double lengthScale = 0;
    CLI::Option* tiOpt = nullptr;
    CLI::Option* lengthOpt = nullptr;
    double height = 10;
    double directionDeg = 270;
    std::uint64_t seed = 1;
    std::string out;
    std::string points;
    double shearExponent = 0.15;
    std::string decay = "12";
    double coherenceScale = 0;
    bool check = false;
    std::string checkJson;
    std::string checkFrequencies = "0.05,0.2,1";
};

const char* kComponentNames[3] = {"u", "v", "w"};

// --points: the coherent field at the points of a file, one column set per point.
void runSynthPoints(const SynthArgs& a, wind::SynthOptions o) {
    wind::CoherentOptions co;
    if (a.model.lengthScaleLaw.empty()) o.lengthLaw = wind::LengthScaleLaw::En1991;
    co.synth = o;
    const std::string profile = a.model.profile.empty() ? "log" : a.model.profile;
    co.profile = wind::parseProfileLaw(profile, "--profile");
    co.shearExponent = a.shearExponent;
    const std::vector<double> decay = campaign::parseNumberList(a.decay, "--coherence-decay");
    if (decay.size() != 1 && decay.size() != 3)
        throw InputError("", "--coherence-decay", "give one decay or three (u,v,w)");
    for (int c = 0; c < 3; ++c) co.coherence.decay[c] = decay.size() == 1 ? decay[0] : decay[c];
    co.coherence.scaleM = a.coherenceScale;
    wind::checkCoherentOptions(co);
    const std::vector<double> freqs = campaign::parseNumberList(a.checkFrequencies, "--check-frequencies");
    for (double f : freqs)
        if (!(f > 0) || !std::isfinite(f) || f >= 0.5 * o.rateHz)
            throw InputError("", "--check-frequencies", "frequencies must be positive and below the Nyquist frequency");
    const std::vector<SimTK::Vec3> pts = wind::readPointsFile(a.points);
    const wind::PointsField pf = wind::synthesizeAtPoints(co, pts);
    const wind::CoherentSeries& s = pf.series;
    char buf[512];
    std::string text;
    text += "# boresight wind synth --points (x = east, y = north, z = up; m/s; column set k = point k)\n";
    std::snprintf(buf, sizeof buf,
                  "# field=coherent spectrum=%s rms_speed=%g m/s at z_ref=%g m mean_speed_ref=%.6g m/s profile=%s "
                  "roughness=%g m length_scale_law=%s coherence_decay=%g,%g,%g coherence_scale=%g m "
                  "direction_from=%g deg rate=%g Hz duration=%g s seed=%llu\n",
                  wind::spectrumName(o.kind).c_str(), o.speedMs, o.heightM, s.meanSpeedRefMs, profile.c_str(),
                  o.roughnessM, wind::lengthScaleLawName(o.lengthLaw).c_str(), co.coherence.decay[0],
                  co.coherence.decay[1], co.coherence.decay[2], wind::calcCoherenceScale(co), a.directionDeg,
                  o.rateHz, o.durationS, static_cast<unsigned long long>(o.seed));
    text += buf;
    for (std::size_t q = 0; q < pts.size(); ++q) {
        const wind::SpectrumModel& m = s.models[pf.node[q]];
        std::snprintf(buf, sizeof buf,
                      "# point %zu: x=%g y=%g z=%g m; mean speed %.6g m/s, sigma_u,v,w %.6g %.6g %.6g m/s, "
                      "L_u,v,w %.6g %.6g %.6g m, delay %.6g s\n",
                      q, pts[q][0], pts[q][1], pts[q][2], pf.meanSpeedMs[q], m.sigma[0], m.sigma[1], m.sigma[2],
                      m.lengthM[0], m.lengthM[1], m.lengthM[2], pf.delayS[q]);
        text += buf;
    }
    text += "time";
    for (std::size_t q = 0; q < pts.size(); ++q)
        text += ",u_" + std::to_string(q) + ",v_" + std::to_string(q) + ",w_" + std::to_string(q);
    text += "\n";
    for (std::size_t n = 0; n < s.samples; ++n) {
        std::snprintf(buf, sizeof buf, "%.6f", double(n) / s.rateHz);
        text += buf;
        for (std::size_t q = 0; q < pts.size(); ++q) {
            const SimTK::Vec3 v = (pf.meanSpeedMs[q] + s.fluct(0, q, n)) * pf.along + s.fluct(1, q, n) * pf.lateral +
                                  SimTK::Vec3(0, 0, s.fluct(2, q, n));
            std::snprintf(buf, sizeof buf, ",%.10g,%.10g,%.10g", v[0], v[1], v[2]);
            text += buf;
        }
        text += "\n";
    }
    writeOutput(a.out, text);
    std::ostream& log = a.out == "-" ? std::cerr : std::cout;
    if (a.out != "-")
        log << "Coherent synthetic wind written to " << a.out << ": " << pts.size() << " point(s), " << s.samples
            << " samples at " << o.rateHz << " Hz\n";
    if (!a.check && a.checkJson.empty()) return;
    const wind::FieldCheck fc = wind::calcFieldCheck(co, pf, freqs);
    nlohmann::json j;
    j["schema"] = "boresight.wind-field-check/1";
    j["samples"] = s.samples;
    j["rate_hz"] = o.rateHz;
    j["bands"] = nlohmann::json::array();
    j["coherence"] = nlohmann::json::array();
    std::ostringstream t;
    t << "\nPSD per octave band (periodogram of the whole series, fluctuations in the mean-wind frame):\n"
      << "point comp        band Hz  bins     achieved       target  ratio\n";
    for (const auto& b : fc.bands) {
        std::snprintf(buf, sizeof buf, "%5zu    %s  %6.3f-%6.3f %5zu %12.5g %12.5g  %.3f\n", b.point,
                      kComponentNames[b.component], b.lowHz, b.highHz, b.bins, b.achieved, b.target,
                      b.achieved / b.target);
        t << buf;
        j["bands"].push_back({{"point", b.point}, {"component", kComponentNames[b.component]}, {"low_hz", b.lowHz},
                              {"high_hz", b.highHz}, {"bins", b.bins}, {"achieved_m2_s2_hz", b.achieved},
                              {"target_m2_s2_hz", b.target}, {"ratio", b.achieved / b.target}});
    }
    t << "\nCo-coherence (frozen-turbulence delay removed; bins within +-10 % of f):\n"
      << "(std error: the statistical standard error (1 - target^2) / sqrt(2 bins) of one realisation)\n"
      << "    a     b comp  separation m   f Hz  bins  achieved  target  difference  std error\n";
    for (const auto& c : fc.coherence) {
        const double se = (1 - c.target * c.target) / std::sqrt(2.0 * double(c.bins));
        std::snprintf(buf, sizeof buf, "%5zu %5zu    %s  %12.3f %6.3f %5zu  %8.3f %7.3f  %+10.3f  %9.3f\n", c.a, c.b,
                      kComponentNames[c.component], c.separationM, c.fHz, c.bins, c.achieved, c.target,
                      c.achieved - c.target, se);
        t << buf;
        j["coherence"].push_back({{"a", c.a}, {"b", c.b}, {"component", kComponentNames[c.component]},
                                  {"separation_m", c.separationM}, {"f_hz", c.fHz}, {"bins", c.bins},
                                  {"achieved", c.achieved}, {"target", c.target}, {"std_error", se}});
    }
    if (a.check) log << t.str();
    if (!a.checkJson.empty()) writeOutput(a.checkJson, j.dump(2) + "\n");
}

void runSynth(const SynthArgs& a) {
    wind::SynthOptions o;
    o.speedMs = a.speed;
    checkDurationOption(a.duration);
    o.durationS = a.duration;
    o.rateHz = a.rate;
    o.kind = wind::parseSpectrumKind(a.model.spectrum);
    if (a.tiOpt->count() > 0) o.turbulenceIntensity = a.ti;
    if (a.lengthOpt->count() > 0) o.lengthScaleM = a.lengthScale;
    o.heightM = a.height;
    o.directionRad = units::degToRad(a.directionDeg);
    o.seed = a.seed;
    o.roughnessM = a.model.getRoughness();
    o.lengthLaw = wind::parseLengthScaleLaw(a.model.lengthScaleLaw.empty() ? "iec" : a.model.lengthScaleLaw,
                                            "--length-scale-law");
    if (!a.points.empty()) return runSynthPoints(a, o);
    if (a.check || !a.checkJson.empty())
        throw InputError("", "--check", "the field check needs --points (two or more points for the coherence)");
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
        "y = north, z = up). The RMS horizontal speed of the whole series equals --speed exactly. With --points "
        "FILE: the spatially coherent field (EN 1991-1-4 profile and turbulence with height, IEC exponential "
        "coherence, Veers' method) at the points of the file, one column set per point; --check compares its "
        "spectra and coherence with the targets (docs/wind-data.md, 6.6).");
    synth->add_option("--speed", s->speed, "RMS horizontal wind speed sqrt(mean(u^2+v^2)), m/s")->required();
    synth->add_option("--duration", s->duration, "Duration, s")->required();
    synth->add_option("--rate", s->rate, "Sampling rate, Hz (default 20)");
    s->tiOpt = synth->add_option("--turbulence-intensity", s->ti,
                      "sigma_u / mean speed of the along-wind component (default 1/ln(z/0.01 m), open flat "
                      "terrain, EN 1991-1-4: 0.145 at 10 m)");
    s->lengthOpt = synth->add_option("--length-scale", s->lengthScale,
                      "Kaimal and von Karman: along-wind integral length scale xLu, m (default 5.67*min(z, 60 m), "
                      "IEC 61400-1: 56.7 m at 10 m); Davenport: its length L_D (default 1200 m)");
    synth->add_option("--height", s->height,
                      "Height above ground z, m, for the defaults (default 10); with --points the reference height "
                      "at which --speed, --turbulence-intensity and --length-scale are given");
    s->model.addTo(*synth,
                   {"With --points: mean profile log (default; ln(z/z0)/ln(z_ref/z0)) or power ((z/z_ref)^alpha)",
                    "Default length scale with height: iec (8.1*0.7*min(z,60 m); default for one point) or "
                    "en1991 (300 m (z/200 m)^(0.67+0.05 ln z0); default with --points)",
                    "Roughness length z0, m (default 0.01): default turbulence intensity 1/ln(z/z0), the log "
                    "profile and the en1991 length scale"});
    synth->add_option("--points", s->points,
                      "CSV file with the header x,y,z and one point per line (site frame, m, z above ground): "
                      "generate the spatially coherent field at these points and write time,u_0,v_0,w_0,u_1,... "
                      "(docs/wind-data.md, 6.6)");
    synth->add_option("--shear-exponent", s->shearExponent, "With --points and --profile power: alpha (default 0.15)");
    synth->add_option("--coherence-decay", s->decay,
                      "With --points: decay a of exp(-a sqrt((f r/U)^2 + (0.12 r/L_c)^2)), one value or u,v,w "
                      "(default 12, IEC 61400-1)");
    synth->add_option("--coherence-scale", s->coherenceScale,
                      "With --points: L_c, m (default 8.1*0.7*min(z_ref, 60 m))");
    synth->add_flag("--check", s->check,
                    "With --points: print the achieved PSD per octave band and the co-coherence of every pair "
                    "at --check-frequencies against the targets");
    synth->add_option("--check-json", s->checkJson, "With --points: write the field check as JSON ('-' for stdout)");
    synth->add_option("--check-frequencies", s->checkFrequencies,
                      "Frequencies of the coherence check, Hz (default 0.05,0.2,1)");
    synth->add_option("--direction", s->directionDeg,
                      "Direction the mean wind comes from, deg clockwise from north (default 270: from the west, "
                      "so u is along-wind and v lateral)");
    synth->add_option("--seed", s->seed, "Random seed (std::mt19937_64; default 1)");
    synth->add_option("--out", s->out, "Output CSV file ('-' for stdout)")->required();
    synth->callback([s]() { runSynth(*s); });

    struct SweepArgs {
        StudyArgs study;
        campaign::WindSweepOptions wind;
        WindModelArgs model;
        std::string speeds = "3.5,9,15", angles = "0,45,90,135,180", budget, field, shearFluctuations;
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
    w->model.addTo(*sweep,
                   {"Mean wind profile of every case (wind.profile): power ((z/z_ref)^0.15) or log "
                    "(ln(z/z0)/ln(z_ref/z0)); default: the case default, power for --field series, log for coherent",
                    "Length scale with height of every case (wind.length_scale_law): iec (8.1*0.7*min(z, 60 m)) or "
                    "en1991 (300 m (z/200 m)^(0.67+0.05 ln z0)); default: iec for --field series, en1991 for coherent",
                    "Roughness length z0 of every case (wind.roughness_length_m), m, in [1e-5, 10) and, with --field "
                    "coherent, below the grid's lowest row (2 m); sets the default turbulence intensity "
                    "1/ln(10 m/z0), the log profile and the en1991 length scale (default 0.01)"});
    sweep->add_option("--field", w->field,
                      "Wind field of every case (wind.field): series (default; one series at the reference point, "
                      "delayed along the wind) or coherent (a spatially coherent 3-component field over the "
                      "structure; docs/wind-loads.md, 'Coherent field')");
    sweep->add_option("--shear-fluctuations", w->shearFluctuations,
                      "true or false (wind.shear_fluctuations; --field series only): true (the case default) scales "
                      "the whole wind vector with the profile factor, false the mean only (sigma_u the same at every "
                      "height)");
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
        w->wind.spectrum = w->model.spectrum;
        if (!w->model.profile.empty()) w->wind.profile = w->model.profile;
        if (!w->model.lengthScaleLaw.empty()) w->wind.lengthScaleLaw = w->model.lengthScaleLaw;
        if (w->model.hasRoughness()) w->wind.roughnessLengthM = w->model.getRoughness();
        if (sweep->count("--field")) w->wind.field = w->field;
        if (sweep->count("--shear-fluctuations"))
            w->wind.shearFluctuations = campaign::parseBoolOption(w->shearFluctuations, "--shear-fluctuations");
        finishStudy(campaign::runWindSweep(w->study.options, w->wind), w->study.options.outDir);
    });
});

}  // namespace
}  // namespace boresight::cli
