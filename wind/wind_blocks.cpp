#include "wind/wind_blocks.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "src/common/format.hpp"
#include "src/common/atomic_file.hpp"
#include "src/common/error.hpp"
#include "src/common/units.hpp"

namespace boresight::wind {
namespace {

const char* statusName(BlockStatus s) {
    switch (s) {
        case BlockStatus::Classified: return "classified";
        case BlockStatus::Rejected: return "rejected";
        case BlockStatus::Partial: return "partial";
    }
    return "?";
}

std::string fmt(const char* f, double x) { return formatPrintf(f, x); }

}  // namespace

int findClassIndex(double rms, double step) {
    // A value a rounding error below a class boundary belongs to the upper
    // class (a series scaled to exactly 10 m/s may compute as 9.999999999999998).
    return static_cast<int>(std::floor(rms / step * (1.0 + 1e-12) + 1e-12));
}

BlockStats calcBlockStats(const WindSeries& s, std::size_t first, std::size_t count) {
    if (count == 0 || first >= s.size() || count > s.size() - first) throw RunError("block outside the wind series");
    BlockStats b;
    b.firstSample = first;
    b.samples = count;
    b.startS = double(first) / s.rateHz;
    b.durationS = double(count) / s.rateHz;
    b.startTime = formatSeriesTime(s, b.startS);
    double su = 0, sv = 0, sw = 0, sh = 0, sh2 = 0;
    std::size_t n = 0;
    for (std::size_t i = first; i < first + count; ++i) {
        const double u = s.u[i], v = s.v[i], w = s.w[i];
        if (i < s.flags.size()) {
            const SampleFlag f = s.flags[i];
            if (f == SampleFlag::Interpolated || f == SampleFlag::SpikeReplaced || f == SampleFlag::Filled)
                ++b.interpolatedSamples;
            if (f == SampleFlag::SpikeReplaced || f == SampleFlag::SpikeKept) ++b.spikeSamples;
        }
        if (!(std::isfinite(u) && std::isfinite(v) && std::isfinite(w))) continue;
        ++n;
        su += u;
        sv += v;
        sw += w;
        const double h2 = u * u + v * v;
        sh2 += h2;
        sh += std::sqrt(h2);
    }
    b.validSamples = n;
    b.missingSamples = count - n;
    b.validFraction = double(n) / double(count);
    if (n == 0) return b;
    const double N = double(n);
    b.meanU = su / N;
    b.meanV = sv / N;
    b.meanW = sw / N;
    b.meanSpeedMs = sh / N;
    b.rmsSpeedMs = std::sqrt(sh2 / N);
    double du = 0, dv = 0, dw = 0, dh = 0;
    for (std::size_t i = first; i < first + count; ++i) {
        const double u = s.u[i], v = s.v[i], w = s.w[i];
        if (!(std::isfinite(u) && std::isfinite(v) && std::isfinite(w))) continue;
        du += (u - b.meanU) * (u - b.meanU);
        dv += (v - b.meanV) * (v - b.meanV);
        dw += (w - b.meanW) * (w - b.meanW);
        const double h = std::sqrt(u * u + v * v) - b.meanSpeedMs;
        dh += h * h;
    }
    b.sigmaU = std::sqrt(du / N);
    b.sigmaV = std::sqrt(dv / N);
    b.sigmaW = std::sqrt(dw / N);
    b.sigmaSpeedMs = std::sqrt(dh / N);
    b.turbulenceIntensity = b.meanSpeedMs > 0 ? b.sigmaSpeedMs / b.meanSpeedMs : 0.0;
    b.vectorMeanSpeedMs = std::hypot(b.meanU, b.meanV);
    // Wind from direction: the mean velocity points TO (meanU, meanV); it comes
    // from the opposite way. Angle clockwise from +y: atan2(x, y).
    double dir = std::atan2(-b.meanU, -b.meanV);
    if (dir < 0) dir += 2 * units::kPi;
    if (dir >= 2 * units::kPi) dir -= 2 * units::kPi;
    b.meanDirectionRad = dir;
    return b;
}

BlockCatalog calcBlockCatalog(const WindSeries& s, const BlockOptions& o) {
    if (!std::isfinite(o.classStepMs) || o.classStepMs <= 0)
        throw InputError("", "--class-step", "class step must be a positive speed in m/s");
    if (!(o.maxMissingFraction >= 0 && o.maxMissingFraction <= 1))
        throw InputError("", "--max-missing", "must be a fraction between 0 and 1");
    BlockCatalog cat;
    cat.options = o;
    const std::size_t per = calcSamplesPerBlock(s, o.blockS);
    const std::size_t nBlocks = calcBlockCount(s, o.blockS);
    for (std::size_t k = 0; k < nBlocks; ++k) {
        const SampleRange r = calcBlockRange(s, o.blockS, k);
        BlockStats b = calcBlockStats(s, r.first, r.count);
        b.index = k;
        const double missingFraction = double(b.missingSamples) / double(b.samples);
        if (r.count < per) {
            b.status = BlockStatus::Partial;
            std::ostringstream os;
            os << "partial block: " << b.durationS << " s of " << double(per) / s.rateHz << " s, not classified";
            b.reason = os.str();
        } else if (b.validSamples == 0) {
            b.status = BlockStatus::Rejected;
            b.reason = "no valid samples";
        } else if (missingFraction > o.maxMissingFraction) {
            b.status = BlockStatus::Rejected;
            std::ostringstream os;
            os << "missing " << fmt("%.2f", 100 * missingFraction) << " % of samples (" << b.missingSamples << " of "
               << b.samples << "), more than the allowed " << fmt("%.2f", 100 * o.maxMissingFraction) << " %";
            b.reason = os.str();
        } else {
            b.status = BlockStatus::Classified;
            b.classIndex = findClassIndex(b.rmsSpeedMs, o.classStepMs);
        }
        cat.blocks.push_back(b);
    }
    // Classes with members, ascending.
    std::vector<int> indices;
    for (const auto& b : cat.blocks)
        if (b.status == BlockStatus::Classified) indices.push_back(b.classIndex);
    std::sort(indices.begin(), indices.end());
    indices.erase(std::unique(indices.begin(), indices.end()), indices.end());
    for (int k : indices) {
        WindClass c;
        c.index = k;
        c.lowMs = k * o.classStepMs;
        c.highMs = (k + 1) * o.classStepMs;
        c.centreMs = (k + 0.5) * o.classStepMs;
        for (const auto& b : cat.blocks)
            if (b.status == BlockStatus::Classified && b.classIndex == k) c.blocks.push_back(b.index);
        // Representative: closest to the centre; ties: quality, then time.
        std::size_t best = c.blocks.front();
        for (std::size_t i : c.blocks) {
            const BlockStats& x = cat.blocks[i];
            const BlockStats& y = cat.blocks[best];
            const double dx = std::fabs(x.rmsSpeedMs - c.centreMs), dy = std::fabs(y.rmsSpeedMs - c.centreMs);
            bool better = false;
            if (dx != dy)
                better = dx < dy;
            else if (x.validFraction != y.validFraction)
                better = x.validFraction > y.validFraction;
            else if (x.interpolatedSamples != y.interpolatedSamples)
                better = x.interpolatedSamples < y.interpolatedSamples;
            if (better) best = i;  // equal in all: the earlier (already best) stays
        }
        c.representative = best;
        cat.classes.push_back(c);
    }
    return cat;
}

std::string formatBlockTable(const WindSeries& s, const BlockCatalog& cat) {
    std::ostringstream os;
    const auto& q = s.quality;
    os << "Wind series: " << s.size() << " samples at " << fmt("%g", s.rateHz) << " Hz, "
       << fmt("%g", s.getDurationS()) << " s from " << s.startTime << " (" << s.sourceFiles.size() << " file"
       << (s.sourceFiles.size() == 1 ? "" : "s") << ")\n";
    os << "Quality: " << q.records << " records; " << q.nanRecords << " NAN, " << q.diagnosticRecords
       << " diagnostic-flagged, " << q.outOfRangeRecords << " out of range; " << q.spikes << " spikes ("
       << q.spikesReplaced << " replaced); " << q.interpolated << " samples interpolated (" << q.shortGaps
       << " short gaps), " << q.missing << " missing (" << q.longGaps << " long gaps); longest gap "
       << fmt("%g", q.longestGapS) << " s; " << q.offGridRecords << " off-grid records\n\n";
    os << "Blocks of " << fmt("%g", cat.options.blockS) << " s (class step " << fmt("%g", cat.options.classStepMs)
       << " m/s, max missing " << fmt("%g", 100 * cat.options.maxMissingFraction) << " %):\n";
    char line[512];
    std::snprintf(line, sizeof line, "%5s  %-26s %8s %7s %8s %8s %7s %6s %7s %6s  %s\n", "block", "start",
                  "dur[s]", "valid%", "rms[m/s]", "mean[m/s]", "dir[deg]", "TI", "w[m/s]", "class", "status");
    os << line;
    for (const auto& b : cat.blocks) {
        std::string cls = b.classIndex >= 0 ? fmt("%g", (b.classIndex + 0.5) * cat.options.classStepMs) : "-";
        std::snprintf(line, sizeof line, "%5zu  %-26s %8.1f %7.2f %8.3f %8.3f %7.1f %6.3f %7.3f %6s  %s%s%s\n",
                      b.index, b.startTime.c_str(), b.durationS, 100 * b.validFraction, b.rmsSpeedMs, b.meanSpeedMs,
                      units::radToDeg(b.meanDirectionRad), b.turbulenceIntensity, b.meanW, cls.c_str(),
                      statusName(b.status), b.reason.empty() ? "" : ": ", b.reason.c_str());
        os << line;
    }
    os << "\nClasses (rms horizontal speed, labelled by the class centre):\n";
    if (cat.classes.empty()) os << "  none (no full valid block)\n";
    for (const auto& c : cat.classes) {
        std::snprintf(line, sizeof line, "  %6g m/s  [%g, %g)  %zu block(s), representative block %zu (rms %.3f m/s)\n",
                      c.centreMs, c.lowMs, c.highMs, c.blocks.size(), c.representative,
                      cat.blocks[c.representative].rmsSpeedMs);
        os << line;
    }
    return os.str();
}

nlohmann::json catalogToJson(const WindSeries& s, const BlockCatalog& cat) {
    using nlohmann::json;
    json j;
    j["schema"] = "boresight.wind-catalog/1";
    json src = json::array();
    for (const auto& f : s.sourceFiles) src.push_back({{"file", f}, {"sha256", sha256File(f)}});
    j["sources"] = src;
    const auto& q = s.quality;
    j["series"] = {{"start_time", s.startTime},
                   {"time_kind", s.timeKind == TimeKind::Timestamp ? "timestamp" : "seconds"},
                   {"rate_hz", s.rateHz},
                   {"samples", s.size()},
                   {"duration_s", s.getDurationS()},
                   {"quality",
                    {{"records", q.records},
                     {"nan_records", q.nanRecords},
                     {"diagnostic_records", q.diagnosticRecords},
                     {"out_of_range_records", q.outOfRangeRecords},
                     {"spikes", q.spikes},
                     {"spikes_replaced", q.spikesReplaced},
                     {"off_grid_records", q.offGridRecords},
                     {"interpolated_samples", q.interpolated},
                     {"missing_samples", q.missing},
                     {"short_gaps", q.shortGaps},
                     {"long_gaps", q.longGaps},
                     {"longest_gap_s", q.longestGapS}}}};
    j["options"] = {{"block_s", cat.options.blockS},
                    {"class_step_ms", cat.options.classStepMs},
                    {"max_missing_fraction", cat.options.maxMissingFraction}};
    json blocks = json::array();
    for (const auto& b : cat.blocks) {
        json jb = {{"index", b.index},
                   {"status", statusName(b.status)},
                   {"reason", b.reason},
                   {"start_s", b.startS},
                   {"start_time", b.startTime},
                   {"duration_s", b.durationS},
                   {"first_sample", b.firstSample},
                   {"samples", b.samples},
                   {"valid_samples", b.validSamples},
                   {"missing_samples", b.missingSamples},
                   {"interpolated_samples", b.interpolatedSamples},
                   {"spike_samples", b.spikeSamples},
                   {"valid_fraction", b.validFraction},
                   {"rms_speed_ms", b.rmsSpeedMs},
                   {"mean_speed_ms", b.meanSpeedMs},
                   {"vector_mean_speed_ms", b.vectorMeanSpeedMs},
                   {"sigma_speed_ms", b.sigmaSpeedMs},
                   {"turbulence_intensity", b.turbulenceIntensity},
                   {"mean_direction_deg", units::radToDeg(b.meanDirectionRad)},
                   {"mean_u_ms", b.meanU},
                   {"mean_v_ms", b.meanV},
                   {"mean_w_ms", b.meanW},
                   {"sigma_u_ms", b.sigmaU},
                   {"sigma_v_ms", b.sigmaV},
                   {"sigma_w_ms", b.sigmaW}};
        jb["class"] = b.classIndex >= 0 ? json(b.classIndex) : json(nullptr);
        jb["class_centre_ms"] =
            b.classIndex >= 0 ? json((b.classIndex + 0.5) * cat.options.classStepMs) : json(nullptr);
        blocks.push_back(jb);
    }
    j["blocks"] = blocks;
    json classes = json::array();
    for (const auto& c : cat.classes)
        classes.push_back({{"index", c.index},
                           {"low_ms", c.lowMs},
                           {"high_ms", c.highMs},
                           {"centre_ms", c.centreMs},
                           {"blocks", c.blocks},
                           {"representative", c.representative}});
    j["classes"] = classes;
    return j;
}

WindSeries calcRescaledSeries(const WindSeries& in, double r) {
    if (!std::isfinite(r) || r <= 0 || r > 100)
        throw InputError("", "rescale", "the speed ratio must be positive and at most 100");
    WindSeries s = in;
    for (std::size_t i = 0; i < s.size(); ++i) {
        s.t[i] /= r;
        s.u[i] *= r;
        s.v[i] *= r;
        s.w[i] *= r;
    }
    s.rateHz *= r;
    return s;
}

}  // namespace boresight::wind
