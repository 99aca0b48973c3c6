// The common readers of hostile text: the one decimal parser, the bounded
// regular-file reader, UTF-8 checks and the YAML expansion bound
// (docs/reliability.md).
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cmath>
#include <functional>
#include <string>

#include "src/common/error.hpp"
#include "src/common/input_file.hpp"
#include "src/common/number.hpp"
#include "src/common/yaml_json.hpp"
#include "src/common/yaml_util.hpp"
#include "support/test_util.hpp"

namespace boresight {
namespace {

std::string messageOf(const std::function<void()>& f) {
    try {
        f();
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

TEST(DecimalNumbers, SyntaxIsPlainDecimalOnly) {
    for (const char* ok : {"0", "-1", "+2.5", ".5", "5.", "1e3", "1E-3", "-0.0e+0", "007"})
        EXPECT_TRUE(isDecimalNumber(ok)) << ok;
    for (const char* bad : {"", " 1", "1 ", "+", "-", ".", "e3", "1e", "1e+", "0x10", "inf", "nan", "-inf", "1,5",
                            "1.2.3", "1e3e4", "--1", ".e1", "1_000"})
        EXPECT_FALSE(isDecimalNumber(bad)) << bad;
}

TEST(DecimalNumbers, ValuesAndRanges) {
    double v = -7;
    EXPECT_EQ(parseDecimal("1e400", v), NumberText::OutOfRange);
    EXPECT_EQ(v, -7);  // untouched
    EXPECT_EQ(parseDecimal("4e-324", v), NumberText::Finite);
    EXPECT_GT(v, 0);  // the smallest subnormal is a number (plausibility is checked elsewhere)
    EXPECT_EQ(parseDecimal("1e-400", v), NumberText::Finite);
    EXPECT_EQ(v, 0);
    EXPECT_EQ(parseDecimal("0.1", v), NumberText::Finite);
    EXPECT_EQ(v, 0.1);
    // 30 000 digits: linear work, no recursion (std::regex crashed on this).
    const std::string digits(30000, '1');
    EXPECT_TRUE(isDecimalNumber(digits));
    EXPECT_EQ(parseDecimal(digits, v), NumberText::OutOfRange);
    EXPECT_EQ(parseDecimal("0." + digits, v), NumberText::Finite);
    EXPECT_NEAR(v, 1.0 / 9.0, 1e-15);
}

TEST(DecimalNumbers, CanonicalJsonKeepsHugeNumbersAsText) {
    const YAML::Node n = YAML::Load("[20, 20.0, 1e400, '5', abc]");
    const nlohmann::json j = canonicalJson(n);
    EXPECT_EQ(j[0], 20);
    EXPECT_EQ(j[1], 20);
    EXPECT_TRUE(j[2].is_string());
    EXPECT_TRUE(j[3].is_string());
    EXPECT_TRUE(j[4].is_string());
}

TEST(InputFiles, OnlyRegularFilesOfBoundedSize) {
    testing::TempDir dir;
    EXPECT_NE(messageOf([&] { readInputFile(dir.path()); }).find("is a folder, not a file"), std::string::npos);
    EXPECT_NE(messageOf([&] { readInputFile(dir / "none"); }).find("no such file"), std::string::npos);
    EXPECT_NE(messageOf([] { readInputFile("/dev/zero"); }).find("a character device"), std::string::npos);
    const auto fifo = dir / "fifo";
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    EXPECT_NE(messageOf([&] { readInputFile(fifo); }).find("a FIFO"), std::string::npos);  // and it did not block
    const auto f = dir.write("ten", "0123456789");
    EXPECT_EQ(readInputFile(f, 10), "0123456789");
    EXPECT_NE(messageOf([&] { readInputFile(f, 9); }).find("larger than the limit of 9 bytes"), std::string::npos);
    EXPECT_NE(messageOf([] { readInputFile("/tmp/" + std::string(5000, 'x')); }).find("too long"), std::string::npos);
    EXPECT_EQ(describeByteSize(kMaxInputFileBytes), "256 MiB");
}

TEST(InputFiles, Utf8) {
    EXPECT_NO_THROW(checkUtf8("plain, caf\xc3\xa9, \xe2\x82\xac, \xf0\x9f\x98\x80", "t"));
    for (const std::string& bad : {std::string("\xff"), std::string("caf\xe9"), std::string("\xc0\xaf"),  // overlong
                                   std::string("\xed\xa0\x80"),                                         // surrogate
                                   std::string("\xf4\x90\x80\x80"), std::string("\xe2\x82")})          // > U+10FFFF, cut
        EXPECT_NE(messageOf([&] { checkUtf8("a\nb\n" + bad, "t.yaml"); }).find("t.yaml: line 3: invalid UTF-8"),
                  std::string::npos);
    EXPECT_EQ(quoteForMessage(std::string(100, 'a'), 5), "'aaaaa'... (100 characters)");
    EXPECT_EQ(quoteForMessage("a\x01"), "'a\\x01'");
}

TEST(YamlLimits, AliasBombIsRefusedBeforeConversion) {
    std::string text = "a0: &a0 [x, x, x, x, x, x, x, x, x, x]\n";
    for (int i = 1; i <= 9; ++i) {
        text += "a" + std::to_string(i) + ": &a" + std::to_string(i) + " [";
        for (int k = 0; k < 10; ++k) text += (k ? ", *a" : "*a") + std::to_string(i - 1);
        text += "]\n";
    }
    const std::string msg = messageOf([&] { YamlNode::loadString(text, "bomb.yaml"); });
    EXPECT_NE(msg.find("bomb.yaml"), std::string::npos) << msg;
    EXPECT_NE(msg.find("expands to more than"), std::string::npos) << msg;
    // A modest use of aliases is fine.
    EXPECT_NO_THROW(YamlNode::loadString("a: &x [1, 2]\nb: *x\n", "ok.yaml"));
}

TEST(YamlLimits, DeepNestingAndBadKeysAreInputErrors) {
    const std::string deep = std::string(100000, '[') + std::string(100000, ']');
    EXPECT_NE(messageOf([&] { YamlNode::loadString(deep, "deep.yaml"); }).find("deep.yaml"), std::string::npos);
    const YamlNode n = YamlNode::loadString("? {a: 1}\n: 2\n", "key.yaml");
    EXPECT_NE(messageOf([&] { n.keys(); }).find("a key must be text"), std::string::npos);
    EXPECT_NE(messageOf([&] { n.rejectUnknownKeys({"a"}); }).find("a key must be text"), std::string::npos);
    const YamlNode m = YamlNode::loadString("x: 1e400\ny: 12345678901234567890\nz: 0x10\n", "num.yaml");
    EXPECT_NE(messageOf([&] { m.getDouble("x"); }).find("too large for a double"), std::string::npos);
    EXPECT_NE(messageOf([&] { m.getInt("y"); }).find("at most 18 digits"), std::string::npos);
    EXPECT_NE(messageOf([&] { m.getDouble("z"); }).find("expected a number, got '0x10'"), std::string::npos);
}

}  // namespace
}  // namespace boresight
