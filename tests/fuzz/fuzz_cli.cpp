// Fuzz target for the command line itself (issue 16): the bytes are split at '\0' into a
// scenario text and the arguments that follow it, and runCli runs
//   formsim validate <the text, written to a temporary file> <arguments...>
// so argv parsing, --set KEY=VALUE and --seed values, the loader and its checks see any
// bytes. `validate` simulates nothing and writes nothing, so the fuzzer never runs long and
// never writes outside its temporary file. runCli must return 0, 1 or 2 (0 only for a valid
// scenario); an escaped exception, an abort (std::terminate), a crash, a hang or a sanitizer
// report is a finding.
//
// Built twice (tests/fuzz/CMakeLists.txt): with libFuzzer (clang, tools/fuzz.sh) and, in the
// normal build, with fuzz_regression_main.cpp over tests/fuzz/regressions_cli/.

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "cli/app.hpp"

namespace {

/// The most arguments taken from one input: enough for every option of validate a few times.
constexpr std::size_t kMaxArguments = 16;

/// The temporary scenario file, removed when the process ends.
struct TempFile {
  std::string path;
  ~TempFile() { ::unlink(path.c_str()); }
};

std::string scenarioFile() {
  static const TempFile file{[] {
    const char* tmp = std::getenv("TMPDIR");
    std::string templ = std::string(tmp && *tmp ? tmp : "/tmp") + "/formsim_fuzz_cli_XXXXXX";
    std::vector<char> buf(templ.begin(), templ.end());
    buf.push_back('\0');
    const int fd = ::mkstemp(buf.data());
    if (fd < 0) std::abort();
    ::close(fd);
    return std::string(buf.data());
  }()};
  return file.path;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  std::vector<std::string> parts;
  for (std::size_t start = 0; start <= input.size() && parts.size() <= kMaxArguments;) {
    std::size_t end = input.find('\0', start);
    if (end == std::string::npos) end = input.size();
    parts.push_back(input.substr(start, end - start));
    start = end + 1;
  }
  const std::string file = scenarioFile();
  if (std::FILE* f = std::fopen(file.c_str(), "wb")) {
    std::fwrite(parts[0].data(), 1, parts[0].size(), f);
    std::fclose(f);
  } else {
    std::abort();
  }
  std::vector<std::string> args = {"formsim", "validate", file};
  // "-" would make validate read stdin, which a fuzzer does not feed: it would wait forever.
  for (std::size_t k = 1; k < parts.size(); ++k)
    if (parts[k] != "-") args.push_back(parts[k]);
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const int code = formsim::runCli(static_cast<int>(args.size()), argv.data());
  if (code != 0 && code != 1 && code != 2) {
    std::fprintf(stderr, "fuzz_cli: runCli returned %d\n", code);
    std::abort();
  }
  return 0;
}
