#include "src/campaign/table.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "src/common/format.hpp"

namespace boresight::campaign {
namespace {

std::string csvField(const std::string& s) {
    if (s.find_first_of(",\"\n") == std::string::npos) return s;
    std::string out = "\"";
    for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
    return out + "\"";
}

std::string latexEscape(const std::string& s) {
    std::string out;
    for (char c : s) {
        switch (c) {
            case '_': out += "\\_"; break;
            case '%': out += "\\%"; break;
            case '&': out += "\\&"; break;
            case '#': out += "\\#"; break;
            case '$': out += "\\$"; break;
            case '{': out += "\\{"; break;
            case '}': out += "\\}"; break;
            case '~': out += "\\textasciitilde{}"; break;
            case '^': out += "\\textasciicircum{}"; break;
            case '\\': out += "\\textbackslash{}"; break;
            default: out += c;
        }
    }
    return out;
}

std::string mdEscape(const std::string& s) {
    std::string out;
    for (char c : s) out += c == '|' ? std::string("\\|") : std::string(1, c);
    return out;
}

bool numericColumn(const Table& t, std::size_t c) {
    bool any = false;
    for (const auto& r : t.rows) {
        if (c >= r.size()) continue;
        if (r[c].value) any = true;
        else if (r[c].text != "n/a" && r[c].text != "-" && !r[c].text.empty()) return false;
    }
    return any;
}

}  // namespace

Cell numberCell(double v, int digits) {
    Cell c;
    if (!std::isfinite(v)) {
        c.text = std::isinf(v) ? (v > 0 ? "inf" : "-inf") : "n/a";
        return c;
    }
    c.text = formatFixed(v, digits);
    c.value = v;
    return c;
}

Cell textCell(const std::string& s) { return Cell{s, std::nullopt}; }

std::string toMarkdown(const Table& t) {
    std::ostringstream md;
    md << "|";
    for (const auto& h : t.header) md << " " << mdEscape(h) << " |";
    md << "\n|";
    for (std::size_t c = 0; c < t.header.size(); ++c) md << (numericColumn(t, c) ? "---:|" : "---|");
    md << "\n";
    for (const auto& r : t.rows) {
        md << "|";
        for (std::size_t c = 0; c < t.header.size(); ++c) md << " " << (c < r.size() ? mdEscape(r[c].text) : "") << " |";
        md << "\n";
    }
    return md.str();
}

std::string toCsv(const Table& t) {
    std::ostringstream csv;
    for (std::size_t c = 0; c < t.header.size(); ++c) csv << (c ? "," : "") << csvField(t.header[c]);
    csv << "\n";
    for (const auto& r : t.rows) {
        for (std::size_t c = 0; c < t.header.size(); ++c) {
            if (c) csv << ",";
            if (c >= r.size()) continue;
            if (r[c].value) {
                csv << formatGeneral(*r[c].value, 10);
            } else {
                csv << csvField(r[c].text);
            }
        }
        csv << "\n";
    }
    return csv.str();
}

std::string toLatex(const Table& t) {
    std::ostringstream tex;
    tex << "% " << t.title << " (boresight campaign report; needs \\usepackage{booktabs})\n";
    tex << "\\begin{table}[htbp]\n\\centering\n";
    if (!t.caption.empty() || !t.title.empty())
        tex << "\\caption{" << latexEscape(t.title) << (t.caption.empty() ? "" : ". " + latexEscape(t.caption)) << "}\n";
    tex << "\\label{tab:" << t.id << "}\n\\begin{tabular}{";
    for (std::size_t c = 0; c < t.header.size(); ++c) tex << (numericColumn(t, c) ? "r" : "l");
    tex << "}\n\\toprule\n";
    for (std::size_t c = 0; c < t.header.size(); ++c) tex << (c ? " & " : "") << latexEscape(t.header[c]);
    tex << " \\\\\n\\midrule\n";
    for (const auto& r : t.rows) {
        for (std::size_t c = 0; c < t.header.size(); ++c) tex << (c ? " & " : "") << (c < r.size() ? latexEscape(r[c].text) : "");
        tex << " \\\\\n";
    }
    tex << "\\bottomrule\n\\end{tabular}\n\\end{table}\n";
    return tex.str();
}

}  // namespace boresight::campaign
