// The pieces of `eulerlab check` that the CLI tests reach only partly: XML escaping of
// arbitrary bytes, figure lookup in study and compare summaries.
#include <gtest/gtest.h>

#include "studies/junit.h"
#include "studies/summary_file.h"

namespace eulerlab {
namespace {

TEST(XmlEscaped, MarkupAndWhitespaceBecomeReferences) {
    EXPECT_EQ(xml_escaped("a<b>&\"c\"'d'"), "a&lt;b&gt;&amp;&quot;c&quot;&apos;d&apos;");
    EXPECT_EQ(xml_escaped("1\t2\n3\r"), "1&#9;2&#10;3&#13;");
}

TEST(XmlEscaped, WhatXmlCannotHoldBecomesReplacementCharacter) {
    const std::string fffd = "\xEF\xBF\xBD";
    EXPECT_EQ(xml_escaped(std::string("a\0b", 3)), "a" + fffd + "b");
    EXPECT_EQ(xml_escaped("\x01\x1f"), fffd + fffd);
    EXPECT_EQ(xml_escaped("\xff"), fffd);                 // never a UTF-8 byte
    EXPECT_EQ(xml_escaped("\xc3"), fffd);                 // truncated sequence
    EXPECT_EQ(xml_escaped("\xc0\xaf"), fffd + fffd);      // overlong '/'
    EXPECT_EQ(xml_escaped("\xed\xa0\x80"), fffd + fffd + fffd);   // surrogate U+D800
    EXPECT_EQ(xml_escaped("\xef\xbf\xbe"), fffd + fffd + fffd);   // U+FFFE
    EXPECT_EQ(xml_escaped("\xf4\x90\x80\x80"), fffd + fffd + fffd + fffd);   // above U+10FFFF
}

TEST(XmlEscaped, WellFormedUtf8IsKept) {
    EXPECT_EQ(xml_escaped("m/s² é € 𝄞"), "m/s² é € 𝄞");
}

TEST(FindFigure, StudySummaryLooksInFigures) {
    const auto j = nlohmann::json::parse(R"({"figures": {"order": 2.0}, "order": 5.0})");
    ASSERT_NE(find_figure(j, "order"), nullptr);
    EXPECT_EQ(find_figure(j, "order")->get<double>(), 2.0);
    EXPECT_EQ(find_figure(j, "study"), nullptr);
}

TEST(FindFigure, CompareSummaryLooksAtTopLevelAndIntoNestedObjects) {
    const auto j = nlohmann::json::parse(
        R"({"max_position_error": null, "raw_errors": {"max_position_error": 1e-9}, "a.b": 3})");
    ASSERT_NE(find_figure(j, "max_position_error"), nullptr);
    EXPECT_TRUE(find_figure(j, "max_position_error")->is_null());
    EXPECT_EQ(find_figure(j, "raw_errors.max_position_error")->get<double>(), 1e-9);
    EXPECT_EQ(find_figure(j, "a.b")->get<double>(), 3.0);   // a member's own name first
    EXPECT_EQ(find_figure(j, "raw_errors.nope"), nullptr);
    EXPECT_EQ(find_figure(j, "max_position_error.x"), nullptr);   // null is not an object
}

}  // namespace
}  // namespace eulerlab
