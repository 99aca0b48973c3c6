#include "src/campaign/database.hpp"

#include <sqlite3.h>

#include <filesystem>
#include <functional>

#include "src/common/error.hpp"

namespace fs = std::filesystem;

namespace boresight::campaign {
namespace {

// 1: the 18 raw figure columns; 2: + the 12 after the pointing model
// (pe_corrected_*, residual_corrected_*), added to a version 1 file when it
// is opened for writing.
constexpr int kSchemaVersion = 2;

const char* kSchema = R"sql(
CREATE TABLE IF NOT EXISTS meta (
  key   TEXT PRIMARY KEY,
  value TEXT NOT NULL
);
CREATE TABLE IF NOT EXISTS cases (
  id               TEXT PRIMARY KEY,
  name             TEXT NOT NULL,
  sweep            TEXT NOT NULL,
  seq              INTEGER NOT NULL,
  parameters       TEXT NOT NULL,
  case_json        TEXT NOT NULL,
  case_yaml        TEXT NOT NULL,
  case_type        TEXT,
  elevation_deg    REAL,
  azimuth_deg      REAL,
  wind_speed_ms    REAL,
  wind_aoa_deg     REAL,
  scan_pattern     TEXT,
  scan_feedforward INTEGER,
  duration_s       REAL,
  status           TEXT NOT NULL CHECK (status IN ('pending', 'running', 'done', 'failed')),
  attempts         INTEGER NOT NULL DEFAULT 0,
  run_status       TEXT,
  error            TEXT,
  worker           TEXT,
  host             TEXT,
  started_utc      TEXT,
  finished_utc     TEXT,
  wall_s           REAL,
  elapsed_s        REAL,
  sim_s            REAL,
  real_time_factor REAL,
  pe_xel_static REAL, pe_xel_dynamic REAL, pe_xel_peak REAL,
  pe_el_static REAL, pe_el_dynamic REAL, pe_el_peak REAL,
  control_xel_static REAL, control_xel_dynamic REAL, control_xel_peak REAL,
  control_el_static REAL, control_el_dynamic REAL, control_el_peak REAL,
  residual_xel_static REAL, residual_xel_dynamic REAL, residual_xel_peak REAL,
  residual_el_static REAL, residual_el_dynamic REAL, residual_el_peak REAL,
  pe_corrected_xel_static REAL, pe_corrected_xel_dynamic REAL, pe_corrected_xel_peak REAL,
  pe_corrected_el_static REAL, pe_corrected_el_dynamic REAL, pe_corrected_el_peak REAL,
  residual_corrected_xel_static REAL, residual_corrected_xel_dynamic REAL, residual_corrected_xel_peak REAL,
  residual_corrected_el_static REAL, residual_corrected_el_dynamic REAL, residual_corrected_el_peak REAL,
  run_dir          TEXT,
  summary          TEXT
);
CREATE INDEX IF NOT EXISTS cases_status ON cases(status);
)sql";

/// Non-figure columns in table order.
const std::vector<std::string> kBaseColumns = {
    "id",           "name",          "sweep",        "seq",          "parameters",       "case_json",
    "case_yaml",    "case_type",     "elevation_deg", "azimuth_deg", "wind_speed_ms",    "wind_aoa_deg",
    "scan_pattern", "scan_feedforward", "duration_s", "status",      "attempts",         "run_status",
    "error",        "worker",        "host",         "started_utc",  "finished_utc",     "wall_s",
    "elapsed_s",    "sim_s",         "real_time_factor"};
const std::vector<std::string> kTailColumns = {"run_dir", "summary"};

class Stmt {
public:
    Stmt(sqlite3* db, const std::string& sql) : db_(db) {
        if (sqlite3_prepare_v2(db, sql.c_str(), -1, &st_, nullptr) != SQLITE_OK)
            throw RunError(std::string("SQLite: cannot prepare '") + sql.substr(0, 60) + "': " + sqlite3_errmsg(db));
    }
    ~Stmt() { sqlite3_finalize(st_); }
    Stmt(const Stmt&) = delete;
    Stmt& operator=(const Stmt&) = delete;

