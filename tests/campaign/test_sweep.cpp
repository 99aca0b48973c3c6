// Sweep files: expansion (products, lists, ranges, overrides, zip groups,
// explicit case lists, sub-sweeps), stable ids, clear errors for bad files,
// shards and estimates.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>

#include "src/campaign/executor.hpp"
#include "src/campaign/sweep.hpp"
#include "src/campaign/table.hpp"
#include "src/model/parser.hpp"
#include "src/sim/case_keys.hpp"
#include "src/sim/scan_case.hpp"
#include "src/common/error.hpp"
#include "src/common/units.hpp"
#include "support/test_util.hpp"

namespace fs = std::filesystem;
using namespace boresight;
using namespace boresight::campaign;
using boresight::testing::sourcePath;
using boresight::testing::TempDir;

namespace {

constexpr double kAngleTolRad = 1e-15;  // deg -> rad conversion, a few ulp

const std::string kModel = sourcePath("models/atlast50-lumped/atlast50-lumped.urdf");

/// A sweep with an inline base case on the reference model, plus `rest`.
std::string sweepText(const std::string& rest) {
    return "campaign: t\n"
           "base:\n"
           "  model: " + kModel + "\n"
           "  pose: {azimuth_deg: 0, elevation_deg: 45}\n"
           "  duration_s: 2\n"
           "  overrides: [\"bs:beam[leg_1]/section@area=0.03\"]\n" +
           rest;
}

Sweep parse(const std::string& text, const std::string& dir = "") { return parseSweep(text, "sweep.yaml", dir); }

/// The InputError message of parsing `text` ("" if it parses).
std::string errorOf(const std::string& text) {
    try {
        parse(text);
    } catch (const InputError& e) {
        EXPECT_EQ(e.file(), "sweep.yaml") << e.what();
        return e.what();
    }
    return "";
}

std::set<std::string> ids(const Sweep& s) {
    std::set<std::string> out;
    for (const auto& c : s.cases) out.insert(c.id);
    return out;
}

}  // namespace

TEST(SweepExpansion, CartesianProductFirstAxisSlowest) {
    const Sweep s = parse(sweepText("axes:\n  pose.elevation_deg: [20, 60]\n  duration_s: [1, 2, 3]\n"));
    ASSERT_EQ(s.cases.size(), 6u);
    const double el[] = {20, 20, 20, 60, 60, 60}, dur[] = {1, 2, 3, 1, 2, 3};
    for (std::size_t i = 0; i < 6; ++i) {
        const auto& c = s.cases[i];
        EXPECT_EQ(c.seq, i);
        EXPECT_EQ(c.caseJson["pose"]["elevation_deg"].get<double>(), el[i]);
        EXPECT_EQ(c.caseJson["duration_s"].get<double>(), dur[i]);
        EXPECT_EQ(c.durationS, dur[i]);
        EXPECT_EQ(c.parameters.size(), 2u);
        EXPECT_EQ(c.parameters["pose.elevation_deg"].get<double>(), el[i]);
        // The untouched base keys stay.
        EXPECT_EQ(c.caseJson["pose"]["azimuth_deg"].get<double>(), 0);
        EXPECT_EQ(c.caseJson["overrides"].size(), 1u);
    }
    EXPECT_EQ(s.cases[0].name, "t-el20-T1");
    EXPECT_EQ(s.cases[5].name, "t-el60-T3");
    EXPECT_EQ(ids(s).size(), 6u);
}

