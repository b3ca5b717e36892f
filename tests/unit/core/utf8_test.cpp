#include "tillsim/core/utf8.hpp"

#include <string>

#include <gtest/gtest.h>

namespace tillsim::core {
namespace {

// Expected offsets are counted by hand from the bytes written out in each case.

TEST(Utf8, WellFormedTextOfEveryLengthIsValid) {
  EXPECT_EQ(first_invalid_utf8(""), std::nullopt);
  EXPECT_EQ(first_invalid_utf8("plot A, 5 cm"), std::nullopt);
  // é (C3 A9), 耕 (E8 80 95), U+10FFFF (F4 8F BF BF), the BOM (EF BB BF), U+0000 and U+007F.
  EXPECT_EQ(first_invalid_utf8("caf\xC3\xA9 \xE8\x80\x95 \xF4\x8F\xBF\xBF \xEF\xBB\xBF"), std::nullopt);
  EXPECT_EQ(first_invalid_utf8(std::string("a\0b\x7F", 4)), std::nullopt);
  // The edges of each range: U+0080 (C2 80), U+07FF (DF BF), U+0800 (E0 A0 80), U+D7FF (ED 9F BF),
  // U+E000 (EE 80 80), U+10000 (F0 90 80 80).
  EXPECT_EQ(first_invalid_utf8("\xC2\x80\xDF\xBF\xE0\xA0\x80\xED\x9F\xBF\xEE\x80\x80\xF0\x90\x80\x80"), std::nullopt);
}

TEST(Utf8, ALatin1ByteIsFoundAtItsOffset) {
  // "café" saved as Latin-1: c a f E9, the E9 at offset 3 and nothing after it.
  EXPECT_EQ(first_invalid_utf8("caf\xE9"), 3u);
  // E9 followed by ASCII is a three-byte lead without its continuations.
  EXPECT_EQ(first_invalid_utf8("caf\xE9 au lait"), 3u);
  // The first bad byte is reported, not a later one: valid é at 1, bad FF at 3, bad E9 at 5.
  EXPECT_EQ(first_invalid_utf8("a\xC3\xA9\xFF" "b\xE9"), 3u);
}

TEST(Utf8, OverlongFormsAreRejected) {
  EXPECT_EQ(first_invalid_utf8("\xC0\x80"), 0u);          // U+0000 in two bytes
  EXPECT_EQ(first_invalid_utf8("x\xC1\xBF"), 1u);         // U+007F in two bytes
  EXPECT_EQ(first_invalid_utf8("\xE0\x9F\xBF"), 0u);      // U+07FF in three bytes
  EXPECT_EQ(first_invalid_utf8("\xF0\x8F\xBF\xBF"), 0u);  // U+FFFF in four bytes
}

TEST(Utf8, SurrogatesAndCodePointsAboveTheLastAreRejected) {
  EXPECT_EQ(first_invalid_utf8("\xED\xA0\x80"), 0u);      // U+D800
  EXPECT_EQ(first_invalid_utf8("ab\xED\xBF\xBF"), 2u);    // U+DFFF
  EXPECT_EQ(first_invalid_utf8("\xF4\x90\x80\x80"), 0u);  // U+110000
  EXPECT_EQ(first_invalid_utf8("\xF5\x80\x80\x80"), 0u);  // F5..FF never start a sequence
  EXPECT_EQ(first_invalid_utf8("\xFE"), 0u);
}

TEST(Utf8, StrayAndMissingContinuationsAreRejected) {
  EXPECT_EQ(first_invalid_utf8("\x80"), 0u);                // a continuation without a lead
  EXPECT_EQ(first_invalid_utf8("\xC3\xA9\xA9"), 2u);        // é, then a stray continuation at 2
  EXPECT_EQ(first_invalid_utf8("\xE8\x80"), 0u);            // 耕 cut short by the end
  EXPECT_EQ(first_invalid_utf8("\xE8\x80" "a"), 0u);        // ... or by an ASCII byte
  EXPECT_EQ(first_invalid_utf8("\xF0\x90\x80"), 0u);        // four-byte lead, three bytes
  EXPECT_EQ(first_invalid_utf8("ok \xC3"), 3u);             // a lead as the last byte
}

// Control characters: C0 (U+0000-U+001F, tab and line feed included), DEL (U+007F) and C1
// (U+0080-U+009F, two bytes C2 80 ... C2 9F); offsets and code points counted by hand.
TEST(Utf8, ControlCharactersAreFoundWithTheirCodePoint) {
  EXPECT_EQ(first_control_character(""), std::nullopt);
  EXPECT_EQ(first_control_character("plot A, 5 cm"), std::nullopt);
  // é (C3 A9), U+00A0 (C2 A0, the first after C1), 耕 (E8 80 95): printable.
  EXPECT_EQ(first_control_character("caf\xC3\xA9\xC2\xA0\xE8\x80\x95"), std::nullopt);
  const auto at = [](std::string_view t) {
    const auto c = first_control_character(t);
    return c ? std::pair{c->offset, c->code_point} : std::pair{std::size_t{999}, char32_t{0}};
  };
  EXPECT_EQ(at(std::string("a\0b", 3)), (std::pair{std::size_t{1}, char32_t{0x00}}));
  EXPECT_EQ(at("ab\x01"), (std::pair{std::size_t{2}, char32_t{0x01}}));
  EXPECT_EQ(at("\t"), (std::pair{std::size_t{0}, char32_t{0x09}}));
  EXPECT_EQ(at("x\x1b[31m"), (std::pair{std::size_t{1}, char32_t{0x1B}}));
  EXPECT_EQ(at("\x1f"), (std::pair{std::size_t{0}, char32_t{0x1F}}));
  EXPECT_EQ(at("a\x7f"), (std::pair{std::size_t{1}, char32_t{0x7F}}));
  // é is two bytes, so the C1 after it is at offset 2: the first (C2 80) and the last (C2 9F).
  EXPECT_EQ(at("\xC3\xA9\xC2\x80"), (std::pair{std::size_t{2}, char32_t{0x80}}));
  EXPECT_EQ(at("\xC2\x9F"), (std::pair{std::size_t{0}, char32_t{0x9F}}));
  // The first of several.
  EXPECT_EQ(at("a\x7f\x01"), (std::pair{std::size_t{1}, char32_t{0x7F}}));
  EXPECT_EQ(code_point_name(0x1B), "U+001B");
  EXPECT_EQ(code_point_name(0x9F), "U+009F");
}

}  // namespace
}  // namespace tillsim::core
