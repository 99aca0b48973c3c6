// Layering of the modules: every `#include "..."` of the library sources
// (src/, controllers/, wind/, viz/) must stay within its module, go down the
// module order written in DEVELOPERS.md ("Module order"), or go sideways to a
// module of the same tier without closing a cycle between modules. The checker
// is a function of a file list, so that it is tested on synthetic trees with
// known violations as well as run on the real one.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "support/test_util.hpp"

namespace boresight {
namespace {

namespace fs = std::filesystem;

/// Tiers of modules, lowest first.
using ModuleOrder = std::vector<std::vector<std::string>>;

struct SourceFile {
    std::string path;  ///< relative to the source root, '/' separated ("src/scan/preview.cpp")
    std::string text;
};

/// The module of a path relative to the source root: src/<m>/... -> m;
/// controllers/, wind/, viz/ -> that folder; the generated
/// boresight/version.hpp (from src/common/version.hpp.in) -> common; else "".
std::string moduleOf(const std::string& path) {
    const auto slash = path.find('/');
    if (slash == std::string::npos) return "";
    const std::string top = path.substr(0, slash);
    if (top == "src") {
        const auto next = path.find('/', slash + 1);
        return next == std::string::npos ? "" : path.substr(slash + 1, next - slash - 1);
    }
    if (top == "controllers" || top == "wind" || top == "viz") return top;
    if (path == "boresight/version.hpp") return "common";
    return "";
}

/// The order from the text of DEVELOPERS.md: the first indented line after
/// the line "Module order" of the form "a < b, c < d" (tiers separated by
/// '<', modules of one tier by ','). Empty if there is none.
ModuleOrder parseModuleOrder(const std::string& developersMd) {
    std::istringstream in(developersMd);
    bool seenHeading = false;
    for (std::string line; std::getline(in, line);) {
        if (!seenHeading) {
            seenHeading = line.rfind("Module order", 0) == 0;
            continue;
        }
        if (line.rfind("    ", 0) != 0 || line.find('<') == std::string::npos) continue;
        ModuleOrder order;
        std::istringstream tiers(line);
        for (std::string tier; std::getline(tiers, tier, '<');) {
            order.emplace_back();
            std::istringstream mods(tier);
            for (std::string m; std::getline(mods, m, ',');) {
                m.erase(0, m.find_first_not_of(" \t"));
                m.erase(m.find_last_not_of(" \t") + 1);
                if (!m.empty()) order.back().push_back(m);
            }
        }
        return order;
    }
    return {};
}

struct Include {
    std::string file;    ///< including file
    int line = 0;        ///< 1-based
    std::string target;  ///< as written between the quotes
};

/// The `#include "..."` lines of a file (not <...>, not in // or /* */ comments).
std::vector<Include> findIncludes(const SourceFile& f) {
    std::vector<Include> out;
    std::istringstream in(f.text);
    bool inComment = false;
    int n = 0;
    for (std::string line; std::getline(in, line);) {
        ++n;
        // Drop /* ... */ comments (also across lines) and // comments.
        std::string code;
        for (std::size_t i = 0; i < line.size(); ++i) {
            if (inComment) {
                if (line.compare(i, 2, "*/") == 0) inComment = false, ++i;
            } else if (line.compare(i, 2, "/*") == 0) {
                inComment = true, ++i;
            } else if (line.compare(i, 2, "//") == 0) {
                break;
            } else {
                code += line[i];
            }
        }
        const auto hash = code.find_first_not_of(" \t");
        if (hash == std::string::npos || code[hash] != '#') continue;
        const auto word = code.find_first_not_of(" \t", hash + 1);
        if (word == std::string::npos || code.compare(word, 7, "include") != 0) continue;
        const auto open = code.find_first_not_of(" \t", word + 7);
        if (open == std::string::npos || code[open] != '"') continue;
        const auto close = code.find('"', open + 1);
        if (close == std::string::npos) continue;
        out.push_back({f.path, n, code.substr(open + 1, close - open - 1)});
    }
    return out;
}

/// Violations of `order` by the includes of `files`, one message per
/// offending include line ("file:line: ..." naming both modules), plus one
/// per file whose module is not in the order. Empty if the layering holds.
std::vector<std::string> checkLayering(const std::vector<SourceFile>& files, const ModuleOrder& order) {
    std::map<std::string, int> tierOf;
    for (std::size_t t = 0; t < order.size(); ++t)
        for (const auto& m : order[t]) tierOf[m] = static_cast<int>(t);
    std::vector<std::string> problems;
    auto where = [](const Include& inc) { return inc.file + ":" + std::to_string(inc.line) + ": "; };

    // Module-level edges, with the include lines that make them.
    std::map<std::pair<std::string, std::string>, std::vector<Include>> edges;
    for (const auto& f : files) {
        const std::string from = moduleOf(f.path);
        if (!tierOf.count(from)) {
            problems.push_back(f.path + ": module '" + from +
                               "' is not in the module order of DEVELOPERS.md (add it to its tier)");
            continue;
        }
        for (const Include& inc : findIncludes(f)) {
            std::string to = moduleOf(inc.target);
            if (to.empty()) {  // relative to the including file's folder
                const std::string dir = fs::path(f.path).parent_path().generic_string();
                to = moduleOf(fs::path(dir + "/" + inc.target).lexically_normal().generic_string());
            }
            if (!tierOf.count(to)) {
                problems.push_back(where(inc) + "includes \"" + inc.target + "\" of module '" + to +
                                   "', which is not in the module order of DEVELOPERS.md");
                continue;
            }
            if (to == from) continue;
            if (tierOf[to] > tierOf[from])
                problems.push_back(where(inc) + "module '" + from + "' includes \"" + inc.target + "\" of module '" +
                                   to + "', which is above it in the module order (DEVELOPERS.md)");
            edges[{from, to}].push_back(inc);
        }
    }

    // Cycles between modules: an edge a -> b closes one if b reaches a.
    std::map<std::string, std::set<std::string>> reach;
    for (const auto& e : edges) reach[e.first.first].insert(e.first.second);
    for (bool grew = true; grew;) {
        grew = false;
        for (auto& [m, r] : reach) {
            std::set<std::string> add;
            for (const auto& n : r)
                if (reach.count(n))
                    for (const auto& k : reach[n])
                        if (!r.count(k)) add.insert(k);
            if (!add.empty()) {
                r.insert(add.begin(), add.end());
                grew = true;
            }
        }
    }
    for (const auto& [ab, incs] : edges) {
        const auto& [a, b] = ab;
        if (!reach.count(b) || !reach[b].count(a)) continue;
        for (const Include& inc : incs)
            problems.push_back(where(inc) + "module '" + a + "' includes \"" + inc.target + "\" of module '" + b +
                               "', which closes a cycle between modules '" + a + "' and '" + b + "' ('" + b +
                               "' depends on '" + a + "')");
    }
    return problems;
}

/// Every .cpp and .hpp of the library folders of the source tree.
std::vector<SourceFile> librarySources(const fs::path& root) {
    std::vector<SourceFile> files;
    for (const char* top : {"src", "controllers", "wind", "viz"}) {
        for (const auto& e : fs::recursive_directory_iterator(root / top)) {
            const std::string ext = e.path().extension().string();
            if (!e.is_regular_file() || (ext != ".cpp" && ext != ".hpp")) continue;
            files.push_back({fs::relative(e.path(), root).generic_string(), testing::readText(e.path())});
        }
    }
    std::sort(files.begin(), files.end(), [](const auto& a, const auto& b) { return a.path < b.path; });
    return files;
}

std::string joined(const std::vector<std::string>& v) {
    std::string s;
    for (const auto& x : v) s += x + "\n";
    return s;
}

bool anyContains(const std::vector<std::string>& v, std::initializer_list<const char*> parts) {
    return std::any_of(v.begin(), v.end(), [&](const std::string& s) {
        return std::all_of(parts.begin(), parts.end(), [&](const char* p) { return s.find(p) != std::string::npos; });
    });
}

const ModuleOrder kTestOrder = {{"common"}, {"model", "scan", "lti"}, {"controllers"}, {"sim"}, {"viz"}};

TEST(Layering, ModuleOfAPath) {
    EXPECT_EQ(moduleOf("src/scan/preview.cpp"), "scan");
    EXPECT_EQ(moduleOf("src/lti/statespace.hpp"), "lti");
    EXPECT_EQ(moduleOf("viz/plot.hpp"), "viz");
    EXPECT_EQ(moduleOf("controllers/axis_controller.hpp"), "controllers");
    EXPECT_EQ(moduleOf("boresight/version.hpp"), "common");
    EXPECT_EQ(moduleOf("src/CMakeLists.txt"), "");
    EXPECT_EQ(moduleOf("plot.hpp"), "");
}

TEST(Layering, OrderIsReadFromDevelopersMd) {
    const ModuleOrder o = parseModuleOrder("# x\n\nModule order, lowest first:\n\n    a < b, c <d\n\n    e < f\n");
    ASSERT_EQ(o.size(), 3u);
    EXPECT_EQ(o[0], std::vector<std::string>{"a"});
    EXPECT_EQ(o[1], (std::vector<std::string>{"b", "c"}));
    EXPECT_EQ(o[2], std::vector<std::string>{"d"});
    EXPECT_TRUE(parseModuleOrder("    a < b\n").empty());  // no heading
}

TEST(Layering, IncludesAreParsedOutsideComments) {
    const SourceFile f{"src/sim/x.cpp", "#include \"src/sim/x.hpp\"\n"
                                        "#include <vector>\n"
                                        "// #include \"viz/plot.hpp\"\n"
                                        "/* #include \"viz/a.hpp\"\n"
                                        "   #include \"viz/b.hpp\" */ #  include \"src/model/spec.hpp\"  // note\n"
                                        "  #include \"scan.hpp\"\n"};
    const std::vector<Include> inc = findIncludes(f);
    ASSERT_EQ(inc.size(), 3u);
    EXPECT_EQ(inc[0].target, "src/sim/x.hpp");
    EXPECT_EQ(inc[0].line, 1);
    EXPECT_EQ(inc[1].target, "src/model/spec.hpp");
    EXPECT_EQ(inc[1].line, 5);
    EXPECT_EQ(inc[2].target, "scan.hpp");
    EXPECT_EQ(inc[2].line, 6);
}

TEST(Layering, DownwardAndAcyclicSidewaysIncludesPass) {
    const std::vector<SourceFile> files = {
        {"src/sim/run.cpp", "#include \"src/sim/run.hpp\"\n#include \"controllers/c.hpp\"\n#include \"src/common/e.hpp\"\n"},
        {"controllers/c.hpp", "#include \"src/lti/s.hpp\"\n"},
        {"src/scan/p.cpp", "#include \"src/model/spec.hpp\"\n#include \"p.hpp\"\n"},  // sideways, one way only
        {"viz/plot.cpp", "#include \"boresight/version.hpp\"\n#include \"src/sim/run.hpp\"\n"},
    };
    EXPECT_EQ(joined(checkLayering(files, kTestOrder)), "");
}

TEST(Layering, AnUpwardIncludeFailsNamingFileLineAndModules) {
    const std::vector<SourceFile> files = {
        {"src/scan/preview.cpp", "#include \"src/scan/preview.hpp\"\n\n#include \"viz/plot.hpp\"\n"},
        {"viz/plot.hpp", "#include \"src/common/e.hpp\"\n"},
    };
    const std::vector<std::string> p = checkLayering(files, kTestOrder);
    ASSERT_EQ(p.size(), 1u) << joined(p);
    EXPECT_TRUE(anyContains(p, {"src/scan/preview.cpp:3:", "'scan'", "'viz'", "above"})) << joined(p);
}

TEST(Layering, ACycleBetweenModulesOfOneTierFails) {
    // model and lti share a tier, so each include alone is allowed; together they close a cycle.
    const std::vector<SourceFile> files = {
        {"src/model/a.hpp", "#include \"src/common/e.hpp\"\n#include \"src/lti/s.hpp\"\n"},
        {"src/lti/s.cpp", "#include \"src/lti/s.hpp\"\n#include \"src/model/a.hpp\"\n"},
        {"src/scan/q.cpp", "#include \"src/model/a.hpp\"\n"},  // not part of the cycle
    };
    const std::vector<std::string> p = checkLayering(files, kTestOrder);
    EXPECT_EQ(p.size(), 2u) << joined(p);
    EXPECT_TRUE(anyContains(p, {"src/model/a.hpp:2:", "cycle", "'model'", "'lti'"})) << joined(p);
    EXPECT_TRUE(anyContains(p, {"src/lti/s.cpp:2:", "cycle", "'lti'", "'model'"})) << joined(p);
    // A longer cycle through a lower module is found as well (with its upward include).
    const std::vector<SourceFile> longer = {
        {"src/sim/a.cpp", "#include \"controllers/c.hpp\"\n"},
        {"controllers/c.hpp", "#include \"src/model/m.hpp\"\n"},
        {"src/model/m.cpp", "#include \"src/sim/a.hpp\"\n"},
    };
    const std::vector<std::string> q = checkLayering(longer, kTestOrder);
    EXPECT_TRUE(anyContains(q, {"src/model/m.cpp:1:", "above"})) << joined(q);
    EXPECT_TRUE(anyContains(q, {"src/sim/a.cpp:1:", "cycle", "'sim'", "'controllers'"})) << joined(q);
    EXPECT_TRUE(anyContains(q, {"controllers/c.hpp:1:", "cycle"})) << joined(q);
}

TEST(Layering, AModuleOutsideTheOrderFails) {
    const std::vector<SourceFile> files = {
        {"src/extra/x.cpp", "#include \"src/common/e.hpp\"\n"},
        {"src/sim/y.cpp", "#include \"src/other/z.hpp\"\n"},
    };
    const std::vector<std::string> p = checkLayering(files, kTestOrder);
    EXPECT_TRUE(anyContains(p, {"src/extra/x.cpp", "'extra'", "not in the module order"})) << joined(p);
    EXPECT_TRUE(anyContains(p, {"src/sim/y.cpp:1:", "'other'", "not in the module order"})) << joined(p);
}

TEST(Layering, TheSourceTreeFollowsTheOrderOfDevelopersMd) {
    const fs::path root = testing::sourcePath("");
    const ModuleOrder order = parseModuleOrder(testing::readText(root / "DEVELOPERS.md"));
    ASSERT_GE(order.size(), 5u) << "no 'Module order' line in DEVELOPERS.md";
    const std::vector<SourceFile> files = librarySources(root);
    // Not vacuous: the tree was found and every module of the order has sources.
    std::set<std::string> present;
    std::size_t includes = 0;
    for (const auto& f : files) {
        present.insert(moduleOf(f.path));
        includes += findIncludes(f).size();
    }
    EXPECT_GT(files.size(), 100u);
    EXPECT_GT(includes, 300u);
    for (const auto& tier : order)
        for (const auto& m : tier) EXPECT_TRUE(present.count(m)) << "module " << m << " of the order has no sources";
    const std::vector<std::string> problems = checkLayering(files, order);
    EXPECT_TRUE(problems.empty()) << joined(problems);
}

}  // namespace
}  // namespace boresight