TEST(SweepExpansion, RangesAreInclusiveAndExactlyDecimal) {
    const Sweep s = parse(sweepText("axes:\n  duration_s: {start: 0.1, stop: 0.5, step: 0.1}\n"));
    ASSERT_EQ(s.cases.size(), 5u);
    // 0.1 + 2 * 0.1 is 0.30000000000000004 in binary; the values are rounded to 12 digits.
    EXPECT_EQ(s.cases[2].caseJson["duration_s"].get<double>(), 0.3);
    EXPECT_EQ(s.cases[4].caseJson["duration_s"].get<double>(), 0.5);

    const Sweep down = parse(sweepText("axes:\n  pose.elevation_deg: {start: 90, stop: 20, step: -35}\n"));
    ASSERT_EQ(down.cases.size(), 3u);
    EXPECT_EQ(down.cases[2].caseJson["pose"]["elevation_deg"].get<double>(), 20);

    const Sweep count = parse(sweepText("axes:\n  pose.elevation_deg: {start: 20, stop: 90, count: 3}\n"));
    ASSERT_EQ(count.cases.size(), 3u);
    EXPECT_EQ(count.cases[1].caseJson["pose"]["elevation_deg"].get<double>(), 55);

    // A list may embed ranges: the wind classes of the reference campaign.
    const Sweep classes = parse(sweepText("axes:\n  wind.speed_ms: [3.5, {start: 4, stop: 19, step: 1}]\n"));
    ASSERT_EQ(classes.cases.size(), 17u);
    EXPECT_EQ(classes.cases[0].caseJson["wind"]["speed_ms"].get<double>(), 3.5);
    EXPECT_EQ(classes.cases[16].caseJson["wind"]["speed_ms"].get<double>(), 19);
    // A stop that the steps do not hit exactly is not passed.
    const Sweep partial = parse(sweepText("axes:\n  duration_s: {start: 1, stop: 2.5, step: 1}\n"));
    EXPECT_EQ(partial.cases.size(), 2u);
}

TEST(SweepExpansion, OverrideTemplateAndVariantsAppendToBaseOverrides) {
    const Sweep s = parse(sweepText(
        "axes:\n"
        "  leg_iz: {override: \"bs:beam[leg_*]/section@iz={value}\", values: [2.6e-4, 5e-4]}\n"
        "  variant:\n"
        "    overrides: [[], [\"bs:drive[az]@stiffness=1e9\", \"bs:drive[el]@stiffness=1e9\"]]\n"
        "    labels: [base, stiff]\n"));
    ASSERT_EQ(s.cases.size(), 4u);
    const auto& ov0 = s.cases[0].caseJson["overrides"];
    ASSERT_EQ(ov0.size(), 2u);
    EXPECT_EQ(ov0[0], "bs:beam[leg_1]/section@area=0.03");  // base override first
    EXPECT_EQ(ov0[1], "bs:beam[leg_*]/section@iz=2.6e-4");  // value as written
    const auto& ov3 = s.cases[3].caseJson["overrides"];
    ASSERT_EQ(ov3.size(), 4u);
    EXPECT_EQ(ov3[1], "bs:beam[leg_*]/section@iz=5e-4");
    EXPECT_EQ(ov3[3], "bs:drive[el]@stiffness=1e9");
    EXPECT_EQ(s.cases[0].parameters["leg_iz"].get<double>(), 2.6e-4);
    EXPECT_EQ(s.cases[1].name, "t-leg_iz2.6e-4-stiff");
    // The generated case parses like a case file, overrides included.
    const sim::CaseSpec c = makeCaseSpec(s, s.cases[3]);
    ASSERT_EQ(c.overrides.size(), 4u);
    EXPECT_EQ(c.overrides[1], "bs:beam[leg_*]/section@iz=5e-4");

    const Sweep r = parse(sweepText("axes:\n  leg_area: {override: \"bs:beam[leg_*]/section@area={value}\", start: 0.02, "
                                    "stop: 0.04, step: 0.01}\n"));
    ASSERT_EQ(r.cases.size(), 3u);
    EXPECT_EQ(r.cases[2].caseJson["overrides"][1], "bs:beam[leg_*]/section@area=0.04");
}

TEST(SweepExpansion, ZipGroupsVaryTogether) {
    const Sweep s = parse(sweepText("axes:\n"
                                    "  wind.speed_ms: [3.5, 9, 15]\n"
                                    "  seed: [11, 12, 13]\n"
                                    "  pose.elevation_deg: [20, 60]\n"
                                    "zip:\n  - [wind.speed_ms, seed]\n"));
    ASSERT_EQ(s.cases.size(), 6u);
    for (const auto& c : s.cases) {
        const double v = c.caseJson["wind"]["speed_ms"].get<double>();
        const long long seed = c.caseJson["seed"].get<long long>();
        EXPECT_EQ(seed, v == 3.5 ? 11 : v == 9 ? 12 : 13) << c.name;
    }
    EXPECT_EQ(s.cases[0].name, "t-v3.5-seed11-el20");
    EXPECT_EQ(s.cases[1].name, "t-v3.5-seed11-el60");
}

