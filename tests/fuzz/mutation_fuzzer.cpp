// The in-project mutation fuzzer (issue 14 part 4): `test_fuzz`, one
// GoogleTest per target of fuzz_targets.hpp. Each test replays the target's
// regression inputs (tests/fuzz/regressions/TARGET/), runs every seed
// (seeds.hpp) unchanged, then AIMBOT_FUZZ_RUNS mutations of them (default
// 200; the `benchmark.fuzz` CTest entry runs 20000) from a seeded RNG
// (AIMBOT_FUZZ_SEED, default 1), in process.
//
// A defect fails the test naming the input, saved as
// FAILURES/TARGET/<FNV-1a hash> (FAILURES: AIMBOT_FUZZ_FAILURES, default
// <build>/fuzz_failures): an exception outside the contract or a broken
// postcondition (the test goes on with the next input), std::bad_alloc
// included (the address space is limited to AIMBOT_FUZZ_MEMORY_MB, default
// 4096, so a runaway allocation fails instead of swapping), and a crash or a
// hang (no return within AIMBOT_FUZZ_TIMEOUT_S, default 60 s): the signal
// handler saves the input and names it before the process dies.
//
// `test_fuzz --write-corpus DIR` writes every target's seeds and regression
// inputs to DIR/TARGET/ (libFuzzer's corpus folders) and exits.
#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "fuzz_support.hpp"
#include "fuzz_targets.hpp"
#include "mutator.hpp"
#include "seeds.hpp"

