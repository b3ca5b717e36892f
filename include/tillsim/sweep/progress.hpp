#pragma once
/// The progress line of a sweep on a terminal's stderr.

#include <chrono>
#include <cstdint>
#include <string>

namespace tillsim::sweep {

/// A one-line bar on stderr when it is a terminal: as wide as the terminal (TIOCGWINSZ on
/// stderr, else COLUMNS, else 80) less one column, so it never wraps, and redrawn at most five
/// times a second however fast the rows come (the last state always).
class Progress {
 public:
  /// `total` rows, of which `first` were done before (a resumed run); off unless `on` and
  /// stderr is a terminal.
  Progress(std::uint64_t total, std::uint64_t first, bool on);
  void update(std::uint64_t done);
  /// Ends the line.
  void finish();
  /// The terminal's width in columns, as described above.
  [[nodiscard]] static int columns();
  /// The text of one redraw, at most `width` - 1 columns, ASCII only; padded with spaces to that.
  [[nodiscard]] static std::string line(std::uint64_t done, std::uint64_t total, double rate_per_s, double left_s, int width);

 private:
  using Clock = std::chrono::steady_clock;
  std::uint64_t total_, first_;
  bool on_;
  int width_ = 80;
  Clock::time_point start_, last_{};
};

}  // namespace tillsim::sweep
