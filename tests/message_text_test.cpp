#include "common/base/message_text.h"

#include <gtest/gtest.h>

namespace fastrt {
namespace {

TEST(MessageText, PlainTextAndUtf8PassThrough) {
    EXPECT_EQ(printable("sphere"), "sphere");
    EXPECT_EQ(printable("caf\xC3\xA9 \xE2\x82\xAC \xF0\x9F\x98\x80"),
              "caf\xC3\xA9 \xE2\x82\xAC \xF0\x9F\x98\x80");
    EXPECT_EQ(quote_text("red"), "\"red\"");
}

TEST(MessageText, ControlBytesAreEscaped) {
    EXPECT_EQ(printable("a\nb\r\nc\td"), "a\\nb\\r\\nc\\td");
    EXPECT_EQ(printable("\x1B]0;title\x07"), "\\x1B]0;title\\x07");
    EXPECT_EQ(printable(std::string_view("a\0b", 3)), "a\\x00b");
    EXPECT_EQ(printable("\x7F"), "\\x7F");
    // C1 controls in UTF-8 (U+009B is CSI) and the raw byte 0x9B are both escaped.
    EXPECT_EQ(printable("\xC2\x9B"
                        "31m"),
              "\\xC2\\x9B31m");
    EXPECT_EQ(printable("\x9B"
                        "31m"),
              "\\x9B31m");
}

TEST(MessageText, IllFormedUtf8IsEscapedByteByByte) {
    EXPECT_EQ(printable("\xC3("), "\\xC3(");                  // lead byte without continuation
    EXPECT_EQ(printable("\xE0\x80\x80"), "\\xE0\\x80\\x80");  // overlong
    EXPECT_EQ(printable("\xED\xA0\x80"), "\\xED\\xA0\\x80");  // surrogate
    EXPECT_EQ(printable("\xF4\x90\x80\x80"), "\\xF4\\x90\\x80\\x80");  // beyond U+10FFFF
    EXPECT_EQ(printable("\xE2\x82"), "\\xE2\\x82");                    // cut short
}

TEST(MessageText, QuotedEscapesQuotesAndBackslashes) {
    EXPECT_EQ(quote_text("a\"b\\c"), "\"a\\\"b\\\\c\"");
    EXPECT_EQ(printable("a\"b\\c"), "a\"b\\c");
}

TEST(MessageText, LongTokensAreCut) {
    const std::string long_name(32000, 'x');
    const std::string q = quote_text(long_name);
    EXPECT_EQ(q, "\"" + std::string(kMaxQuotedChars, 'x') + "...\"");
    EXPECT_EQ(printable("abcdef", 3), "abc...");
    EXPECT_EQ(printable("abc", 3), "abc");
    EXPECT_EQ(printable(long_name, 0).size(), long_name.size());
}

TEST(MessageText, OneLineKeepsEverythingButControls) {
    const std::string message = "scene.json: objects[0].type: unknown object type \"a\nb\"";
    EXPECT_EQ(one_line(message), "scene.json: objects[0].type: unknown object type \"a\\nb\"");
    EXPECT_EQ(one_line(std::string(500, 'y')).size(), 500u);
}

}  // namespace
}  // namespace fastrt
