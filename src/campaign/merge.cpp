#include "src/campaign/merge.hpp"

#include <unistd.h>

#include <filesystem>
#include <map>

#include "src/campaign/database.hpp"
#include "src/campaign/folder.hpp"
#include "src/common/error.hpp"
#include "src/common/utc_time.hpp"

namespace fs = std::filesystem;

namespace boresight::campaign {
namespace {

int rank(CaseStatus status) {
    if (status == CaseStatus::Done) return 3;
    if (status == CaseStatus::Failed) return 2;
    return 1;  // pending / running
}

/// Hard-link (or copy) the tree `from` to `to`, atomically: into a temporary
/// sibling first, renamed into place when complete.
void linkTree(const fs::path& from, const fs::path& to) {
    const fs::path tmp = to.parent_path() / ("." + to.filename().string() + ".merge." + std::to_string(::getpid()));
    std::error_code ec;
    fs::remove_all(tmp, ec);
    fs::create_directories(tmp);
    for (const auto& e : fs::recursive_directory_iterator(from)) {
        const fs::path rel = e.path().lexically_relative(from);
        if (e.is_directory()) {
            fs::create_directories(tmp / rel);
            continue;
        }
        fs::create_directories((tmp / rel).parent_path());
        fs::create_hard_link(e.path(), tmp / rel, ec);
        if (ec) fs::copy_file(e.path(), tmp / rel, fs::copy_options::overwrite_existing);
    }
    fs::remove_all(to, ec);
    fs::rename(tmp, to);
}

bool sameFigures(const CaseRow& a, const CaseRow& b) {
    if (a.figures.size() != b.figures.size()) return false;
    for (std::size_t i = 0; i < a.figures.size(); ++i)
        if (a.figures[i] != b.figures[i]) return false;
    return true;
}

}  // namespace

MergeStats mergeCampaigns(const std::vector<std::string>& sources, const std::string& outDir) {
    if (sources.empty()) throw InputError("campaign merge", "", "no campaign folders to merge");
    const fs::path target = fs::absolute(outDir).lexically_normal();
    for (const auto& s : sources)
        if (fs::exists(s) && fs::exists(target) && fs::equivalent(s, target))
            throw InputError(s, "", "the merge target --out must not be one of the sources");
    for (const auto& s : sources)
        if (!fs::exists(databasePath(s))) throw InputError(s, "", "not a campaign folder (no campaign.sqlite)");

    std::error_code ec;
    fs::create_directories(target / "runs", ec);
    FolderLock lock(target);
    Database out(databasePath(target).string());
    MergeStats st;
    std::string campaign = out.getMeta("campaign").value_or("");
    std::string sweepSha = out.getMeta("sweep_sha256").value_or("");
    std::map<std::string, CaseRow> have;
    for (auto& r : out.loadCases()) have.emplace(r.id, std::move(r));

    for (const auto& src : sources) {
        Database in(databasePath(src).string(), true);
        const std::string name = in.getMeta("campaign").value_or("");
        if (campaign.empty()) {
            campaign = name;
            out.transaction([&] {
                for (const char* k : {"campaign", "description", "sweep_file", "sweep_dir", "sweep_sha256", "sweep_text",
                                      "created_utc", "boresight_version"})
                    if (auto v = in.getMeta(k)) out.setMeta(k, *v);
                out.setMeta("shard", "");
            });
            sweepSha = in.getMeta("sweep_sha256").value_or("");
        } else if (name != campaign) {
            throw InputError(src, "", "holds campaign '" + name + "', the others '" + campaign +
                                          "'; only folders of one campaign can be merged");
        }
        if (auto sha = in.getMeta("sweep_sha256"); sha && *sha != sweepSha)
            st.warnings.push_back(src + ": ran from a different version of the sweep file than the first folder");
        ++st.sources;
        const std::vector<CaseRow> rows = in.loadCases();
        out.transaction([&] {
            for (const CaseRow& r : rows) {
                auto it = have.find(r.id);
                if (it != have.end()) {
                    if (rank(r.status) <= rank(it->second.status)) {
                        ++st.kept;
                        if (r.status == CaseStatus::Done && it->second.status == CaseStatus::Done && !sameFigures(r, it->second)) {
                            ++st.differing;
                            st.warnings.push_back("case " + r.id + " (" + r.name + ") is done in " + src +
                                                  " with other figures than already merged; kept the first");
                        }
                        continue;
                    }
                    ++st.replaced;
                } else {
                    ++st.added;
                }
                CaseRow copy = r;
                if (copy.status == CaseStatus::Running) copy.status = CaseStatus::Pending;
                if (!r.runDir.empty()) {
                    const fs::path from = fs::path(src) / r.runDir;
                    if (fs::is_directory(from)) linkTree(from, target / r.runDir);
                    else {
                        st.warnings.push_back("case " + r.id + ": run directory " + from.string() + " is missing");
                        copy.runDir.clear();
                    }
                }
                out.putCase(copy);
                have[r.id] = copy;
            }
        });
    }
    out.setMeta("updated_utc", utcNow());
    return st;
}

}  // namespace boresight::campaign
