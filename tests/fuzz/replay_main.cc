// Drives a fuzz target without libFuzzer: each file given on the command line, then a fixed,
// seeded set of mutations of it. A crash, sanitizer report or hang fails the ctest; the target
// itself decides nothing, it only must not misbehave.
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);

namespace {

void Run(const std::string& input) {
  LLVMFuzzerTestOneInput(reinterpret_cast<const uint8_t*>(input.data()), input.size());
}

}  // namespace

int main(int argc, char** argv) {
  constexpr int kMutationsPerSeed = 200;
  std::mt19937_64 random(20261213);
  int runs = 0;
  for (int i = 1; i < argc; ++i) {
    std::ifstream in(argv[i], std::ios::binary);
    if (!in) {
      std::fprintf(stderr, "cannot read seed %s\n", argv[i]);
      return 2;
    }
    std::stringstream buffer;
    buffer << in.rdbuf();
    const std::string seed = buffer.str();
    Run(seed);
    ++runs;
    for (int m = 0; m < kMutationsPerSeed && !seed.empty(); ++m) {
      std::string mutated = seed;
      switch (m % 4) {
        case 0:  // truncation
          mutated.resize(random() % seed.size());
          break;
        case 1:  // bit flips
          for (int k = 0; k < 1 + m % 8; ++k)
            mutated[random() % mutated.size()] ^= 1 << (random() % 8);
          break;
        case 2: {  // a run of bytes overwritten with 0x00, 0xff or noise
          const size_t at = random() % mutated.size();
          const size_t length = std::min<size_t>(mutated.size() - at, 1 + random() % 64);
          const int fill = static_cast<int>(random() % 3);
          for (size_t k = 0; k < length; ++k) {
            mutated[at + k] = fill == 0 ? '\0' : fill == 1 ? '\xff' : static_cast<char>(random());
          }
          break;
        }
        case 3:  // a byte-range duplicated in place (lengths and counts that lie)
          if (mutated.size() > 16) {
            const size_t from = random() % (mutated.size() - 8);
            const size_t to = random() % (mutated.size() - 8);
            mutated.replace(to, 8, seed.substr(from, 8));
          }
          break;
      }
      Run(mutated);
      ++runs;
    }
  }
  std::printf("%d inputs run\n", runs);
  return 0;
}
