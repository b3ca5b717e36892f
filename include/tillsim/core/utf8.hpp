#pragma once
/// Checking that text is UTF-8 before it reaches an output (a JSON writer refuses anything else).

#include <cstddef>
#include <optional>
#include <string_view>

namespace tillsim::core {

/// The byte offset of the first byte of `text` that does not begin a well-formed UTF-8 sequence
/// (Unicode Table 3-7), or nullopt when all of `text` is UTF-8. Overlong forms (C0 80), surrogates
/// (ED A0 80) and code points above U+10FFFF (F4 90 80 80) are not well formed; a sequence cut
/// short by the end of the text or by a byte that is not a continuation is blamed on its first byte.
[[nodiscard]] std::optional<std::size_t> first_invalid_utf8(std::string_view text);

}  // namespace tillsim::core
