#include "src/sim/contributions.hpp"

#include <cmath>
#include <limits>

#include "src/common/format.hpp"
#include "src/common/units.hpp"

namespace boresight::sim {

const char* partKindName(PartKind k) {
    switch (k) {
        case PartKind::Mode: return "mode";
        case PartKind::Axis: return "axis";
        case PartKind::StaticCorrection: return "static_correction";
        case PartKind::Command: return "command";
    }
    return "?";
}

ContributionAccumulator::ContributionAccumulator(int parts)
    : parts_(parts),
      k_(static_cast<std::size_t>(parts * kSpectrumChannels), 0.0),
      s_(k_.size(), 0.0), ss_(k_.size(), 0.0), st_(k_.size(), 0.0) {}

void ContributionAccumulator::add(const double* contribution, const double* total) {
    constexpr int C = kSpectrumChannels;
    if (n_ == 0) {
        for (int c = 0; c < C; ++c) kt_[c] = total[c];
        for (std::size_t j = 0; j < k_.size(); ++j) k_[j] = contribution[j];
    }
    double dt[C];
    for (int c = 0; c < C; ++c) {
        dt[c] = total[c] - kt_[c];
        t_[c] += dt[c];
        tt_[c] += dt[c] * dt[c];
    }
    for (int p = 0; p < parts_; ++p)
        for (int c = 0; c < C; ++c) {
            const std::size_t j = static_cast<std::size_t>(p * C + c);
            const double d = contribution[j] - k_[j];
            s_[j] += d;
            ss_[j] += d * d;
            st_[j] += d * dt[c];
        }
    ++n_;
}

double ContributionAccumulator::variance(int c) const {
    if (n_ == 0) return std::numeric_limits<double>::quiet_NaN();
    const double n = double(n_);
    return std::max(0.0, tt_[c] / n - (t_[c] / n) * (t_[c] / n));
}

double ContributionAccumulator::share(int p, int c) const {
    const double v = variance(c);
    if (!(v > 0)) return std::numeric_limits<double>::quiet_NaN();
    const double n = double(n_);
    const std::size_t j = static_cast<std::size_t>(p * kSpectrumChannels + c);
    return (st_[j] / n - (s_[j] / n) * (t_[c] / n)) / v;
}

double ContributionAccumulator::ownShare(int p, int c) const {
    const double v = variance(c);
    if (!(v > 0)) return std::numeric_limits<double>::quiet_NaN();
    const double n = double(n_);
    const std::size_t j = static_cast<std::size_t>(p * kSpectrumChannels + c);
    return std::max(0.0, ss_[j] / n - (s_[j] / n) * (s_[j] / n)) / v;
}

}  // namespace boresight::sim

