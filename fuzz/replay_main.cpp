// Replay driver, built with the normal toolchain: runs a fuzz target over
// every file of its seed corpus, then over a fixed number of seeded random
// mutations of them (byte flips, insertions, deletions, truncations, splices).
//   fuzz_replay_TARGET CORPUS_DIR [MUTATIONS] [SEED]
// A crash or a broken property aborts, which CTest reports as a failure.
#include <dirent.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "fuzz/fuzz_target.h"

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s CORPUS_DIR [MUTATIONS] [SEED]\n", argv[0]);
    return 2;
  }
  const std::string dir = argv[1];
  const long mutations = argc > 2 ? std::atol(argv[2]) : 1000;
  std::mt19937_64 rng(argc > 3 ? std::strtoull(argv[3], nullptr, 10) : 12345);
  std::vector<std::string> seeds;
  if (DIR* d = opendir(dir.c_str())) {
    std::vector<std::string> names;
    while (dirent* e = readdir(d))
      if (e->d_name[0] != '.') names.push_back(e->d_name);
    closedir(d);
    std::sort(names.begin(), names.end());  // deterministic order
    for (const auto& n : names) {
      std::ifstream in(dir + "/" + n, std::ios::binary);
      std::stringstream ss;
      ss << in.rdbuf();
      seeds.push_back(ss.str());
    }
  }
  if (seeds.empty()) seeds.push_back("");
  // Slow inputs are findings too (a hang on user data): report any input
  // slower than a second and keep it for inspection.
  auto run = [&](const std::string& s) {
    const auto t0 = std::chrono::steady_clock::now();
    LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(s.data()), s.size());
    const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (sec > 1.0) {
      std::ofstream(std::string(argv[0]) + ".slow-input", std::ios::binary) << s;
      std::fprintf(stderr, "%s: slow input (%.1f s, %zu bytes) saved to %s.slow-input\n", argv[0], sec, s.size(),
                   argv[0]);
    }
  };
  for (const auto& s : seeds) run(s);
  for (long i = 0; i < mutations; ++i) {
    std::string s = seeds[rng() % seeds.size()];
    const int edits = 1 + static_cast<int>(rng() % 8);
    for (int e = 0; e < edits; ++e) {
      const std::size_t at = s.empty() ? 0 : rng() % s.size();
      switch (rng() % 6) {
        case 0:
          if (!s.empty()) s[at] = static_cast<char>(rng());
          break;
        case 1:
          s.insert(s.begin() + static_cast<long>(at), static_cast<char>(rng()));
          break;
        case 2:
          if (!s.empty()) s.erase(at, 1 + rng() % 16);
          break;
        case 3:
          s.resize(at);
          break;
        case 4: {  // splice a piece of another seed
          const std::string& o = seeds[rng() % seeds.size()];
          if (!o.empty()) {
            std::size_t from = rng() % o.size();
            s.insert(at, o.substr(from, 1 + rng() % 64));
          }
          break;
        }
        default: {  // a digit or a special token where it hurts
          static const char* tokens[] = {"nan",   "inf", "-1",         "0", "99999999999",
                                         "1e308", "-0",  "4294967296", " ", "\n"};
          s.insert(at, tokens[rng() % 10]);
        }
      }
    }
    run(s);
  }
  std::printf("%s: %zu seeds and %ld mutations replayed\n", argv[0], seeds.size(), mutations);
  return 0;
}