    void bind(int i, const std::string& s) { sqlite3_bind_text(st_, i, s.c_str(), static_cast<int>(s.size()), SQLITE_TRANSIENT); }
    void bindTextOrNull(int i, const std::string& s) {
        if (s.empty()) sqlite3_bind_null(st_, i);
        else bind(i, s);
    }
    void bind(int i, long long v) { sqlite3_bind_int64(st_, i, v); }
    void bind(int i, const std::optional<double>& v) {
        if (v) sqlite3_bind_double(st_, i, *v);
        else sqlite3_bind_null(st_, i);
    }
    void bind(int i, const std::optional<bool>& v) {
        if (v) sqlite3_bind_int(st_, i, *v ? 1 : 0);
        else sqlite3_bind_null(st_, i);
    }
    /// true while rows come.
    bool step() {
        int rc = sqlite3_step(st_);
        if (rc == SQLITE_ROW) return true;
        if (rc == SQLITE_DONE) return false;
        throw RunError(std::string("SQLite: ") + sqlite3_errmsg(db_));
    }
    std::string text(int c) const {
        const unsigned char* t = sqlite3_column_text(st_, c);
        return t ? reinterpret_cast<const char*>(t) : "";
    }
    long long integer(int c) const { return sqlite3_column_int64(st_, c); }
    std::optional<double> real(int c) const {
        if (sqlite3_column_type(st_, c) == SQLITE_NULL) return std::nullopt;
        return sqlite3_column_double(st_, c);
    }
    std::optional<bool> boolean(int c) const {
        if (sqlite3_column_type(st_, c) == SQLITE_NULL) return std::nullopt;
        return sqlite3_column_int(st_, c) != 0;
    }

private:
    sqlite3* db_;
    sqlite3_stmt* st_ = nullptr;
};

/// The figure parts, in column order; the summary.json key is PART_arcsec.
const char* const kFigureParts[] = {"pe", "control", "residual", "pe_corrected", "residual_corrected"};

/// Whether `column` (a figure column) exists in a file of `schemaVersion`.
bool figureColumnExists(const std::string& column, int schemaVersion) {
    return schemaVersion >= 2 || column.find("_corrected_") == std::string::npos;
}

/// The column list of SELECT and INSERT; a figure column a schema 1 file
/// (read-only, not upgraded) lacks reads as NULL.
std::string allColumns(int schemaVersion) {
    std::string s;
    auto add = [&](const std::string& c) { s += (s.empty() ? "" : ", ") + c; };
    for (const auto& c : kBaseColumns) add(c);
    for (const auto& c : figureColumns()) add(figureColumnExists(c, schemaVersion) ? c : "NULL");
    for (const auto& c : kTailColumns) add(c);
    return s;
}

int columnCount() { return static_cast<int>(kBaseColumns.size() + figureColumns().size() + kTailColumns.size()); }

CaseRow readRow(const Stmt& s) {
    CaseRow r;
    int c = 0;
    r.id = s.text(c++);
    r.name = s.text(c++);
    r.group = s.text(c++);
    r.seq = s.integer(c++);
    r.parameters = s.text(c++);
    r.caseJson = s.text(c++);
    r.caseYaml = s.text(c++);
    r.caseType = s.text(c++);
    r.elevationDeg = s.real(c++);
    r.azimuthDeg = s.real(c++);
    r.windSpeedMs = s.real(c++);
    r.windAoaDeg = s.real(c++);
    r.scanPattern = s.text(c++);
    r.scanFeedforward = s.boolean(c++);
    r.durationS = s.real(c++);
    r.status = parseCaseStatus(s.text(c++));
    r.attempts = s.integer(c++);
    r.runStatus = s.text(c++);
    r.error = s.text(c++);
    r.worker = s.text(c++);
    r.host = s.text(c++);
    r.startedUtc = s.text(c++);
    r.finishedUtc = s.text(c++);
    r.wallS = s.real(c++);
    r.elapsedS = s.real(c++);
    r.simS = s.real(c++);
    r.realTimeFactor = s.real(c++);
    for (std::size_t i = 0; i < figureColumns().size(); ++i) r.figures.push_back(s.real(c++));
    r.runDir = s.text(c++);
    r.summary = s.text(c++);
    return r;
}

/// The columns that define a case (name .. duration_s, in table order), from
/// parameter index c on; returns the next index.
int bindDefinition(Stmt& s, const CaseRow& r, int c) {
    s.bind(c++, r.name);
    s.bind(c++, r.group);
    s.bind(c++, r.seq);
    s.bind(c++, r.parameters);
    s.bind(c++, r.caseJson);
    s.bind(c++, r.caseYaml);
    s.bindTextOrNull(c++, r.caseType);
    s.bind(c++, r.elevationDeg);
    s.bind(c++, r.azimuthDeg);
    s.bind(c++, r.windSpeedMs);
    s.bind(c++, r.windAoaDeg);
    s.bindTextOrNull(c++, r.scanPattern);
    s.bind(c++, r.scanFeedforward);
    s.bind(c++, r.durationS);
    return c;
}

void bindRow(Stmt& s, const CaseRow& r) {
    int c = 1;
    s.bind(c++, r.id);
    c = bindDefinition(s, r, c);
    s.bind(c++, std::string(caseStatusName(r.status)));
    s.bind(c++, r.attempts);
    s.bindTextOrNull(c++, r.runStatus);
    s.bindTextOrNull(c++, r.error);
    s.bindTextOrNull(c++, r.worker);
    s.bindTextOrNull(c++, r.host);
    s.bindTextOrNull(c++, r.startedUtc);
    s.bindTextOrNull(c++, r.finishedUtc);
    s.bind(c++, r.wallS);
    s.bind(c++, r.elapsedS);
    s.bind(c++, r.simS);
    s.bind(c++, r.realTimeFactor);
    for (std::size_t i = 0; i < figureColumns().size(); ++i)
        s.bind(c++, i < r.figures.size() ? r.figures[i] : std::optional<double>());
    s.bindTextOrNull(c++, r.runDir);
    s.bindTextOrNull(c++, r.summary);
}

std::optional<double> jsonNumber(const nlohmann::json& j) {
    if (j.is_number()) return j.get<double>();
    return std::nullopt;
}

}  // namespace

