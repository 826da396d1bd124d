// The fuzz targets' short form for ctest, with the ordinary compiler (no clang, no libFuzzer): each
// file of the seed folders goes through LLVMFuzzerTestOneInput as it is, then MUTATIONS variants of
// it (bit flips, byte overwrites with boundary values, truncations, duplicated or deleted spans)
// from a fixed seed, so every run feeds the same inputs. A crash, an assert or a sanitizer report
// fails the test; the exit code of a clean run is 0. scripts/fuzz.sh is the long, coverage-guided
// run with libFuzzer.
//   fuzz_replay_TARGET [--mutations N] [--seed S] DIR_OR_FILE...
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);

namespace {

std::vector<uint8_t> readAll(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void mutate(std::vector<uint8_t>& d, std::mt19937_64& rng) {
  auto pick = [&](size_t n) { return n ? size_t(rng() % n) : 0; };
  const int edits = 1 + int(rng() % 4);
  for (int e = 0; e < edits; ++e) {
    switch (rng() % 6) {
    case 0: // flip a bit
      if (!d.empty()) d[pick(d.size())] ^= uint8_t(1u << (rng() % 8));
      break;
    case 1: { // a boundary byte, or a digit / JSON punctuation for the text formats
      static const uint8_t kBytes[] = {0x00, 0xff, 0x7f, 0x80, '0', '9', '-', 'e',
                                       '.',  '"',  '{',  '}',  '[', ']', ','};
      if (!d.empty()) d[pick(d.size())] = kBytes[pick(sizeof kBytes)];
      break;
    }
    case 2: // truncate
      d.resize(pick(d.size() + 1));
      break;
    case 3: { // duplicate a span
      if (d.empty()) break;
      const size_t a = pick(d.size()), n = std::min<size_t>(1 + pick(64), d.size() - a);
      std::vector<uint8_t> span(d.begin() + long(a), d.begin() + long(a + n));
      d.insert(d.begin() + long(pick(d.size() + 1)), span.begin(), span.end());
      break;
    }
    case 4: { // delete a span
      if (d.empty()) break;
      const size_t a = pick(d.size()), n = std::min<size_t>(1 + pick(64), d.size() - a);
      d.erase(d.begin() + long(a), d.begin() + long(a + n));
      break;
    }
    default: { // a 32-bit word set to a large count (binary STL / glb lengths and counts)
      if (d.size() < 4) break;
      const size_t a = pick(d.size() - 3);
      const uint32_t v = rng() % 2 ? 0xffffffffu : uint32_t(rng());
      std::memcpy(&d[a], &v, 4);
      break;
    }
    }
  }
}

} // namespace

int main(int argc, char** argv) {
  int mutations = 200;
  uint64_t seed = 1;
  std::vector<std::filesystem::path> files;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--mutations" && i + 1 < argc) {
      mutations = std::atoi(argv[++i]);
    } else if (a == "--seed" && i + 1 < argc) {
      seed = std::strtoull(argv[++i], nullptr, 10);
    } else if (std::filesystem::is_directory(a)) {
      for (const auto& e : std::filesystem::directory_iterator(a))
        if (e.is_regular_file()) files.push_back(e.path());
    } else if (std::filesystem::is_regular_file(a)) {
      files.emplace_back(a);
    } else {
      std::fprintf(stderr, "fuzz_replay: %s is neither a file nor a folder\n", a.c_str());
      return 2;
    }
  }
  if (files.empty()) {
    std::fprintf(stderr, "fuzz_replay: no seed files given\n");
    return 2;
  }
  std::sort(files.begin(), files.end()); // the folder's order is not the same everywhere
  std::mt19937_64 rng(seed);
  size_t runs = 0;
  for (const auto& f : files) {
    const std::vector<uint8_t> original = readAll(f);
    LLVMFuzzerTestOneInput(original.data(), original.size());
    ++runs;
    for (int m = 0; m < mutations; ++m) {
      std::vector<uint8_t> d = original;
      mutate(d, rng);
      LLVMFuzzerTestOneInput(d.data(), d.size());
      ++runs;
    }
  }
  std::printf("fuzz_replay: %zu inputs (%zu seed files, %d mutations each, seed %llu), no crash\n", runs,
              files.size(), mutations, static_cast<unsigned long long>(seed));
  return 0;
}
