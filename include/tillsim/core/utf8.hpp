#pragma once
/// Checking that text is UTF-8 before it reaches an output (a JSON writer refuses anything else).

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace tillsim::core {

/// The byte offset of the first byte of `text` that does not begin a well-formed UTF-8 sequence
/// (Unicode Table 3-7), or nullopt when all of `text` is UTF-8. Overlong forms (C0 80), surrogates
/// (ED A0 80) and code points above U+10FFFF (F4 90 80 80) are not well formed; a sequence cut
/// short by the end of the text or by a byte that is not a continuation is blamed on its first byte.
[[nodiscard]] std::optional<std::size_t> first_invalid_utf8(std::string_view text);

/// A control character in text: where its first byte is, and what it is.
struct ControlCharacter {
  std::size_t offset = 0;
  char32_t code_point = 0;
};
/// The first control character of UTF-8 `text` (C0, U+0000-U+001F, tab and line feed included;
/// DEL, U+007F; C1, U+0080-U+009F), or nullopt when it holds none. A name or a path needs none, and
/// one reaches a terminal as an escape sequence and makes SVG and XML output ill-formed.
[[nodiscard]] std::optional<ControlCharacter> first_control_character(std::string_view text);

/// "U+001B": a code point as Unicode writes it, at least four hex digits.
[[nodiscard]] std::string code_point_name(char32_t code_point);

}  // namespace tillsim::core
