// The plain driver: every file of the corpus directories given, through the harness's
// LLVMFuzzerTestOneInput, in name order, with any compiler and no libFuzzer. A harness that throws,
// crashes, aborts or takes longer than the per-input limit fails the run, naming the file.
#include <malloc.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <new>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace {

#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define TILLSIM_REPLAY_ASAN 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__)
#define TILLSIM_REPLAY_ASAN 1
#endif

char g_current[4096] = "";

/// SIGALRM: the input has run past its limit. Only async-signal-safe calls.
extern "C" void on_timeout(int) {
  constexpr char kMsg[] = "replay: TIMEOUT (hang) on ";
  (void)!::write(STDERR_FILENO, kMsg, sizeof kMsg - 1);
  (void)!::write(STDERR_FILENO, g_current, std::strlen(g_current));
  (void)!::write(STDERR_FILENO, "\n", 1);
  std::_Exit(1);
}

std::vector<std::filesystem::path> inputs_of(const std::filesystem::path& p) {
  std::vector<std::filesystem::path> out;
  if (std::filesystem::is_directory(p)) {
    for (const auto& e : std::filesystem::directory_iterator(p))
      if (e.is_regular_file()) out.push_back(e.path());
  } else {
    out.push_back(p);
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

#ifdef TILLSIM_REPLAY_ASAN
// AddressSanitizer allocates itself: it refuses the same allocations and reports them, and stops
// a process whose memory passes the limit.
extern "C" const char* __asan_default_options() {
  return "max_allocation_size_mb=2048:allocator_may_return_null=0:hard_rss_limit_mb=2560";
}
#else
namespace {
// What a harness may allocate, at once and in all: libFuzzer's default -malloc_limit_mb and
// -rss_limit_mb, so an input that asks for gigabytes, or whose memory grows without end (a hang
// that allocates), fails here as it does under libFuzzer, and soon.
constexpr std::size_t kMaxAllocationBytes = std::size_t{2048} << 20;
constexpr std::size_t kMaxHeapBytes = std::size_t{2048} << 20;
std::atomic<std::size_t> g_heap_bytes{0};
}  // namespace
void* operator new(std::size_t n) {
  if (n <= kMaxAllocationBytes && g_heap_bytes.load() + n <= kMaxHeapBytes)
    if (void* p = std::malloc(n ? n : 1)) {
      g_heap_bytes += ::malloc_usable_size(p);
      return p;
    }
  std::fprintf(stderr, "replay: allocation of %zu bytes refused (%zu in use; limits %zu at once, %zu in all)\n", n,
               g_heap_bytes.load(), kMaxAllocationBytes, kMaxHeapBytes);
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept {
  if (!p) return;
  g_heap_bytes -= ::malloc_usable_size(p);
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept { operator delete(p); }
#endif

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s SECONDS_PER_INPUT CORPUS_DIR_OR_FILE...\n", argv[0]);
    return 2;
  }
  const unsigned limit_s = static_cast<unsigned>(std::strtoul(argv[1], nullptr, 10));
  std::signal(SIGALRM, on_timeout);
  int inputs = 0, failed = 0;
  for (int a = 2; a < argc; ++a) {
    for (const auto& path : inputs_of(argv[a])) {
      std::ifstream in(path, std::ios::binary);
      const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      std::snprintf(g_current, sizeof g_current, "%s", path.c_str());
      // Named before it runs: a crash's report then follows the name of its input.
      std::printf("replay: %s (%zu bytes)\n", path.c_str(), bytes.size());
      std::fflush(stdout);
      ::alarm(limit_s);
      try {
        LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
      } catch (const std::exception& e) {
        std::fprintf(stderr, "replay: FINDING in %s: unexpected exception: %s\n", path.c_str(), e.what());
        ++failed;
      } catch (...) {
        std::fprintf(stderr, "replay: FINDING in %s: unexpected exception of an unknown type\n", path.c_str());
        ++failed;
      }
      ::alarm(0);
      ++inputs;
    }
  }
  std::printf("replay: %d inputs, %d failed\n", inputs, failed);
  if (inputs == 0) std::fprintf(stderr, "replay: no inputs found\n");
  return failed == 0 && inputs > 0 ? 0 : 1;
}