TEST(SweepExpansion, ExplicitCasesAndSubSweeps) {
    const Sweep s = parse(sweepText("cases:\n"
                                    "  - {pose.elevation_deg: 20, duration_s: 1}\n"
                                    "  - {pose.elevation_deg: 60, overrides: \"bs:drive[az]@stiffness=1e9\", label: stiff}\n"));
    ASSERT_EQ(s.cases.size(), 2u);
    EXPECT_EQ(s.cases[0].caseJson["duration_s"].get<double>(), 1);
    EXPECT_EQ(s.cases[1].caseJson["duration_s"].get<double>(), 2);
    EXPECT_EQ(s.cases[1].caseJson["overrides"].size(), 2u);
    EXPECT_EQ(s.cases[1].name, "t-stiff");

    const std::string multi = "campaign: m\n"
                              "base: {model: " + kModel + ", duration_s: 2, pose: {azimuth_deg: 0, elevation_deg: 20}}\n"
                              "sweeps:\n"
                              "  - name: track\n"
                              "    axes: {pose.elevation_deg: [20, 60, 90]}\n"
                              "  - name: scan\n"
                              "    base: {type: scan, scan: {pattern: lissajous_daisy, feedforward: false}}\n"
                              "    axes: {pose.elevation_deg: [20, 30], scan.feedforward: [false, true]}\n"
                              "    case_name: \"daisy-el{pose.elevation_deg}-{scan.feedforward}\"\n";
    const Sweep m = parse(multi);
    ASSERT_EQ(m.cases.size(), 7u);
    EXPECT_EQ(m.cases[0].group, "track");
    EXPECT_EQ(m.cases[3].group, "scan");
    EXPECT_EQ(m.cases[3].caseJson["type"], "scan");
    EXPECT_EQ(m.cases[3].caseJson["duration_s"].get<double>(), 2);  // from the shared base
    EXPECT_EQ(m.cases[4].name, "daisy-el20-on");
    EXPECT_EQ(m.cases[4].caseJson["scan"]["feedforward"], true);
    EXPECT_EQ(m.cases[4].caseJson["scan"]["pattern"], "lissajous_daisy");
}

TEST(SweepExpansion, BaseFromCaseFileKeepsItsPathsAndDropsItsName) {
    TempDir t;
    t.write("cases/base.yaml", "name: ignored\nmodel: " + fs::relative(kModel, t.path() / "cases").string() +
                                   "\npose: {azimuth_deg: 0, elevation_deg: 45}\nduration_s: 2\n");
    t.write("sweeps/s.yaml", "base: ../cases/base.yaml\naxes:\n  pose.elevation_deg: [20, 60]\n");
    const Sweep s = loadSweep((t.path() / "sweeps/s.yaml").string());
    ASSERT_EQ(s.cases.size(), 2u);
    EXPECT_EQ(s.name, "s");
    EXPECT_EQ(s.cases[0].name, "s-el20");
    const sim::CaseSpec c = makeCaseSpec(s, s.cases[0]);
    EXPECT_TRUE(fs::equivalent(c.modelPath, kModel)) << c.modelPath;
    EXPECT_NEAR(c.elevation, units::degToRad(20), kAngleTolRad);
}

