#include "tillsim/sweep/progress.hpp"

#include <sys/ioctl.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>

#include <fmt/format.h>

#include "tillsim/core/parse.hpp"

namespace tillsim::sweep {

namespace {
constexpr auto kRedraw = std::chrono::milliseconds(200);
constexpr int kMinBar = 10;
}  // namespace

Progress::Progress(std::uint64_t total, std::uint64_t first, bool on)
    : total_(total), first_(first), on_(on && ::isatty(STDERR_FILENO)), start_(Clock::now()) {
  if (on_) width_ = columns();
}

int Progress::columns() {
  winsize ws{};
  if (::ioctl(STDERR_FILENO, TIOCGWINSZ, &ws) == 0 && ws.ws_col > 0) return ws.ws_col;
  if (const char* c = std::getenv("COLUMNS"))
    if (const auto n = core::parse_number<int>(c); n && *n > 0 && *n <= 10000) return *n;
  return 80;
}

std::string Progress::line(std::uint64_t done, std::uint64_t total, double rate_per_s, double left_s, int width) {
  const std::size_t room = static_cast<std::size_t>(std::max(width - 1, 1));
  std::string text = fmt::format(" {}/{} points  {:.0f}/s  {:.0f} s left", done, total, rate_per_s, left_s);
  const int bar = static_cast<int>(room) - static_cast<int>(text.size()) - 2;
  if (bar >= kMinBar) {
    const int filled = total ? static_cast<int>(bar * static_cast<double>(done) / static_cast<double>(total)) : bar;
    text = fmt::format("[{:<{}}]", std::string(static_cast<std::size_t>(filled), '#'), bar) + text;
  }
  text.resize(room, ' ');  // cut to the width, or padded to wipe a longer line drawn before
  return text;
}

void Progress::update(std::uint64_t done) {
  if (!on_) return;
  const auto now = Clock::now();
  if (done < total_ && now - last_ < kRedraw) return;
  last_ = now;
  const double s = std::chrono::duration<double>(now - start_).count();
  const double rate = s > 0 ? static_cast<double>(done - first_) / s : 0.0;
  const double left = rate > 0 ? static_cast<double>(total_ - done) / rate : 0.0;
  fmt::print(stderr, "\r{}", line(done, total_, rate, left, width_));
}

void Progress::finish() {
  if (on_) fmt::print(stderr, "\n");
}

}  // namespace tillsim::sweep
