// What a message quotes of its input: a short, printable excerpt of any token.
#include <gtest/gtest.h>

#include "core/error.h"

namespace illum {
namespace {

TEST(Excerpt, AShortTokenIsQuotedWhole) {
    EXPECT_EQ(excerpt("materal"), "materal");
    EXPECT_EQ(excerpt(std::string(kQuotedToken, 'a')), std::string(kQuotedToken, 'a'));
}

TEST(Excerpt, ALongTokenIsCutAfterTheLimitWithAnEllipsis) {
    EXPECT_EQ(excerpt(std::string(kQuotedToken + 1, 'a')), std::string(kQuotedToken, 'a') + "...");
    EXPECT_EQ(excerpt(std::string(10 << 20, '9')), std::string(kQuotedToken, '9') + "...");
    EXPECT_EQ(excerpt("abcdef", 3), "abc...");
}

// Characters, not bytes: a UTF-8 character is never cut in two; a byte that is not UTF-8 (a
// continuation byte with no lead before it) counts as one.
TEST(Excerpt, CountsUtf8CharactersAndStrayBytesOneEach) {
    std::string accents;
    for (int i = 0; i < 70; ++i)
        accents += "\xC3\xA9"; // é
    EXPECT_EQ(excerpt(accents), accents.substr(0, 2 * kQuotedToken) + "...");
    const std::string stray(100, '\x80');
    EXPECT_EQ(excerpt(stray, 4), "\\x80\\x80\\x80\\x80...");
    EXPECT_EQ(excerpt("\xC3\xA9\x80\x80x", 2), "\xC3\xA9\\x80..."); // é, then a stray byte
}

// A byte that is not part of a well-formed UTF-8 character is written as \xHH, as a control
// character is, so that no input puts raw bytes on the user's terminal; UTF-8 stays.
TEST(Printable, EscapesWhatIsNotUtf8) {
    EXPECT_EQ(printable("caf\xC3\xA9 \xE2\x82\xAC \xF0\x9F\x98\x80"),
              "caf\xC3\xA9 \xE2\x82\xAC \xF0\x9F\x98\x80");
    EXPECT_EQ(printable("\xff\xfe:1"), "\\xff\\xfe:1");
    EXPECT_EQ(printable("caf\xE9"), "caf\\xe9");             // Latin-1
    EXPECT_EQ(printable("\xC3"), "\\xc3");                   // a lead byte cut off
    EXPECT_EQ(printable("\xC0\xAF"), "\\xc0\\xaf");          // an overlong '/'
    EXPECT_EQ(printable("\xED\xA0\x80"), "\\xed\\xa0\\x80"); // a surrogate
    EXPECT_EQ(printable("a\x1b"), "a\\x1b");
    EXPECT_EQ(printable("\xC2\x9B"), "\\xc2\\x9b"); // U+009B, a C1 control: CSI
}

TEST(Excerpt, ControlCharactersAreEscaped) {
    EXPECT_EQ(excerpt(std::string("a\nb\0c\x1b", 6)), "a\\nb\\x00c\\x1b");
}

} // namespace
} // namespace illum
