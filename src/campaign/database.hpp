#pragma once
// The results database of a campaign: DIR/campaign.sqlite (SQLite, WAL mode,
// synchronous=FULL). One row per case; every state change is one transaction,
// so a process killed at any moment leaves a consistent database: completed
// cases stay completed, cases in flight show as 'running' and are run again.
// Schema: docs/campaigns.md ("Results database").
#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

#include "src/campaign/case_result.hpp"

struct sqlite3;

namespace boresight::campaign {

/// State of a case in the campaign database (the `status` column).
enum class CaseStatus { Pending, Running, Done, Failed };
/// "pending", "running", "done", "failed": the text in the database and in reports.
const char* caseStatusName(CaseStatus s);
/// Inverse of caseStatusName; RunError for any other text (a database not written by boresight).
CaseStatus parseCaseStatus(const std::string& text);

/// One row of the `cases` table. Figures are arcsec; times seconds.
struct CaseRow {
    std::string id, name, group;
    long long seq = 0;
    std::string parameters = "{}", caseJson = "{}", caseYaml;  // JSON / JSON / YAML text
    CaseStatus status = CaseStatus::Pending;
    long long attempts = 0;
    std::string runStatus, error, worker, host, startedUtc, finishedUtc, runDir, summary;
    std::optional<double> wallS, elapsedS, simS, realTimeFactor;
    std::vector<std::optional<double>> figures;                // figureColumns() order
    // Case keys extracted for queries and reports (NULL when the case has none).
    std::string caseType, scanPattern;
    std::optional<double> elevationDeg, azimuthDeg, windSpeedMs, windAoaDeg, durationS;
    std::optional<bool> scanFeedforward;

    /// Figure by column name ("pe_xel_dynamic"); empty if NULL.
    std::optional<double> figure(const std::string& column) const;
};

/// The 30 figure columns: {pe,control,residual,pe_corrected,residual_corrected}_{xel,el}_{static,dynamic,peak}
/// (the last two parts: after the pointing model, docs/pointing.md).
const std::vector<std::string>& figureColumns();

/// Fill the extracted key columns of `row` from its case JSON.
void extractCaseKeys(CaseRow& row);

class Database {
public:
    /// Open `path`, creating the file and schema unless readOnly. Throws
    /// RunError if the file is not a boresight campaign database or is of a
    /// newer schema.
    explicit Database(const std::string& path, bool readOnly = false);
    ~Database();
    Database(const Database&) = delete;
    Database& operator=(const Database&) = delete;

    const std::string& path() const { return path_; }

    /// Run `fn` in one IMMEDIATE transaction; rolled back if it throws.
    template <class F>
    void transaction(F&& fn) {
        exec("BEGIN IMMEDIATE");
        try {
            fn();
        } catch (...) {
            exec("ROLLBACK");
            throw;
        }
        exec("COMMIT");
    }

    std::optional<std::string> getMeta(const std::string& key);
    void setMeta(const std::string& key, const std::string& value);

    std::vector<CaseRow> loadCases();
    std::optional<CaseRow> findCase(const std::string& id);
    /// Insert or replace a whole row.
    void putCase(const CaseRow& row);
    /// Update name/group/seq/parameters/case text of a row that is not done.
    void refreshCase(const CaseRow& row);
    void setStatus(const std::string& id, CaseStatus status);
    /// status = running, attempts + 1, started time, worker.
    void markRunning(const std::string& id, const std::string& worker, const std::string& startedUtc);
    /// status = done (runStatus ok) or failed; figures and timings from the summary.
    void recordResult(const std::string& id, const CaseResult& r);
    void deleteCase(const std::string& id);
    /// Cases left 'running' by a killed campaign back to 'pending'; returns how many.
    int resetInterrupted();

    /// PRAGMA integrity_check: "ok" or the problems.
    std::string integrityCheck();

    void exec(const std::string& sql);

private:
    sqlite3* db_ = nullptr;
    std::string path_;
    int schemaVersion_ = 0;   // of the file as opened (a read-only schema 1 file is not upgraded)
};

}  // namespace boresight::campaign
