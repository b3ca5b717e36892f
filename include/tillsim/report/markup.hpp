#pragma once
/// Text put into SVG and HTML: the one escape every writer of the report module uses.

#include <string>
#include <string_view>

namespace tillsim::report {

/// Text for XML and HTML, as element text or a quoted attribute: & < > " escaped.
[[nodiscard]] std::string markup_escape(std::string_view text);

}  // namespace tillsim::report