const char* caseStatusName(CaseStatus s) {
    switch (s) {
        case CaseStatus::Pending: return "pending";
        case CaseStatus::Running: return "running";
        case CaseStatus::Done: return "done";
        case CaseStatus::Failed: return "failed";
    }
    return "pending";
}

CaseStatus parseCaseStatus(const std::string& text) {
    for (CaseStatus s : {CaseStatus::Pending, CaseStatus::Running, CaseStatus::Done, CaseStatus::Failed})
        if (text == caseStatusName(s)) return s;
    throw RunError("campaign database: unknown case status '" + text + "' (pending, running, done, failed)");
}

const std::vector<std::string>& figureColumns() {
    static const std::vector<std::string> cols = [] {
        std::vector<std::string> c;
        for (const char* part : kFigureParts)
            for (const char* coord : {"xel", "el"})
                for (const char* stat : {"static", "dynamic", "peak"})
                    c.push_back(std::string(part) + "_" + coord + "_" + stat);
        return c;
    }();
    return cols;
}

std::optional<double> CaseRow::figure(const std::string& column) const {
    const auto& cols = figureColumns();
    for (std::size_t i = 0; i < cols.size() && i < figures.size(); ++i)
        if (cols[i] == column) return figures[i];
    return std::nullopt;
}

void extractCaseKeys(CaseRow& row) {
    nlohmann::json j = nlohmann::json::parse(row.caseJson, nullptr, false);
    if (j.is_discarded() || !j.is_object()) return;
    auto num = [&](const nlohmann::json& parent, const char* key) -> std::optional<double> {
        if (!parent.is_object() || !parent.contains(key)) return std::nullopt;
        return jsonNumber(parent[key]);
    };
    row.caseType = j.contains("type") && j["type"].is_string() ? j["type"].get<std::string>() : "tracking";
    const nlohmann::json pose = j.value("pose", nlohmann::json::object());
    row.elevationDeg = num(pose, "elevation_deg");
    row.azimuthDeg = num(pose, "azimuth_deg");
    if (!row.azimuthDeg && pose.is_object()) row.azimuthDeg = 0.0;
    const nlohmann::json wind = j.value("wind", nlohmann::json());
    row.windSpeedMs = num(wind, "speed_ms");
    row.windAoaDeg = num(wind, "angle_of_attack_deg");
    const nlohmann::json scan = j.value("scan", nlohmann::json());
    row.scanPattern = scan.is_object() && scan.contains("pattern") && scan["pattern"].is_string()
                          ? scan["pattern"].get<std::string>()
                          : "";
    row.scanFeedforward.reset();
    if (scan.is_object()) {
        row.scanFeedforward = false;
        if (scan.contains("feedforward") && scan["feedforward"].is_boolean()) row.scanFeedforward = scan["feedforward"].get<bool>();
    }
    row.durationS = num(j, "duration_s");
    if (!row.durationS) row.durationS = 10.0;
}

