// SPDX-License-Identifier: GPL-3.0-or-later
// Replays fuzz corpora through the fuzz targets without libFuzzer: deterministic, for CTest.
//   replay_corpus TARGET PATH...   (TARGET: wkt, number or plan; PATH: a file or a folder of files)
// Every file is one input; the targets abort on a failure, so a crash names its file first.
#define DIVSEP_FUZZ_NO_ENTRY
#include "fuzz_number.cpp"
#include "fuzz_plan.cpp"
#include "fuzz_wkt.cpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <vector>

int main(int argc, char** argv)
{
  namespace fs = std::filesystem;
  if(argc < 3) {
    std::cerr << "usage: replay_corpus wkt|number|plan PATH...\n";
    return 2;
  }
  const std::string target = argv[1];
  int (*run)(const std::uint8_t*, std::size_t) = target == "wkt"      ? divsep_fuzz::wkt_one_input
                                                 : target == "number" ? divsep_fuzz::number_one_input
                                                 : target == "plan"   ? divsep_fuzz::plan_one_input
                                                                      : nullptr;
  if(!run) {
    std::cerr << "unknown target '" << target << "'\n";
    return 2;
  }
  std::vector<fs::path> files;
  for(int i = 2; i < argc; ++i) {
    const fs::path p(argv[i]);
    if(fs::is_directory(p)) {
      for(const auto& e : fs::directory_iterator(p))
        if(e.is_regular_file()) files.push_back(e.path());
    } else if(fs::is_regular_file(p)) {
      files.push_back(p);
    } else {
      std::cerr << "no such file or folder: " << p << "\n";
      return 2;
    }
  }
  std::sort(files.begin(), files.end());
  if(files.empty()) {
    std::cerr << "no inputs\n";
    return 2;
  }
  for(const auto& f : files) {
    std::cerr << f.filename().string() << "\n";
    std::ifstream in(f, std::ios::binary);
    const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    run(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
  }
  std::cout << files.size() << " inputs of " << target << " replayed\n";
  return 0;
}
