// The fuzz target without libFuzzer: feeds every regular file under each directory given on
// the command line (tests/fuzz/regressions/ and the seed corpus) through
// LLVMFuzzerTestOneInput, in sorted order. A finding aborts the process (see
// fuzz_scenario.cpp), so CTest sees a failure naming the file last printed.

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  std::vector<fs::path> files;
  for (int a = 1; a < argc; ++a) {
    if (!fs::is_directory(argv[a])) {
      std::fprintf(stderr, "fuzz_regressions: %s is not a directory\n", argv[a]);
      return 2;
    }
    for (const auto& entry : fs::recursive_directory_iterator(argv[a]))
      if (entry.is_regular_file()) files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  for (const fs::path& file : files) {
    std::ifstream in(file, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::fprintf(stderr, "fuzz_regressions: %s\n", file.string().c_str());
    LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
  }
  std::printf("fuzz_regressions: %zu inputs, no finding\n", files.size());
  // At least the seed corpus must have been found, or the test checks nothing.
  return files.size() >= 10 ? 0 : 1;
}