Database::Database(const std::string& path, bool readOnly) : path_(path) {
    if (readOnly && !fs::exists(path)) throw InputError(path, "", "no campaign database here");
    const int flags = readOnly ? SQLITE_OPEN_READONLY : (SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE);
    if (sqlite3_open_v2(path.c_str(), &db_, flags, nullptr) != SQLITE_OK) {
        std::string msg = db_ ? sqlite3_errmsg(db_) : "out of memory";
        sqlite3_close(db_);
        db_ = nullptr;
        throw RunError("cannot open campaign database " + path + ": " + msg);
    }
    sqlite3_busy_timeout(db_, 30000);
    try {
        if (!readOnly) {
            exec("PRAGMA journal_mode=WAL");
            exec("PRAGMA synchronous=FULL");
            exec(kSchema);
            auto v = getMeta("schema_version");
            if (!v) setMeta("schema_version", std::to_string(kSchemaVersion));
            else if (*v == "1") {
                // Upgrade: the columns after the pointing model (NULL for the cases run before).
                transaction([&] {
                    for (const std::string& c : figureColumns())
                        if (!figureColumnExists(c, 1)) exec("ALTER TABLE cases ADD COLUMN " + c + " REAL");
                    setMeta("schema_version", "2");
                });
            }
        }
        auto v = getMeta("schema_version");
        if (!v) throw InputError(path, "", "not a boresight campaign database (no schema_version)");
        if (std::stoi(*v) > kSchemaVersion)
            throw InputError(path, "", "campaign database schema " + *v + " is newer than this boresight (" +
                                           std::to_string(kSchemaVersion) + ")");
        schemaVersion_ = std::stoi(*v);
    } catch (...) {
        sqlite3_close(db_);
        db_ = nullptr;
        throw;
    }
}

Database::~Database() {
    if (db_) sqlite3_close(db_);
}

void Database::exec(const std::string& sql) {
    char* err = nullptr;
    if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &err) != SQLITE_OK) {
        std::string msg = err ? err : sqlite3_errmsg(db_);
        sqlite3_free(err);
        if (msg.find("no such table") != std::string::npos)
            throw InputError(path_, "", "not a boresight campaign database (" + msg + ")");
        throw RunError("SQLite (" + path_ + "): " + msg);
    }
}

std::optional<std::string> Database::getMeta(const std::string& key) {
    try {
        Stmt s(db_, "SELECT value FROM meta WHERE key = ?");
        s.bind(1, key);
        if (s.step()) return s.text(0);
    } catch (const RunError& e) {
        if (std::string(e.what()).find("no such table") != std::string::npos)
            throw InputError(path_, "", "not a boresight campaign database");
        throw;
    }
    return std::nullopt;
}

void Database::setMeta(const std::string& key, const std::string& value) {
    Stmt s(db_, "INSERT INTO meta(key, value) VALUES(?, ?) ON CONFLICT(key) DO UPDATE SET value = excluded.value");
    s.bind(1, key);
    s.bind(2, value);
    s.step();
}

std::vector<CaseRow> Database::loadCases() {
    Stmt s(db_, "SELECT " + allColumns(schemaVersion_) + " FROM cases ORDER BY seq, id");
    std::vector<CaseRow> rows;
    while (s.step()) rows.push_back(readRow(s));
    return rows;
}

std::optional<CaseRow> Database::findCase(const std::string& id) {
    Stmt s(db_, "SELECT " + allColumns(schemaVersion_) + " FROM cases WHERE id = ?");
    s.bind(1, id);
    if (s.step()) return readRow(s);
    return std::nullopt;
}