TEST(SweepIds, SameParametersSameIdWhateverTheSpelling) {
    const Sweep a = parse(sweepText("axes:\n  pose.elevation_deg: [20, 60]\n  duration_s: [1, 2]\n"));
    const Sweep again = parse(sweepText("axes:\n  pose.elevation_deg: [20, 60]\n  duration_s: [1, 2]\n"));
    EXPECT_EQ(ids(a), ids(again));
    for (std::size_t i = 0; i < a.cases.size(); ++i) EXPECT_EQ(a.cases[i].id, again.cases[i].id);
    // Axes in another order, numbers spelt differently, base keys reordered, another name template.
    const std::string reordered = "campaign: t\n"
                                  "base:\n"
                                  "  overrides: [\"bs:beam[leg_1]/section@area=0.03\"]\n"
                                  "  duration_s: 2.0\n"
                                  "  pose: {elevation_deg: 45, azimuth_deg: 0.0}\n"
                                  "  model: " + kModel + "\n"
                                  "axes:\n  duration_s: [1.0, 2e0]\n  pose.elevation_deg: [2.0e1, 60.0]\n"
                                  "case_name: \"x{labels}\"\n";
    const Sweep b = parse(reordered);
    EXPECT_EQ(ids(a), ids(b));
    EXPECT_NE(a.cases[0].name, b.cases[0].name);
    // The id is 12 hex digits.
    for (const auto& c : a.cases) {
        EXPECT_EQ(c.id.size(), 12u);
        EXPECT_EQ(c.id.find_first_not_of("0123456789abcdef"), std::string::npos);
    }
    // Another value, another id.
    const Sweep c = parse(sweepText("axes:\n  pose.elevation_deg: [20, 61]\n  duration_s: [1, 2]\n"));
    const std::set<std::string> ia = ids(a), ic = ids(c);
    std::set<std::string> common;
    std::set_intersection(ia.begin(), ia.end(), ic.begin(), ic.end(), std::inserter(common, common.begin()));
    EXPECT_EQ(common.size(), 2u);  // the EL 20 cases are shared, the EL 60/61 ones differ
}

TEST(SweepIds, IdFollowsModelContentNotModelPath) {
    TempDir t;
    fs::copy_file(kModel, t / "copy.urdf");
    fs::copy_file(sourcePath("models/atlast50-lumped/control.yaml"), t / "control.yaml");
    auto sweepWith = [&](const std::string& model) {
        return parse("base: {model: " + model + ", control: " + sourcePath("models/atlast50-lumped/control.yaml") +
                     ", pose: {elevation_deg: 45}}\naxes: {duration_s: [1]}\n");
    };
    const std::string original = sweepWith(kModel).cases[0].id;
    EXPECT_EQ(sweepWith((t / "copy.urdf").string()).cases[0].id, original);
    std::ofstream(t / "copy.urdf", std::ios::app) << "<!-- edited -->\n";
    EXPECT_NE(sweepWith((t / "copy.urdf").string()).cases[0].id, original);
}

TEST(SweepIds, CanonicalJsonTypesScalars) {
    const YAML::Node n = YAML::Load("a: 20.0\nb: '20'\nc: true\nd: ~\ne: 1e-3\nf: lissajous_daisy\ng: [1, 2.50]\n");
    const nlohmann::json j = canonicalJson(n);
    EXPECT_TRUE(j["a"].is_number_integer());
    EXPECT_EQ(j["a"].get<long long>(), 20);
    EXPECT_TRUE(j["b"].is_string());
    EXPECT_EQ(j["c"], true);
    EXPECT_TRUE(j["d"].is_null());
    EXPECT_EQ(j["e"].get<double>(), 1e-3);
    EXPECT_EQ(j["f"], "lissajous_daisy");
    EXPECT_EQ(j["g"].dump(), "[1,2.5]");
    EXPECT_EQ(findKeyPath(j, "g.1").get<double>(), 2.5);
    EXPECT_TRUE(findKeyPath(j, "x.y").is_null());
}

