#pragma once
/// Reading numbers from text (scenario values, command-line options, data files).

#include <charconv>
#include <optional>
#include <string_view>
#include <system_error>

namespace tillsim::core {

/// The whole of `text` as a number ("3", "-0.6", "+1.5", "1e3"); empty for anything else,
/// including trailing characters. Floating-point results may be inf or nan ("inf", "nan"):
/// callers that need finite values check std::isfinite.
template <class T>
[[nodiscard]] std::optional<T> parse_number(std::string_view text) {
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  if (text.empty() || text.front() == '+') return std::nullopt;
  T v{};
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc{} || end != text.data() + text.size()) return std::nullopt;
  return v;
}

}  // namespace tillsim::core