void Database::putCase(const CaseRow& row) {
    std::string q;
    for (int i = 0; i < columnCount(); ++i) q += i ? ", ?" : "?";
    Stmt s(db_, "INSERT OR REPLACE INTO cases(" + allColumns(schemaVersion_) + ") VALUES(" + q + ")");
    bindRow(s, row);
    s.step();
}

void Database::refreshCase(const CaseRow& r) {
    Stmt s(db_,
           "UPDATE cases SET name = ?, sweep = ?, seq = ?, parameters = ?, case_json = ?, case_yaml = ?, case_type = ?, "
           "elevation_deg = ?, azimuth_deg = ?, wind_speed_ms = ?, wind_aoa_deg = ?, scan_pattern = ?, "
           "scan_feedforward = ?, duration_s = ? WHERE id = ? AND status != 'done'");
    const int c = bindDefinition(s, r, 1);
    s.bind(c, r.id);
    s.step();
}

void Database::setStatus(const std::string& id, CaseStatus status) {
    Stmt s(db_, "UPDATE cases SET status = ? WHERE id = ?");
    s.bind(1, std::string(caseStatusName(status)));
    s.bind(2, id);
    s.step();
}

void Database::markRunning(const std::string& id, const std::string& worker, const std::string& startedUtc) {
    Stmt s(db_,
           "UPDATE cases SET status = 'running', attempts = attempts + 1, worker = ?, started_utc = ?, "
           "finished_utc = NULL WHERE id = ?");
    s.bind(1, worker);
    s.bind(2, startedUtc);
    s.bind(3, id);
    s.step();
}

void Database::recordResult(const std::string& id, const CaseResult& r) {
    std::string sets =
        "status = ?, run_status = ?, error = ?, worker = ?, host = ?, finished_utc = ?, elapsed_s = ?, wall_s = ?, "
        "sim_s = ?, real_time_factor = ?, run_dir = ?, summary = ?";
    for (const auto& c : figureColumns()) sets += ", " + c + " = ?";
    Stmt s(db_, "UPDATE cases SET " + sets + " WHERE id = ?");
    const nlohmann::json& sum = r.summary;
    auto get = [&](std::initializer_list<const char*> path) -> std::optional<double> {
        const nlohmann::json* cur = &sum;
        for (const char* k : path) {
            if (!cur->is_object() || !cur->contains(k)) return std::nullopt;
            cur = &(*cur)[k];
        }
        return jsonNumber(*cur);
    };
    int c = 1;
    s.bind(c++, std::string(r.runStatus == "ok" ? "done" : "failed"));
    s.bind(c++, r.runStatus);
    s.bindTextOrNull(c++, r.error);
    s.bindTextOrNull(c++, r.worker);
    s.bindTextOrNull(c++, r.host);
    s.bindTextOrNull(c++, r.finishedUtc);
    s.bind(c++, std::optional<double>(r.elapsedS));
    s.bind(c++, get({"wall_s"}));
    s.bind(c++, get({"sim_s"}));
    s.bind(c++, get({"real_time_factor"}));
    s.bindTextOrNull(c++, r.runDir);
    s.bindTextOrNull(c++, sum.is_null() ? std::string() : sum.dump());
    for (const char* part : kFigureParts) {
        const std::string key = std::string(part) + "_arcsec";
        for (const char* coord : {"xel", "el"})
            for (const char* stat : {"static", "dynamic", "peak"}) s.bind(c++, get({key.c_str(), coord, stat}));
    }
    s.bind(c++, id);
    s.step();
}

void Database::deleteCase(const std::string& id) {
    Stmt s(db_, "DELETE FROM cases WHERE id = ?");
    s.bind(1, id);
    s.step();
}

int Database::resetInterrupted() {
    exec("UPDATE cases SET status = 'pending' WHERE status = 'running'");
    return sqlite3_changes(db_);
}

std::string Database::integrityCheck() {
    Stmt s(db_, "PRAGMA integrity_check");
    std::string out;
    while (s.step()) out += (out.empty() ? "" : "; ") + s.text(0);
    return out;
}

}  // namespace boresight::campaign
