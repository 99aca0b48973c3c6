// Model files at the limits (docs/reliability.md): a 10^4-link chain parses,
// validates and builds (no recursion proportional to the model), the limits
// of depth, counts and plausible magnitudes are refused with file and line,
// and a bad value set by an override names the override and its origin.
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "src/common/error.hpp"
#include "src/model/builder.hpp"
#include "src/model/parser.hpp"
#include "src/model/xml_util.hpp"
#include "support/test_util.hpp"

namespace boresight::model {
namespace {

constexpr int kChainLinks = 10000;

std::string chain(int n) {
    std::string s = "<robot name=\"chain\">\n<link name=\"l0\"/>\n";
    for (int i = 1; i <= n; ++i) {
        s += "<link name=\"l" + std::to_string(i) +
             "\"><inertial><mass value=\"1\"/><inertia ixx=\"0.1\" iyy=\"0.1\" izz=\"0.1\" ixy=\"0\" ixz=\"0\" "
             "iyz=\"0\"/></inertial></link>\n";
        s += "<joint name=\"j" + std::to_string(i) + "\" type=\"continuous\"><parent link=\"l" + std::to_string(i - 1) +
             "\"/><child link=\"l" + std::to_string(i) + "\"/><origin xyz=\"0 0 0.1\"/><axis xyz=\"1 0 0\"/></joint>\n";
    }
    return s + "</robot>\n";
}

std::string errorOf(const std::string& xml, const ParseOptions& opt = {}) {
    try {
        loadModelSpecFromString(xml, "m.urdf", ".", opt);
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

TEST(HostileModels, LongChainParsesAndBuildsWithoutRecursion) {
    const ModelSpec spec = loadModelSpecFromString(chain(kChainLinks), "chain.urdf", ".");
    ASSERT_EQ(spec.links.size(), std::size_t(kChainLinks + 1));
    const auto sys = buildSystem(spec);
    EXPECT_EQ(sys->defaultState().getNU(), kChainLinks);
    // The reference pose of the tip: the sum of the joint origins.
    EXPECT_NEAR(sys->referencePoses.at("l" + std::to_string(kChainLinks)).p()[2], 0.1 * kChainLinks, 1e-9 * kChainLinks);
}

TEST(HostileModels, DepthAndRootShape) {
    std::string nested = "<robot name=\"d\">\n<link name=\"a\">";
    for (int i = 0; i < 100; ++i) nested += "<x>";
    for (int i = 0; i < 100; ++i) nested += "</x>";
    nested += "</link></robot>";
    EXPECT_NE(errorOf(nested).find("m.urdf: line 2: elements nested more than 64 levels"), std::string::npos)
        << errorOf(nested);
    const std::string one = "<robot name=\"r\"><link name=\"a\"/></robot>";
    EXPECT_NE(errorOf(one + "\n<robot name=\"s\"/>").find("line 2: a second root element"), std::string::npos);
    EXPECT_NE(errorOf(one + "\n\nx").find("line 3: text after the root element"), std::string::npos);
    EXPECT_NE(errorOf("junk" + one).find("text before the root element"), std::string::npos);
    EXPECT_EQ(errorOf("<?xml version=\"1.0\"?>\n<!-- c -->\n" + one + "\n<!-- after -->\n"), "");
    EXPECT_EQ(errorOf("\xEF\xBB\xBF" + one), "");  // a UTF-8 byte-order mark is not text before the root
}

TEST(HostileModels, SingletonsAndMagnitudes) {
    const std::string link = "<link name=\"a\"><inertial><mass value=\"1\"/><mass value=\"2\"/><inertia ixx=\"1\" "
                             "iyy=\"1\" izz=\"1\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial></link>";
    EXPECT_NE(errorOf("<robot name=\"r\">" + link + "</robot>").find("a second <mass>"), std::string::npos);
    const std::string box = "<link name=\"a\"><visual><geometry><box size=\"1 1 1\"/><sphere radius=\"1\"/></geometry>"
                            "</visual></link>";
    EXPECT_NE(errorOf("<robot name=\"r\">" + box + "</robot>").find("a second shape in <geometry>"), std::string::npos);
    const std::string far = "<link name=\"a\"><visual><origin xyz=\"0 2e4 0\"/><geometry><box size=\"1 1 1\"/>"
                            "</geometry></visual></link>";
    const std::string msg = errorOf("<robot name=\"r\">" + far + "</robot>");
    EXPECT_NE(msg.find("20000 m is outside the plausible range [-10000, 10000]"), std::string::npos) << msg;
}

TEST(HostileModels, OverrideErrorsNameTheOverride) {
    const std::string xml = "<robot name=\"r\"><link name=\"base\"/><link name=\"a\"><inertial><mass value=\"1\"/>"
                            "<inertia ixx=\"1\" iyy=\"1\" izz=\"1\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial></link>"
                            "<joint name=\"j\" type=\"continuous\"><parent link=\"base\"/><child link=\"a\"/>"
                            "<axis xyz=\"0 0 1\"/></joint></robot>";
    ParseOptions opt;
    opt.overrides.push_back(parseOverride("link[a]/inertial/mass@value=1e308", "case.yaml: overrides[3]"));
    const std::string msg = errorOf(xml, opt);
    EXPECT_EQ(msg.rfind("case.yaml: overrides[3]: override 'link[a]/inertial/mass@value=1e308'", 0), 0u) << msg;
    EXPECT_NE(msg.find("m.urdf"), std::string::npos) << msg;
    opt.overrides = {parseOverride("link[a]/inertial/mass@value=abc", "--set")};
    EXPECT_NE(errorOf(xml, opt).find("'abc' is not a finite number"), std::string::npos) << errorOf(xml, opt);
}

/// Sets an environment variable for one scope (the tests of one executable
/// run in one process, one after the other).
class ScopedEnv {
public:
    ScopedEnv(const char* name, const std::string& value) : name_(name) { ::setenv(name, value.c_str(), 1); }
    ~ScopedEnv() { ::unsetenv(name_); }

private:
    const char* name_;
};

TEST(HostileModels, MeshesOutsideTheModelTreeOnlyFromTheListedFolders) {
    const testing::TempDir dir;
    std::filesystem::create_directories(dir / "model");
    std::filesystem::create_directories(dir / "shared/parts");
    std::filesystem::create_directories(dir / "other");
    dir.write("shared/parts/box.stl", "solid box\nendsolid box\n");
    dir.write("other/box.stl", "solid box\nendsolid box\n");
    auto model = [&](const std::string& uri) {
        return "<robot name=\"m\"><link name=\"a\"><visual><geometry><mesh filename=\"" + uri +
               "\"/></geometry></visual></link></robot>";
    };
    auto error = [&](const std::string& uri) {
        try {
            loadModelSpecFromString(model(uri), "m.urdf", (dir / "model").string());
        } catch (const InputError& e) {
            return std::string(e.what());
        }
        return std::string();
    };
    const std::string shared = (dir / "shared/parts/box.stl").string();
    EXPECT_NE(error(shared).find("outside the model's folder"), std::string::npos) << error(shared);
    {
        const ScopedEnv env(kExtraModelFoldersVariable, "::" + (dir / "shared").string() + ":");
        EXPECT_EQ(error(shared), "");
        EXPECT_EQ(error("package://parts/box.stl"), "");  // looked up in the listed folders too
        const std::string other = (dir / "other/box.stl").string();
        const std::string e = error(other);
        EXPECT_NE(e.find("outside the model's folder"), std::string::npos) << e;
        EXPECT_NE(e.find(std::string("the folders of ") + kExtraModelFoldersVariable), std::string::npos) << e;
        // ".." cannot climb out of a listed folder.
        EXPECT_NE(error((dir / "shared/../other/box.stl").string()).find("outside"), std::string::npos);
    }
    {
        const ScopedEnv env(kExtraModelFoldersVariable, (dir / "missing").string());
        const std::string e = error(shared);
        EXPECT_NE(e.find(kExtraModelFoldersVariable), std::string::npos) << e;
        EXPECT_NE(e.find("not a folder"), std::string::npos) << e;
    }
}

}  // namespace
}  // namespace boresight::model
