#include "io/output_text.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

namespace rtplan::host {
namespace {

const std::string kBad = "\xEF\xBF\xBD";

TEST(OutputText, ValidUtf8IsKept) {
  const std::string text = "plain, \xC3\xA4, \xE2\x82\xAC, \xF0\x9F\x9A\x97 and U+10FFFF \xF4\x8F\xBF\xBF";
  EXPECT_EQ(valid_utf8(text), text);
  EXPECT_EQ(valid_utf8(""), "");
}

TEST(OutputText, EveryInvalidByteBecomesOneReplacement) {
  EXPECT_EQ(valid_utf8("a\xFF" "b"), "a" + kBad + "b");
  EXPECT_EQ(valid_utf8("\xC3"), kBad);                          // truncated at the end
  EXPECT_EQ(valid_utf8("\xC3("), kBad + "(");                   // a continuation missing
  EXPECT_EQ(valid_utf8("\xC0\xAF"), kBad + kBad);               // overlong '/'
  EXPECT_EQ(valid_utf8("\xE0\x80\xAF"), kBad + kBad + kBad);    // overlong three-byte form
  EXPECT_EQ(valid_utf8("\xED\xA0\x80"), kBad + kBad + kBad);    // a UTF-16 surrogate
  EXPECT_EQ(valid_utf8("\xF4\x90\x80\x80"), kBad + kBad + kBad + kBad);  // above U+10FFFF
  EXPECT_EQ(valid_utf8("\x80"), kBad);                          // a lone continuation
}

TEST(OutputText, SeededRandomBytesAlwaysGiveTextAJsonWriterAccepts) {
  std::uint32_t state = 12345u;
  for (int n = 0; n < 2000; ++n) {
    std::string bytes;
    for (int k = 0; k < 24; ++k) {
      state = state * 1664525u + 1013904223u;
      bytes += static_cast<char>(state >> 24);
    }
    const std::string text = valid_utf8(bytes);
    EXPECT_NO_THROW((void)nlohmann::json(text).dump()) << n;
    EXPECT_EQ(valid_utf8(text), text) << n;  // idempotent
  }
}

TEST(OutputText, XmlEscapeAndScriptSafeJson) {
  EXPECT_EQ(xml_escape("a<b>&\"c'\xFF"), "a&lt;b&gt;&amp;&quot;c&apos;" + kBad);
  EXPECT_EQ(script_safe_json(R"({"n":"</script><script>x</script>"})"), R"({"n":"<\/script><script>x<\/script>"})");
  EXPECT_EQ(nlohmann::json::parse(script_safe_json(R"({"n":"</b>"})"))["n"], "</b>");
}

}  // namespace
}  // namespace rtplan::host