namespace aimbot::fuzz {
namespace {

namespace fs = std::filesystem;

struct NamedTarget {
  const char* name;
  Target run;
};

#define AIMBOT_FUZZ_ENTRY(name) {#name, fuzz_##name}
const NamedTarget kTargets[] = {
    AIMBOT_FUZZ_ENTRY(scenario),    AIMBOT_FUZZ_ENTRY(sdf),           AIMBOT_FUZZ_ENTRY(urdf),
    AIMBOT_FUZZ_ENTRY(obj),         AIMBOT_FUZZ_ENTRY(texture),       AIMBOT_FUZZ_ENTRY(map),
    AIMBOT_FUZZ_ENTRY(ply),         AIMBOT_FUZZ_ENTRY(pcd),           AIMBOT_FUZZ_ENTRY(carmen),
    AIMBOT_FUZZ_ENTRY(bag),         AIMBOT_FUZZ_ENTRY(tum),           AIMBOT_FUZZ_ENTRY(relations),
    AIMBOT_FUZZ_ENTRY(scan_folder), AIMBOT_FUZZ_ENTRY(stanford_conf), AIMBOT_FUZZ_ENTRY(checked_yaml),
    AIMBOT_FUZZ_ENTRY(cola_a),      AIMBOT_FUZZ_ENTRY(gx1),
};
#undef AIMBOT_FUZZ_ENTRY

std::uint64_t env_number(const char* name, std::uint64_t fallback) {
  const char* v = std::getenv(name);
  if (!v || !*v) return fallback;
  char* end = nullptr;
  const unsigned long long n = std::strtoull(v, &end, 10);
  if (*end != '\0') {
    std::fprintf(stderr, "test_fuzz: %s=%s is not a whole number; using %llu\n", name, v, static_cast<unsigned long long>(fallback));
    return fallback;
  }
  return n;
}

std::string failure_root() {
  const char* v = std::getenv("AIMBOT_FUZZ_FAILURES");
  return v && *v ? v : AIMBOT_FUZZ_FAILURES_DEFAULT;
}

// What the signal handler needs about the input being run. Written by the
// test thread before each input; read only by the handler.
struct Current {
  const char* target = "";
  const std::string* bytes = nullptr;
  char path[4096] = {};
};
Current g_current;
int g_report_fd = STDERR_FILENO;  // a copy: load_texture points fd 2 at /dev/null while it decodes

void write_all(int fd, const char* p, std::size_t n) {
  while (n > 0) {
    const ssize_t w = ::write(fd, p, n);
    if (w <= 0) return;
    p += w;
    n -= static_cast<std::size_t>(w);
  }
}
void write_text(int fd, const char* s) { write_all(fd, s, std::strlen(s)); }

// Async-signal-safe only: open, write, close, no allocation.
extern "C" void on_fatal_signal(int sig) {
  if (g_current.bytes) {
    const int fd = ::open(g_current.path, O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      write_all(fd, g_current.bytes->data(), g_current.bytes->size());
      ::close(fd);
    }
  }
  write_text(g_report_fd, "\ntest_fuzz: target ");
  write_text(g_report_fd, g_current.target);
  write_text(g_report_fd, sig == SIGALRM ? ": hang (no return within AIMBOT_FUZZ_TIMEOUT_S)" : ": crash (fatal signal)");
  write_text(g_report_fd, g_current.bytes ? " on the input saved as " : " outside any input");
  if (g_current.bytes) write_text(g_report_fd, g_current.path);
  write_text(g_report_fd, "\n");
  ::signal(sig, SIG_DFL);
  ::raise(sig);
}

void install_guards() {
  g_report_fd = ::dup(STDERR_FILENO);
  if (g_report_fd < 0) g_report_fd = STDERR_FILENO;
  // An alternate stack, so a stack overflow (deep recursion in a parser)
  // still reaches the handler.
  static char alt_stack[1 << 16];
  stack_t ss{};
  ss.ss_sp = alt_stack;
  ss.ss_size = sizeof alt_stack;
  ::sigaltstack(&ss, nullptr);
  struct sigaction sa {};
  sa.sa_handler = on_fatal_signal;
  sa.sa_flags = SA_ONSTACK;
  sigemptyset(&sa.sa_mask);
  for (const int sig : {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT, SIGALRM}) ::sigaction(sig, &sa, nullptr);
#if defined(__SANITIZE_ADDRESS__)
  constexpr bool kSanitized = true;  // ASan reserves terabytes of shadow address space
#elif defined(__has_feature)
  constexpr bool kSanitized = __has_feature(address_sanitizer);
#else
  constexpr bool kSanitized = false;
#endif
  if (!kSanitized) {
    const rlim_t bytes = static_cast<rlim_t>(env_number("AIMBOT_FUZZ_MEMORY_MB", 4096)) << 20;
    rlimit limit{bytes, bytes};
    if (::setrlimit(RLIMIT_AS, &limit) != 0) std::perror("test_fuzz: setrlimit(RLIMIT_AS)");
  }
}

[[noreturn]] void throw_defect(const char* target, const std::string& what) { throw FuzzDefect{target, what}; }

struct Run {
  const NamedTarget& target;
  unsigned timeout_s;
  fs::path failures;
  std::size_t inputs = 0, defects = 0;