TEST(SweepErrors, BadFilesNameFileKeyAndLine) {
    struct Case {
        std::string text, expect1, expect2;
    };
    const std::vector<Case> cases = {
        {sweepText("axes:\n  pose.elevaton_deg: [20]\n"), "unknown key 'elevaton_deg'", "line 8"},
        {sweepText("axes:\n  poses.elevation_deg: [20]\n"), "unknown case key 'poses'", "line 8"},
        {sweepText("axes:\n  pose.elevation_deg: []\n"), "empty axis", "pose.elevation_deg"},
        {sweepText("axes:\n  pose.elevation_deg: {values: []}\n"), "empty axis", "line 8"},
        {sweepText("axes:\n  duration_s: {start: 1, stop: 2, step: 0}\n"), "step must not be zero", "line 8"},
        {sweepText("axes:\n  duration_s: {start: 1, stop: 2, step: -1}\n"), "wrong sign", "duration_s.step"},
        {sweepText("axes:\n  duration_s: {start: 1, step: 1}\n"), "missing required key 'stop'", "duration_s"},
        {sweepText("axes:\n  duration_s: {start: 1, stop: 1e9, step: 1}\n"), "more than 100000", "duration_s"},
        {sweepText("axes:\n  pose.elevation_deg: [20, 30, 20.0]\n"), "duplicate value 20", "values 1 and 3"},
        {sweepText("cases:\n  - {duration_s: 1}\n  - {duration_s: 1.0}\n"), "is the same case as", "cases[0]"},
        {sweepText("axes:\n  duration_s: [1, 2]\n  seed: [1, 2, 3]\nzip: [[duration_s, seed]]\n"),
         "same number of values", "line 10"},
        {sweepText("axes:\n  duration_s: [1, 2]\nzip: [[duration_s, seeds]]\n"), "'seeds' is not an axis", "line 9"},
        {sweepText("axes:\n  duration_s: [1, 2]\ncase_name: \"x-{duraton_s}\"\n"), "unknown placeholder '{duraton_s}'",
         "line 9"},
        {sweepText("axis:\n  duration_s: [1, 2]\n"), "unknown key 'axis'", "line 7"},
        {"campaign: x\naxes: {duration_s: [1]}\n", "missing required key 'base'", "top level"},
        {"base: {name: x, model: " + kModel + "}\naxes: {duration_s: [1]}\n", "case name is generated", "base.name"},
        {sweepText("axes:\n  overrides: [[a]]\n"), "override axis", "line 8"},
        {sweepText("axes:\n  leg: {override: \"bs:beam[leg_*]/section@iz=1\", values: [1]}\n"), "needs '{value}'",
         "line 8"},
        {sweepText("axes:\n  pose.elevation_deg: {pattern: x}\n"), "expected a list of values", "line 8"},
        {sweepText("axes:\n  excitation.0.torque_nm: [1]\n"), "no list 'excitation'", "line 8"},
        {sweepText("axes:\n  duration_s: [1\n"), "YAML syntax error", "line"},
    };
    for (const auto& c : cases) {
        const std::string msg = errorOf(c.text);
        EXPECT_NE(msg.find(c.expect1), std::string::npos) << "expected '" << c.expect1 << "' in: " << msg << "\n" << c.text;
        EXPECT_NE(msg.find(c.expect2), std::string::npos) << "expected '" << c.expect2 << "' in: " << msg;
    }
}

TEST(SweepErrors, CaseKeysComeFromTheOneSchema) {
    // Every key of the case-key schema that a sweep may set is accepted as an
    // axis path (the sweep check) and by the case parser (the same schema);
    // a key outside it is refused by both.
    for (const sim::CaseKey& k : sim::caseKeys()) {
        if (k.name == "name" || k.name == "overrides") continue;  // their own mechanisms (messages tested above)
        std::vector<std::string> paths;
        if (k.kind == sim::CaseKeyKind::Section)
            for (const std::string& child : k.keys) paths.push_back(k.name + "." + child);
        else if (k.kind == sim::CaseKeyKind::Open) paths.push_back(k.name + ".anything");
        else if (k.kind == sim::CaseKeyKind::Entries)
            for (const std::string& child : sim::allExcitationKeys()) paths.push_back(k.name + ".0." + child);
        else paths.push_back(k.name);
        for (const std::string& path : paths) {
            // Any value (a number where text belongs too): the values are checked per case, later.
            for (const char* value : {"1", "x"}) {
                const std::string msg = errorOf(sweepText("axes:\n  " + path + ": [" + value + "]\n"));
                EXPECT_EQ(msg.find("unknown"), std::string::npos) << path << ": " << msg;
            }
        }
    }
    EXPECT_NE(errorOf(sweepText("axes:\n  pose.tilt_deg: [1]\n")).find("unknown key 'tilt_deg'"), std::string::npos);
    const YamlNode bad = YamlNode::loadString("model: " + kModel + "\npose: {tilt_deg: 1}\nduration_s: 1\n", "c.yaml");
    try {
        sim::parseCase(bad, "");
        ADD_FAILURE() << "the case parser accepted pose.tilt_deg";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("unknown key 'tilt_deg' (allowed: azimuth_deg, elevation_deg)"),
                  std::string::npos)
            << e.what();
    }
    // The excitation keys of one type are a subset of the union the sweep accepts.
    for (const sim::ExcitationKeys& e : sim::excitationKeys())
        for (const std::string& k : e.keys) {
            const std::vector<std::string> all = sim::allExcitationKeys();
            EXPECT_NE(std::find(all.begin(), all.end(), k), all.end()) << e.type << "." << k;
        }
}

