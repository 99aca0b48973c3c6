#include "wind/wind_reader.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <sstream>

#include "src/common/atomic_file.hpp"
#include "src/common/error.hpp"
#include "src/common/input_file.hpp"
#include "src/common/units.hpp"

namespace boresight::wind {
namespace {

constexpr std::size_t kMaxGridSamples = 20'000'000;  // 11.6 days at 20 Hz, about 1 GB
const char* const kRoles[] = {"time", "u", "v", "w", "speed", "direction", "diag"};

std::string lineWhere(std::size_t line) { return "line " + std::to_string(line); }

std::string lower(std::string s) {
    for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

std::string trim(const std::string& s) {
    std::size_t a = 0, b = s.size();
    while (a < b && (s[a] == ' ' || s[a] == '\t')) ++a;
    while (b > a && (s[b - 1] == ' ' || s[b - 1] == '\t')) --b;
    return s.substr(a, b - a);
}

// Printable excerpt of a field for messages. Wind files need not be UTF-8
// (loggers write Latin-1 station names in headers), so control and non-ASCII
// bytes are shown as \xNN: a message is always valid UTF-8, also when it ends
// up in a campaign database or a JSON file.
std::string shown(const std::string& s) { return quoteForMessage(s, 40); }

struct Line {
    std::size_t number;  // 1-based
    std::string text;
};

std::vector<Line> splitLines(const std::string& content) {
    std::vector<Line> lines;
    std::size_t start = 0, n = 1;
    while (start < content.size()) {
        std::size_t end = content.find('\n', start);
        if (end == std::string::npos) end = content.size();
        std::string t = content.substr(start, end - start);
        if (!t.empty() && t.back() == '\r') t.pop_back();
        lines.push_back({n, std::move(t)});
        start = end + 1;
        ++n;
    }
    return lines;
}

// Splits a CSV line; fields may be double-quoted ("" inside quotes is a quote).
// Unquoted fields are trimmed of blanks.
std::vector<std::string> splitFields(const std::string& file, const Line& line) {
    std::vector<std::string> fields;
    const std::string& s = line.text;
    std::size_t i = 0;
    while (true) {
        while (i < s.size() && (s[i] == ' ' || s[i] == '\t')) ++i;
        std::string f;
        if (i < s.size() && s[i] == '"') {
            ++i;
            bool closed = false;
            while (i < s.size()) {
                if (s[i] == '"') {
                    if (i + 1 < s.size() && s[i + 1] == '"') {
                        f += '"';
                        i += 2;
                        continue;
                    }
                    closed = true;
                    ++i;
                    break;
                }
                f += s[i++];
            }
            if (!closed)
                throw InputError(file, lineWhere(line.number),
                                 "unterminated quoted field (truncated line?) in field " +
                                     std::to_string(fields.size() + 1));
            while (i < s.size() && (s[i] == ' ' || s[i] == '\t')) ++i;
            if (i < s.size() && s[i] != ',')
                throw InputError(file, lineWhere(line.number),
                                 "text after the closing quote of field " + std::to_string(fields.size() + 1));
        } else {
            std::size_t end = s.find(',', i);
            if (end == std::string::npos) end = s.size();
            f = trim(s.substr(i, end - i));
            i = end;
        }
        fields.push_back(std::move(f));
        if (i >= s.size()) break;
        ++i;  // the comma
        if (i == s.size()) {
            fields.emplace_back();
            break;
        }
    }
    return fields;
}

bool isBlank(const std::string& s) { return trim(s).empty(); }
bool isComment(const std::string& s) {
    std::string t = trim(s);
    return !t.empty() && t[0] == '#';
}

enum class NumberKind { Finite, Missing, Bad };

// Locale-independent number parse of a whole field. NAN/INF (any case, signed)
// are Missing; empty or trailing text are Bad.
NumberKind parseNumber(const std::string& text, double& value) {
    std::string t = lower(text);
    if (t == "nan" || t == "inf" || t == "-inf" || t == "+inf" || t == "-nan" || t == "infinity" ||
        t == "-infinity" || t == "+infinity") {
        value = std::numeric_limits<double>::quiet_NaN();
        return NumberKind::Missing;
    }
    const char* b = text.data();
    const char* e = text.data() + text.size();
    if (b != e && *b == '+') ++b;
    if (b == e) return NumberKind::Bad;
    auto r = std::from_chars(b, e, value);
    if (r.ec != std::errc() || r.ptr != e) return NumberKind::Bad;
    if (!std::isfinite(value)) return NumberKind::Bad;
    return NumberKind::Finite;
}

struct Layout {
    int time = -1, u = -1, v = -1, w = -1, speed = -1, direction = -1, diag = -1;
    bool polar = false;
    std::size_t columns = 0;
};

// Find a column: exact name first, else a unique case-insensitive match.
int findColumn(const std::vector<std::string>& names, const std::string& want) {
    for (std::size_t i = 0; i < names.size(); ++i)
        if (names[i] == want) return static_cast<int>(i);
    int found = -1;
    for (std::size_t i = 0; i < names.size(); ++i)
        if (lower(names[i]) == lower(want)) {
            if (found >= 0) return -2;  // ambiguous
            found = static_cast<int>(i);
        }
    return found;
}

std::string listColumns(const std::vector<std::string>& names) {
    std::string s;
    for (std::size_t i = 0; i < names.size(); ++i) s += (i ? ", " : "") + quoteForMessage(names[i], 40);
    return s;
}

Layout resolveLayout(const std::string& file, std::size_t headerLine, const std::vector<std::string>& names,
                     FileFormat fmt, const ColumnMap& user) {
    ColumnMap defaults;
    if (fmt == FileFormat::Toa5)
        defaults = {{"time", "TIMESTAMP"}, {"u", "Ux"}, {"v", "Uy"}, {"w", "Uz"},
                    {"speed", "WS"},       {"direction", "WD"}, {"diag", "diag_csat"}};
    else
        defaults = {{"time", "time"},   {"u", "u"},       {"v", "v"},      {"w", "w"},
                    {"speed", "speed"}, {"direction", "direction"}, {"diag", "diag"}};
    auto nameOf = [&](const std::string& role) {
        auto it = user.find(role);
        return it != user.end() ? it->second : defaults.at(role);
    };
    auto isUser = [&](const std::string& role) { return user.count(role) > 0; };
    auto locate = [&](const std::string& role, bool required) {
        const std::string name = nameOf(role);
        if (name.empty()) return -1;
        int c = findColumn(names, name);
        if (c == -2)
            throw InputError(file, lineWhere(headerLine),
                             "column name '" + name + "' (for " + role + ") matches several columns");
        if (c < 0 && required) {
            std::string how = isUser(role) ? "given with --columns " + role + "=" + name
                                           : "the default for " + role + "; map another column with --columns " +
                                                 role + "=NAME";
            throw InputError(file, lineWhere(headerLine),
                             "unknown column '" + name + "' (" + how + "); the columns are: " + listColumns(names));
        }
        return c;
    };
    Layout L;
    L.columns = names.size();
    L.time = locate("time", true);
    const bool userPolar = isUser("speed") || isUser("direction");
    const bool userCart = isUser("u") || isUser("v") || isUser("w");
    if (userPolar && userCart)
        throw InputError("", "--columns", "give either u,v,w or speed,direction columns, not both");
    if (userPolar) {
        L.polar = true;
    } else if (!userCart) {
        // Components if the default u column exists, else speed/direction if both exist.
        const bool hasU = findColumn(names, nameOf("u")) >= 0;
        const bool hasPolar = findColumn(names, nameOf("speed")) >= 0 && findColumn(names, nameOf("direction")) >= 0;
        L.polar = !hasU && hasPolar;
    }
    if (L.polar) {
        L.speed = locate("speed", true);
        L.direction = locate("direction", true);
        L.w = locate("w", isUser("w"));  // optional: 0 if absent
    } else {
        L.u = locate("u", true);
        L.v = locate("v", true);
        L.w = locate("w", true);
    }
    L.diag = locate("diag", isUser("diag"));
    std::vector<int> used = {L.time, L.u, L.v, L.w, L.speed, L.direction, L.diag};
    for (std::size_t i = 0; i < used.size(); ++i)
        for (std::size_t j = i + 1; j < used.size(); ++j)
            if (used[i] >= 0 && used[i] == used[j])
                throw InputError(file, lineWhere(headerLine),
                                 "column " + shown(names[used[i]]) + " is mapped to two roles");
    return L;
}

void checkUnits(const std::string& file, std::size_t line, const std::vector<std::string>& names,
                const std::vector<std::string>& units, const Layout& L) {
    auto check = [&](int c, const std::vector<std::string>& ok, const char* expected) {
        if (c < 0) return;
        const std::string u = lower(trim(units[c]));
        for (const auto& o : ok)
            if (u == o) return;
        throw InputError(file, lineWhere(line),
                         "column " + shown(names[c]) + " has units " + shown(units[c]) + ", expected " + expected +
                             " (boresight does not convert units; fix the file's units line if they are wrong)");
    };
    const std::vector<std::string> speedUnits = {"m/s", "m s-1", "m/sec", "meters/second", "m s^-1"};
    for (int c : {L.u, L.v, L.w, L.speed}) check(c, speedUnits, "m/s");
    check(L.direction, {"deg", "degrees", "degree", "deg from n", "degrees from north"}, "deg");
}

struct FileData {
    std::string path;
    FileFormat format = FileFormat::Csv;
    TimeKind kind = TimeKind::Seconds;
    std::vector<WindRecord> records;
    std::vector<std::size_t> lines;  // source line of each record
    std::vector<std::string> timeText;
};

void parseRecords(const std::string& file, const std::vector<Line>& lines, std::size_t firstData,
                  const Layout& L, FileFormat fmt, const QualityOptions& q, FileData& out) {
    bool kindKnown = fmt == FileFormat::Toa5;
    if (fmt == FileFormat::Toa5) out.kind = TimeKind::Timestamp;
    for (std::size_t li = firstData; li < lines.size(); ++li) {
        const Line& line = lines[li];
        if (isBlank(line.text)) continue;
        if (fmt == FileFormat::Csv && isComment(line.text)) continue;
        std::vector<std::string> f = splitFields(file, line);
        if (f.size() != L.columns)
            throw InputError(file, lineWhere(line.number),
                             "has " + std::to_string(f.size()) + " fields, expected " + std::to_string(L.columns) +
                                 " as in the header" + (f.size() < L.columns ? " (truncated line?)" : ""));
        WindRecord r;
        // Time.
        const std::string& ts = f[L.time];
        std::string why;
        auto stamp = parseTimestamp(ts, &why);
        if (!kindKnown) {
            double sec;
            if (stamp) {
                out.kind = TimeKind::Timestamp;
            } else if (parseNumber(ts, sec) == NumberKind::Finite) {
                out.kind = TimeKind::Seconds;
            } else {
                throw InputError(file, lineWhere(line.number),
                                 "time " + shown(ts) + " is neither a number of seconds nor a timestamp "
                                 "YYYY-MM-DD HH:MM:SS[.fff]");
            }
            kindKnown = true;
        }
        if (out.kind == TimeKind::Timestamp) {
            if (!stamp)
                throw InputError(file, lineWhere(line.number), "time " + shown(ts) + ": " + why);
            r.timeMicros = *stamp;
        } else {
            double sec = 0;
            if (parseNumber(ts, sec) != NumberKind::Finite)
                throw InputError(file, lineWhere(line.number),
                                 "time " + shown(ts) + " is not a number of seconds (the first record's time was "
                                 "in seconds)");
            if (std::fabs(sec) > 1e12)
                throw InputError(file, lineWhere(line.number), "time " + shown(ts) + " s is out of range");
            r.timeMicros = std::llround(sec * 1e6);
        }
        if (!out.records.empty() && r.timeMicros <= out.records.back().timeMicros) {
            const bool same = r.timeMicros == out.records.back().timeMicros;
            throw InputError(file, lineWhere(line.number),
                             "time " + shown(ts) + (same ? " repeats" : " is before") + " the previous record's " +
                                 shown(out.timeText.back()) + " (line " + std::to_string(out.lines.back()) +
                                 "): time must increase");
        }
        // Values.
        auto value = [&](int c, const char* role, double& v) {
            NumberKind k = parseNumber(f[c], v);
            if (k == NumberKind::Bad)
                throw InputError(file, lineWhere(line.number),
                                 "column " + std::to_string(c + 1) + " (" + role + "): " + shown(f[c]) +
                                     " is not a number");
            return k == NumberKind::Finite;
        };
        bool finite = true;
        if (L.polar) {
            double s = 0, d = 0, w = 0;
            finite &= value(L.speed, "speed", s);
            finite &= value(L.direction, "direction", d);
            if (L.w >= 0) finite &= value(L.w, "w", w);
            if (finite) {
                if (s < 0 || s > q.maxAbsComponentMs || std::fabs(w) > q.maxAbsComponentMs) {
                    r.status = RecordStatus::OutOfRange;
                } else {
                    const double a = units::degToRad(d);
                    r.u = -s * std::sin(a);
                    r.v = -s * std::cos(a);
                    r.w = w;
                }
            }
        } else {
            finite &= value(L.u, "u", r.u);
            finite &= value(L.v, "v", r.v);
            finite &= value(L.w, "w", r.w);
            if (finite && (std::fabs(r.u) > q.maxAbsComponentMs || std::fabs(r.v) > q.maxAbsComponentMs ||
                           std::fabs(r.w) > q.maxAbsComponentMs))
                r.status = RecordStatus::OutOfRange;
        }
        if (!finite) r.status = RecordStatus::Nan;
        if (L.diag >= 0) {
            double d = 0;
            if (!value(L.diag, "diag", d) || d != 0) {
                if (r.status == RecordStatus::Ok || r.status == RecordStatus::Nan) r.status = RecordStatus::Diagnostic;
            }
        }
        if (r.status != RecordStatus::Ok) r.u = r.v = r.w = std::numeric_limits<double>::quiet_NaN();
        out.records.push_back(r);
        out.lines.push_back(line.number);
        out.timeText.push_back(ts);
    }
    if (out.records.empty()) throw InputError(file, "", "no data records after the header");
}

FileData readOne(const std::string& path, const ReadOptions& opt) {
    const std::string content = readFile(path);
    if (content.find('\0') != std::string::npos) {
        // Report the line of the first NUL byte: binary or corrupted file.
        std::size_t pos = content.find('\0');
        std::size_t line = 1 + std::count(content.begin(), content.begin() + pos, '\n');
        throw InputError(path, lineWhere(line), "contains a NUL byte: not a text file, or corrupted");
    }
    std::vector<Line> lines = splitLines(content);
    FileData fd;
    fd.path = path;
    FileFormat fmt = opt.format;
    if (fmt == FileFormat::Auto) {
        fmt = FileFormat::Csv;
        for (const auto& l : lines) {
            if (isBlank(l.text)) continue;
            std::vector<std::string> f = splitFields(path, l);
            if (!f.empty() && f[0] == "TOA5") fmt = FileFormat::Toa5;
            break;
        }
    }
    fd.format = fmt;
    if (fmt == FileFormat::Toa5) {
        if (lines.size() < 4)
            throw InputError(path, lineWhere(lines.size() + 1), "file ends inside the 4-line TOA5 header");
        std::vector<std::string> l1 = splitFields(path, lines[0]);
        if (l1.empty() || l1[0] != "TOA5")
            throw InputError(path, "line 1", "not a TOA5 file: the first field is " +
                                                 shown(l1.empty() ? "" : l1[0]) + ", expected \"TOA5\"");
        std::vector<std::string> names = splitFields(path, lines[1]);
        std::vector<std::string> unitsLine = splitFields(path, lines[2]);
        std::vector<std::string> proc = splitFields(path, lines[3]);
        if (unitsLine.size() != names.size())
            throw InputError(path, "line 3",
                             "units line has " + std::to_string(unitsLine.size()) + " fields, the column names (line "
                             "2) have " + std::to_string(names.size()));
        if (proc.size() != names.size())
            throw InputError(path, "line 4",
                             "processing line has " + std::to_string(proc.size()) +
                                 " fields, the column names (line 2) have " + std::to_string(names.size()));
        Layout L = resolveLayout(path, 2, names, fmt, opt.columns);
        checkUnits(path, 3, names, unitsLine, L);
        parseRecords(path, lines, 4, L, fmt, opt.quality, fd);
    } else {
        std::size_t h = 0;
        while (h < lines.size() && (isBlank(lines[h].text) || isComment(lines[h].text))) ++h;
        if (h == lines.size()) throw InputError(path, "", "empty file: no header line and no data");
        std::vector<std::string> names = splitFields(path, lines[h]);
        bool allNumbers = true;
        for (const auto& n : names) {
            double x;
            if (parseNumber(n, x) == NumberKind::Bad && !parseTimestamp(n)) allNumbers = false;
        }
        if (allNumbers)
            throw InputError(path, lineWhere(lines[h].number),
                             "no header line: the first line must name the columns (time,u,v,w or "
                             "time,speed,direction)");
        for (const auto& n : names)
            if (n.empty())
                throw InputError(path, lineWhere(lines[h].number), "empty column name in the header");
        Layout L = resolveLayout(path, lines[h].number, names, fmt, opt.columns);
        parseRecords(path, lines, h + 1, L, fmt, opt.quality, fd);
    }
    return fd;
}

// Median of a copy.
template <typename T>
T medianOf(std::vector<T> x) {
    const std::size_t m = x.size() / 2;
    std::nth_element(x.begin(), x.begin() + m, x.end());
    T hi = x[m];
    if (x.size() % 2 == 1) return hi;
    T lo = *std::max_element(x.begin(), x.begin() + m);
    return lo + (hi - lo) / 2;
}

}  // namespace

FileFormat parseFileFormat(const std::string& text, const std::string& where) {
    const std::string t = lower(text);
    if (t == "auto") return FileFormat::Auto;
    if (t == "toa5") return FileFormat::Toa5;
    if (t == "csv") return FileFormat::Csv;
    throw InputError("", where, "unknown format " + shown(text) + " (use auto, toa5 or csv)");
}

ColumnMap parseColumnMap(const std::string& spec, const std::string& where) {
    ColumnMap m;
    if (trim(spec).empty()) return m;
    std::stringstream ss(spec);
    std::string item;
    while (std::getline(ss, item, ',')) {
        item = trim(item);
        const std::size_t eq = item.find('=');
        if (eq == std::string::npos)
            throw InputError("", where, "expected ROLE=COLUMN, got " + shown(item));
        const std::string role = lower(trim(item.substr(0, eq)));
        const std::string name = trim(item.substr(eq + 1));
        bool known = false;
        for (const char* r : kRoles) known |= role == r;
        if (!known)
            throw InputError("", where,
                             "unknown role " + shown(role) + " (roles: time, u, v, w, speed, direction, diag)");
        if (m.count(role)) throw InputError("", where, "role " + role + " given twice");
        if (name.empty() && role != "diag")
            throw InputError("", where, "empty column name for " + role + " (only diag= may be empty, to disable it)");
        m[role] = name;
    }
    return m;
}

FileFormat detectFileFormat(const std::string& path) {
    const std::string content = readFile(path);
    for (const auto& l : splitLines(content)) {
        if (isBlank(l.text)) continue;
        std::vector<std::string> f = splitFields(path, l);
        return !f.empty() && f[0] == "TOA5" ? FileFormat::Toa5 : FileFormat::Csv;
    }
    return FileFormat::Csv;
}

std::vector<bool> findSpikes(const std::vector<double>& x, std::size_t windowSamples, const SpikeOptions& opt) {
    std::vector<bool> flag(x.size(), false);
    std::vector<std::size_t> idx;  // valid entries
    for (std::size_t i = 0; i < x.size(); ++i)
        if (std::isfinite(x[i])) idx.push_back(i);
    std::size_t W = std::max<std::size_t>(windowSamples, 5);
    if (W % 2 == 0) ++W;
    const std::size_t n = idx.size();
    if (n < W) W = n % 2 == 1 ? n : n - 1;
    if (W < 5) return flag;  // too few values for a robust statistic
    const std::size_t h = W / 2;
    std::vector<double> buf(W), dev(W);
    std::vector<bool> strong(n, false), weak(n, false);
    for (std::size_t j = 0; j < n; ++j) {
        std::size_t lo = j >= h ? j - h : 0;
        if (lo + W > n) lo = n - W;
        for (std::size_t k = 0; k < W; ++k) buf[k] = x[idx[lo + k]];
        std::nth_element(buf.begin(), buf.begin() + h, buf.end());
        const double med = buf[h];
        for (std::size_t k = 0; k < W; ++k) dev[k] = std::fabs(x[idx[lo + k]] - med);
        std::nth_element(dev.begin(), dev.begin() + h, dev.end());
        const double mad = dev[h];
        const double thr = std::max(opt.k * 1.4826 * mad, opt.floorMs);
        const double d = std::fabs(x[idx[j]] - med);
        strong[j] = d > thr;
        weak[j] = d > 0.5 * thr;
    }
    // An excursion is a run of consecutive values beyond half the threshold.
    // It is a spike if it reaches the threshold and is at most maxRun long;
    // longer excursions are left alone (possibly physical, e.g. a gust).
    for (std::size_t j = 0; j < n;) {
        if (!weak[j]) {
            ++j;
            continue;
        }
        std::size_t e = j;
        bool reaches = false;
        while (e < n && weak[e]) reaches |= strong[e++];
        if (reaches && e - j <= opt.maxRun)
            for (std::size_t k = j; k < e; ++k) flag[idx[k]] = true;
        j = e;
    }
    return flag;
}

WindSeries assembleSeries(const std::vector<WindRecord>& rec, TimeKind kind, const QualityOptions& q,
                          const std::string& origin) {
    if (!(q.maxGapS >= 0) || !std::isfinite(q.maxGapS))
        throw InputError("", "--max-gap-s", "must be a non-negative number of seconds");
    if (rec.size() < 2)
        throw InputError(origin, "", "need at least 2 data records to find the sampling rate");
    std::vector<std::int64_t> dts(rec.size() - 1);
    for (std::size_t i = 0; i + 1 < rec.size(); ++i) {
        dts[i] = rec[i + 1].timeMicros - rec[i].timeMicros;
        if (dts[i] <= 0)
            throw InputError(origin, "record " + std::to_string(i + 2), "time must increase");
    }
    const std::int64_t dt = medianOf(dts);
    if (dt <= 0) throw InputError(origin, "", "median record interval is zero");
    const std::int64_t t0 = rec.front().timeMicros;
    const std::int64_t span = rec.back().timeMicros - t0;
    const double nGrid = std::floor((double(span) + 0.5 * double(dt)) / double(dt)) + 1;
    if (nGrid > double(kMaxGridSamples)) {
        std::ostringstream os;
        os << "the records span " << double(span) / 1e6 << " s at " << 1e6 / double(dt)
           << " Hz, which would need " << nGrid << " samples (limit " << kMaxGridSamples
           << "): files far apart in time, or wrong timestamps?";
        throw InputError(origin, "", os.str());
    }
    const std::size_t N = static_cast<std::size_t>(nGrid);

    WindSeries s;
    s.timeKind = kind;
    s.startMicros = t0;
    s.rateHz = 1e6 / double(dt);
    s.quality.records = rec.size();

    // Record validity and spikes.
    std::vector<bool> valid(rec.size());
    for (std::size_t i = 0; i < rec.size(); ++i) {
        valid[i] = rec[i].status == RecordStatus::Ok;
        if (rec[i].status == RecordStatus::Nan) ++s.quality.nanRecords;
        if (rec[i].status == RecordStatus::Diagnostic) ++s.quality.diagnosticRecords;
        if (rec[i].status == RecordStatus::OutOfRange) ++s.quality.outOfRangeRecords;
    }
    std::vector<bool> spike(rec.size(), false);
    if (q.spikes.enabled) {
        if (!(q.spikes.k > 0) || !(q.spikes.windowS > 0) || !(q.spikes.floorMs >= 0))
            throw InputError("", "spike options", "k, window and floor must be positive");
        const std::size_t W = static_cast<std::size_t>(std::llround(std::min(q.spikes.windowS * s.rateHz, 4001.0)));
        std::vector<double> x(rec.size());
        for (int c = 0; c < 3; ++c) {
            for (std::size_t i = 0; i < rec.size(); ++i)
                x[i] = valid[i] ? (c == 0 ? rec[i].u : c == 1 ? rec[i].v : rec[i].w)
                                : std::numeric_limits<double>::quiet_NaN();
            std::vector<bool> f = findSpikes(x, W, q.spikes);
            for (std::size_t i = 0; i < rec.size(); ++i) spike[i] = spike[i] || f[i];
        }
        for (std::size_t i = 0; i < rec.size(); ++i)
            if (spike[i]) {
                ++s.quality.spikes;
                if (q.spikes.replace) {
                    ++s.quality.spikesReplaced;
                    valid[i] = false;
                }
            }
    }

    // Place records on the grid.
    const double nan = std::numeric_limits<double>::quiet_NaN();
    s.t.resize(N);
    s.u.assign(N, nan);
    s.v.assign(N, nan);
    s.w.assign(N, nan);
    s.flags.assign(N, SampleFlag::Missing);
    for (std::size_t k = 0; k < N; ++k) s.t[k] = double(k) / s.rateHz;
    std::vector<std::int64_t> slotRecord(N, -1);   // record on the slot (valid or not)
    std::vector<std::int64_t> slotOffset(N, 0);    // |offset| of that record
    const double tol = q.gridTolerance * double(dt);
    for (std::size_t i = 0; i < rec.size(); ++i) {
        const std::int64_t rel = rec[i].timeMicros - t0;
        const std::int64_t k = (rel + dt / 2) / dt;
        const std::int64_t off = std::llabs(rel - k * dt);
        if (k < 0 || k >= static_cast<std::int64_t>(N) || double(off) > tol) {
            ++s.quality.offGridRecords;
            continue;
        }
        if (slotRecord[k] >= 0 && slotOffset[k] <= off) {
            ++s.quality.offGridRecords;
            continue;
        }
        if (slotRecord[k] >= 0) ++s.quality.offGridRecords;  // the one displaced
        slotRecord[k] = static_cast<std::int64_t>(i);
        slotOffset[k] = off;
    }
    std::vector<std::size_t> validIdx;
    for (std::size_t i = 0; i < rec.size(); ++i)
        if (valid[i]) validIdx.push_back(i);

    std::size_t vb = 0;  // first valid record with time >= slot time
    std::int64_t lastGapA = -2;
    const std::int64_t maxGapUs = std::llround(q.maxGapS * 1e6);
    for (std::size_t k = 0; k < N; ++k) {
        const std::int64_t r = slotRecord[k];
        if (r >= 0 && valid[r]) {
            s.u[k] = rec[r].u;
            s.v[k] = rec[r].v;
            s.w[k] = rec[r].w;
            s.flags[k] = spike[r] ? SampleFlag::SpikeKept : SampleFlag::Original;
            continue;
        }
        const std::int64_t tk = t0 + static_cast<std::int64_t>(k) * dt;
        while (vb < validIdx.size() && rec[validIdx[vb]].timeMicros < tk) ++vb;
        const bool hasB = vb < validIdx.size();
        const bool hasA = vb > 0 || (hasB && rec[validIdx[vb]].timeMicros == tk);
        // a: last valid record at or before tk; b: first at or after tk.
        std::size_t ia = 0, ib = 0;
        if (hasB) ib = validIdx[vb];
        if (hasB && rec[ib].timeMicros == tk) {
            ia = ib;
        } else if (vb > 0) {
            ia = validIdx[vb - 1];
        }
        const bool spikeSlot = r >= 0 && spike[r];
        if (hasA && hasB) {
            const std::int64_t sep = rec[ib].timeMicros - rec[ia].timeMicros;
            const std::int64_t gap = sep - dt;
            if (sep > dt + dt / 2 && static_cast<std::int64_t>(ia) != lastGapA) {
                lastGapA = static_cast<std::int64_t>(ia);
                if (gap <= maxGapUs)
                    ++s.quality.shortGaps;
                else
                    ++s.quality.longGaps;
                s.quality.longestGapS = std::max(s.quality.longestGapS, double(gap) / 1e6);
            }
            if (gap <= maxGapUs) {
                const double f = sep > 0 ? double(tk - rec[ia].timeMicros) / double(sep) : 0.0;
                s.u[k] = rec[ia].u + f * (rec[ib].u - rec[ia].u);
                s.v[k] = rec[ia].v + f * (rec[ib].v - rec[ia].v);
                s.w[k] = rec[ia].w + f * (rec[ib].w - rec[ia].w);
                s.flags[k] = spikeSlot ? SampleFlag::SpikeReplaced : SampleFlag::Interpolated;
                ++s.quality.interpolated;
                continue;
            }
        } else {
            // Leading or trailing absent data (or no valid record at all).
            const std::int64_t key = hasB ? -3 - static_cast<std::int64_t>(ib) : -1;
            if (key != lastGapA) {
                lastGapA = key;
                ++s.quality.longGaps;
            }
            const double extent = hasB ? double(rec[ib].timeMicros - tk) / 1e6
                                       : double(rec.back().timeMicros - tk) / 1e6 + 1.0 / s.rateHz;
            s.quality.longestGapS = std::max(s.quality.longestGapS, extent);
        }
        ++s.quality.missing;
    }
    return s;
}

WindSeries readWindFiles(const std::vector<std::string>& paths, const ReadOptions& opt) {
    if (paths.empty()) throw InputError("", "", "no wind files given");
    std::vector<FileData> files;
    for (const auto& p : paths) files.push_back(readOne(p, opt));
    for (std::size_t i = 1; i < files.size(); ++i) {
        const FileData& a = files[i - 1];
        const FileData& b = files[i];
        if (a.kind != b.kind)
            throw InputError(b.path, "",
                             std::string("time is given as ") +
                                 (b.kind == TimeKind::Timestamp ? "timestamps" : "seconds") + " but in " + a.path +
                                 " as " + (a.kind == TimeKind::Timestamp ? "timestamps" : "seconds") +
                                 ": files cannot be joined");
        if (b.records.front().timeMicros <= a.records.back().timeMicros)
            throw InputError(b.path, lineWhere(b.lines.front()),
                             "starts at " + shown(b.timeText.front()) + ", not after the end of the previous file " +
                                 a.path + " (" + shown(a.timeText.back()) + ", line " +
                                 std::to_string(a.lines.back()) +
                                 "): files overlap or are out of order (give them in time order, each once)");
    }
    std::vector<WindRecord> all;
    for (const auto& f : files) all.insert(all.end(), f.records.begin(), f.records.end());
    std::string origin = files.size() == 1 ? files[0].path : files[0].path + " (and following files)";
    WindSeries s = assembleSeries(all, files[0].kind, opt.quality, origin);
    // Normalised form of the first time (same instant as written).
    s.startTime = formatSeriesTime(s, 0.0);
    for (const auto& f : files) s.sourceFiles.push_back(f.path);
    return s;
}

}  // namespace boresight::wind