  // Runs one input; on a defect saves it and adds a test failure naming it.
  void input(const std::string& bytes, const std::string& origin) {
    ++inputs;
    const std::string path = (failures / input_hash(bytes)).string();
    std::snprintf(g_current.path, sizeof g_current.path, "%s", path.c_str());
    g_current.target = target.name;
    g_current.bytes = &bytes;
    ::alarm(timeout_s);
    try {
      target.run(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
    } catch (const FuzzDefect& d) {
      ::alarm(0);
      std::ofstream(path, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
      ++defects;
      ADD_FAILURE() << "fuzz target " << d.target << ": " << d.what << "\n  input (" << origin << ", " << bytes.size()
                    << " bytes) saved as " << path;
    }
    ::alarm(0);
    g_current.bytes = nullptr;
  }
};

void fuzz(const NamedTarget& target) {
  Run run{target, static_cast<unsigned>(env_number("AIMBOT_FUZZ_TIMEOUT_S", 60)), fs::path(failure_root()) / target.name};
  fs::create_directories(run.failures);
  const std::vector<NamedInput> regressions = regression_inputs(target.name);
  for (const NamedInput& r : regressions) run.input(r.bytes, "regression " + r.name);
  const std::vector<NamedInput> seeds = seed_corpus(target.name);
  ASSERT_FALSE(seeds.empty()) << "no seed inputs for " << target.name;
  std::vector<std::string> corpus;
  const ContractStats before_seeds = contract_stats();
  for (const NamedInput& s : seeds) {
    run.input(s.bytes, "seed " + s.name);
    corpus.push_back(s.bytes);
  }
  const ContractStats after_seeds = contract_stats();
  // The target's name in the seed, so targets do not share one sequence.
  Mutator mutator(env_number("AIMBOT_FUZZ_SEED", 1) ^ std::hash<std::string>{}(target.name), corpus);
  const std::uint64_t runs = env_number("AIMBOT_FUZZ_RUNS", 200);
  // Ten defects tell enough; more would flood the log with one bug's copies.
  for (std::uint64_t i = 0; i < runs && run.defects < 10; ++i) run.input(mutator.next(), "mutation " + std::to_string(i));
  const ContractStats after = contract_stats();
  // Parses, not inputs: some targets parse an input twice (cola_a, scan_folder).
  std::printf("fuzz %s: %zu inputs (%zu regression, %zu seed, %zu mutated), %zu defects; parses accepted/refused: "
              "seeds %zu/%zu, mutations %zu/%zu\n",
              target.name, run.inputs, regressions.size(), seeds.size(), run.inputs - regressions.size() - seeds.size(),
              run.defects, after_seeds.accepted - before_seeds.accepted, after_seeds.refused - before_seeds.refused,
              after.accepted - after_seeds.accepted, after.refused - after_seeds.refused);
  ::testing::Test::RecordProperty("inputs", static_cast<int>(run.inputs));
}

int write_corpus(const fs::path& dir) {
  for (const NamedTarget& t : kTargets) {
    fs::create_directories(dir / t.name);
    std::vector<NamedInput> all = seed_corpus(t.name);
    for (NamedInput& r : regression_inputs(t.name)) all.push_back(std::move(r));
    for (const NamedInput& in : all)
      std::ofstream(dir / t.name / input_hash(in.bytes), std::ios::binary).write(in.bytes.data(), static_cast<std::streamsize>(in.bytes.size()));
    std::printf("%s: %zu inputs\n", t.name, all.size());
  }
  return 0;
}

const NamedTarget& named(const char* name) {
  for (const NamedTarget& t : kTargets)
    if (std::strcmp(t.name, name) == 0) return t;
  std::abort();  // a TEST below names a target missing from kTargets
}

}  // namespace

#define AIMBOT_FUZZ_TEST(name) \
  TEST(Fuzz, name) { fuzz(named(#name)); }
AIMBOT_FUZZ_TEST(scenario)
AIMBOT_FUZZ_TEST(sdf)
AIMBOT_FUZZ_TEST(urdf)
AIMBOT_FUZZ_TEST(obj)
AIMBOT_FUZZ_TEST(texture)
AIMBOT_FUZZ_TEST(map)
AIMBOT_FUZZ_TEST(ply)
AIMBOT_FUZZ_TEST(pcd)
AIMBOT_FUZZ_TEST(carmen)
AIMBOT_FUZZ_TEST(bag)
AIMBOT_FUZZ_TEST(tum)
AIMBOT_FUZZ_TEST(relations)
AIMBOT_FUZZ_TEST(scan_folder)
AIMBOT_FUZZ_TEST(stanford_conf)
AIMBOT_FUZZ_TEST(checked_yaml)
AIMBOT_FUZZ_TEST(cola_a)
AIMBOT_FUZZ_TEST(gx1)

}  // namespace aimbot::fuzz

int main(int argc, char** argv) {
  if (argc == 3 && std::strcmp(argv[1], "--write-corpus") == 0) return aimbot::fuzz::write_corpus(argv[2]);
  ::testing::InitGoogleTest(&argc, argv);
  aimbot::fuzz::install_guards();
  aimbot::fuzz::set_defect_handler(aimbot::fuzz::throw_defect);
  return RUN_ALL_TESTS();
}