namespace boresight::sim {

namespace {

std::string partName(const ContributionPart& p) {
    switch (p.kind) {
        case PartKind::Mode: return "mode " + std::to_string(p.mode + 1);
        case PartKind::Axis: return "axis mode " + std::to_string(p.mode + 1);
        case PartKind::StaticCorrection: return "static correction";
        case PartKind::Command: return "command";
    }
    return "?";
}

std::string percent(double v) { return std::isfinite(v) ? formatFixed(100 * v, 1, true) : "-"; }

}  // namespace

nlohmann::json contributionsJson(const std::string& caseName, const RunResult& run, const Contributions& k) {
    const auto& names = spectrumChannelNames();
    nlohmann::json j;
    j["case"] = caseName;
    j["solver"] = "modal";
    j["rule"] = "share = cov(part, total) / var(total) over the statistics window (sums to 1); own = var(part) / "
                "var(total); 1 - sum(own) = the cross terms";
    j["statistics_window_s"] = {run.statsStart, run.statsEnd};
    j["samples"] = k.samples;
    const PointingStats* stats[3] = {&run.total, &run.control, &run.residual};
    nlohmann::json dyn, var, own;
    for (int c = 0; c < kSpectrumChannels; ++c) {
        const SeriesStats& s = c % 2 == 0 ? stats[c / 2]->xel : stats[c / 2]->el;
        dyn[names[c]] = units::radToArcsec(s.dynamic);
        var[names[c]] = units::radToArcsec(std::sqrt(k.variance[c]));
        own[names[c]] = k.sumOwnShares[c];
    }
    j["dynamic_arcsec"] = dyn;
    j["sample_rms_arcsec"] = var;
    j["sum_own_shares"] = own;
    nlohmann::json parts = nlohmann::json::array();
    for (const ContributionPart& p : k.parts) {
        nlohmann::json e;
        e["name"] = partName(p);
        e["kind"] = partKindName(p.kind);
        if (p.kind == PartKind::Mode || p.kind == PartKind::Axis) {
            e["mode"] = p.mode + 1;
            e["frequency_hz"] = p.frequencyHz;
            e["damping_ratio"] = p.dampingRatio;
            e["dominant_part"] = p.dominantPart;
            e["motion"] = p.motion;
        }
        nlohmann::json sh, ow;
        for (int c = 0; c < kSpectrumChannels; ++c) {
            sh[names[c]] = std::isfinite(p.share[c]) ? nlohmann::json(p.share[c]) : nlohmann::json();
            ow[names[c]] = std::isfinite(p.ownShare[c]) ? nlohmann::json(p.ownShare[c]) : nlohmann::json();
        }
        e["share"] = sh;
        e["own"] = ow;
        parts.push_back(e);
    }
    j["parts"] = parts;
    return j;
}

std::vector<ContributionRow> contributionRows(const Contributions& k, double minShare) {
    std::vector<ContributionRow> rows;
    ContributionRow rest;
    rest.kind = ContributionRow::Kind::OtherModes;
    int restCount = 0;
    bool restWritten = false;
    auto writeRest = [&] {
        if (restCount > 0 && !restWritten) {
            rest.name = std::to_string(restCount) + " other modes";
            rows.push_back(rest);
        }
        restWritten = true;
    };
    for (const ContributionPart& p : k.parts) {
        const bool big = std::abs(p.share[0]) >= minShare || std::abs(p.share[1]) >= minShare ||
                         p.ownShare[0] >= minShare || p.ownShare[1] >= minShare;
        const bool mode = p.kind == PartKind::Mode || p.kind == PartKind::Axis;
        if (mode && !big) {
            rest.value[0] += p.share[0];
            rest.value[1] += p.share[1];
            rest.value[2] += p.ownShare[0];
            rest.value[3] += p.ownShare[1];
            ++restCount;
            continue;
        }
        if (!mode) writeRest();   // the small modes after the modes, before the other parts
        ContributionRow r;
        r.name = partName(p);
        r.mode = mode;
        r.frequencyHz = p.frequencyHz;
        r.dampingRatio = p.dampingRatio;
        r.motion = p.motion;
        r.value = {p.share[0], p.share[1], p.ownShare[0], p.ownShare[1]};
        rows.push_back(r);
    }
    writeRest();
    ContributionRow sum;
    sum.kind = ContributionRow::Kind::Sum;
    sum.name = "sum";
    for (const ContributionPart& p : k.parts)
        for (int c = 0; c < 2; ++c) sum.value[c] += p.share[c];
    sum.value[2] = k.sumOwnShares[0];
    sum.value[3] = k.sumOwnShares[1];
    rows.push_back(sum);
    return rows;
}

std::string contributionsMarkdown(const std::string& caseName, const RunResult& run, const Contributions& k,
                                  double minShare) {
    std::string s = "# Contributions to the dynamic pointing error: " + caseName + "\n\n";
    s += "Modal solver (" + std::to_string(run.modal.modes) + " modes below " + formatGeneral(run.modal.cutoffHz) +
         " Hz, drives free), statistics window " + formatShortest(run.statsStart) + "-" +
         formatShortest(run.statsEnd) + " s. Dynamic PE XEL " + formatFixed(units::radToArcsec(run.total.xel.dynamic), 3) +
         "\", EL " + formatFixed(units::radToArcsec(run.total.el.dynamic), 3) + "\".\n\n";
    s += "share = cov(part, PE) / var(PE) (the shares add up to 100 %); own = var(part) / var(PE). "
         "100 % - the sum of own is the cross terms (negative: parts that cancel).\n\n";
    s += "| part | f [Hz] | damping [%] | dominant part and motion | XEL [%] | EL [%] | XEL own [%] | EL own [%] |\n";
    s += "|---|---|---|---|---|---|---|---|\n";
    for (const ContributionRow& r : contributionRows(k, minShare)) {
        if (r.kind == ContributionRow::Kind::Part)
            s += "| " + r.name + " | " + (r.mode ? formatGeneral(r.frequencyHz, 4) : "") + " | " +
                 (r.mode ? formatFixed(100 * r.dampingRatio, 2) : "") + " | " + (r.mode ? r.motion : "") + " | ";
        else
            s += "| " + std::string(r.kind == ContributionRow::Kind::Sum ? "**sum**" : r.name) + " | | | | ";
        s += percent(r.value[0]) + " | " + percent(r.value[1]) + " | " + percent(r.value[2]) + " | " +
             percent(r.value[3]) + " |\n";
    }
    return s;
}

}  // namespace boresight::sim