TEST(SweepErrors, InvalidParametersAreFoundCaseByCase) {
    const Sweep s = parse(sweepText("axes:\n  pose.elevation_deg: [20, 95]\n"));
    const std::vector<std::string> v = validateCases(s);
    ASSERT_EQ(v.size(), 2u);
    EXPECT_EQ(v[0], "");
    EXPECT_NE(v[1].find("pose.elevation_deg"), std::string::npos) << v[1];
    EXPECT_NE(v[1].find("sweep.yaml#" + s.cases[1].id), std::string::npos) << v[1];
    // Scan sections are checked by the scan module.
    const Sweep bad =
        parse(sweepText("axes:\n  type: [scan]\n  scan.pattern: [lissajous_daisy]\n  scan.feedfoward: [true]\n"));
    const std::string e = validateCase(bad, bad.cases[0]);
    EXPECT_NE(e.find("unknown key 'feedfoward'"), std::string::npos) << e;
}

TEST(CampaignShards, EveryCaseInExactlyOneBalancedShard) {
    const Sweep s = parse(sweepText("axes:\n  pose.elevation_deg: {start: 10, stop: 80, step: 10}\n  duration_s: [1, 2, 4]\n"));
    ASSERT_EQ(s.cases.size(), 24u);
    std::multiset<std::size_t> seen;
    std::vector<double> cost;
    for (int i = 1; i <= 5; ++i) {
        const auto part = shardCases(s.cases, Shard{i, 5});
        double c = 0;
        for (std::size_t k : part) {
            seen.insert(k);
            c += s.cases[k].durationS;
        }
        cost.push_back(c);
        EXPECT_TRUE(std::is_sorted(part.begin(), part.end()));
    }
    EXPECT_EQ(seen.size(), 24u);
    EXPECT_EQ(std::set<std::size_t>(seen.begin(), seen.end()).size(), 24u);
    // 56 s of simulation over 5 shards: greedy longest-first keeps every shard within one longest case of the mean.
    for (double c : cost) EXPECT_LE(std::fabs(c - 56.0 / 5), 4.0);
    EXPECT_EQ(shardCases(s.cases, Shard{}).size(), 24u);

    EXPECT_EQ(parseShard("2/4").index, 2);
    for (const char* bad : {"0/4", "5/4", "a/4", "2", "2/4x", "1/0"}) EXPECT_THROW(parseShard(bad), InputError) << bad;
}

TEST(CampaignEstimate, LongestFirstSchedule) {
    // Four 10 s cases at RTF 10 with 1 s overhead: 2 s each, 8 s of worker time, 4 s on two workers.
    const CostEstimate e = estimateCost({10, 10, 10, 10}, 2, 10.0, 1.0, "stated");
    EXPECT_DOUBLE_EQ(e.simulatedS, 40);
    EXPECT_DOUBLE_EQ(e.cpuS, 8);
    EXPECT_DOUBLE_EQ(e.wallS, 4);
    // One long case dominates: 30 s and three 10 s cases on 2 workers -> 30 | 10+10+10.
    const CostEstimate f = estimateCost({10, 30, 10, 10}, 2, 1.0, 0.0, "stated");
    EXPECT_DOUBLE_EQ(f.wallS, 30);
    const CostEstimate g = estimateCost({10}, 2, std::nullopt, 0.0, "");
    EXPECT_DOUBLE_EQ(g.cpuS, 0);
    EXPECT_FALSE(g.realTimeFactor);
}

TEST(CampaignTables, MarkdownCsvLatex) {
    Table t;
    t.id = "x";
    t.title = "Budget 5% _test_";
    t.caption = "caption";
    t.header = {"name", "PE [arcsec]"};
    t.rows = {{textCell("a_b"), numberCell(0.123456789, 3)}, {textCell("c"), numberCell(std::nan(""), 3)}};
    EXPECT_EQ(toMarkdown(t), "| name | PE [arcsec] |\n|---|---:|\n| a_b | 0.123 |\n| c | n/a |\n");
    EXPECT_EQ(toCsv(t), "name,PE [arcsec]\na_b,0.123456789\nc,n/a\n");
    const std::string tex = toLatex(t);
    for (const char* s : {"\\toprule", "\\midrule", "\\bottomrule", "\\begin{tabular}{lr}", "a\\_b & 0.123 \\\\",
                          "Budget 5\\% \\_test\\_"})
        EXPECT_NE(tex.find(s), std::string::npos) << s << " in\n" << tex;
}

TEST(SweepChecks, ScansAndWindAreCheckedBeforeRunning) {
    const std::string scanBase = "campaign: s\n"
                                 "base:\n"
                                 "  model: " + kModel + "\n"
                                 "  type: scan\n"
                                 "  pose: {azimuth_deg: 0, elevation_deg: 20}\n"
                                 "  scan: {pattern: lissajous_daisy, repetitions: 2}\n";
    Sweep s = parse(scanBase + "axes:\n  pose.elevation_deg: [20, 50]\n");
    ASSERT_EQ(s.cases.size(), 2u);
    EXPECT_EQ(s.cases[0].durationS, 0);  // the scan's duration, unknown before the trajectory is built
    const std::vector<std::string> v = validateCases(s);
    EXPECT_EQ(v[0], "");
    EXPECT_NE(v[1].find("scan refused at centre elevation 50"), std::string::npos) << v[1];
    // The duration of a scan case without duration_s is the trajectory's, as the runner takes it.
    resolveScanDurations(s);
    const sim::CaseSpec c = makeCaseSpec(s, s.cases[0]);
    const sim::ScanCase sc = sim::makeScanCase(c, model::loadModelSpec(kModel));
    EXPECT_EQ(s.cases[0].durationS, sc.trajectory->getDuration());
    EXPECT_GT(s.cases[0].durationS, 0);
    EXPECT_EQ(s.cases[1].durationS, 0);  // refused: left at 0

    const Sweep tooLong = parse(scanBase + "axes:\n  duration_s: [1e5]\n");
    EXPECT_NE(validateCase(tooLong, tooLong.cases[0]).find("longer than the scan"), std::string::npos);

    const std::string windBase = sweepText("  wind: {source: synthetic, speed_ms: 9, angle_of_attack_deg: 0}\n");
    const Sweep w = parse(windBase + "axes:\n  wind.speed_ms: [9]\n  wind.turbulence_intensty: [0.1]\n");
    const std::string e = validateCase(w, w.cases[0]);
    EXPECT_NE(e.find("unknown key 'turbulence_intensty'"), std::string::npos) << e;
    const Sweep w2 = parse(windBase + "axes:\n  wind.spectrum: [kaimal, pink]\n");
    EXPECT_EQ(validateCase(w2, w2.cases[0]), "");
    const std::string e2 = validateCase(w2, w2.cases[1]);
    EXPECT_NE(e2.find("unknown spectrum 'pink'"), std::string::npos) << e2;
    EXPECT_NE(e2.find("wind.spectrum"), std::string::npos) << e2;
}
