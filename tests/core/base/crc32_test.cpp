#include "core/base/crc32.h"

#include <catch2/catch.hpp>

#include <string>
#include <thread>
#include <vector>

using namespace mw;

// The table is built by the compiler: nothing is filled in at run time.
static_assert(detail::kCrc32Table[1] == 0x77073096u, "CRC-32 table entry 1");
constexpr uint8_t kCheck[] = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};
static_assert(crc32(kCheck, sizeof kCheck) == 0xCBF43926u, "CRC-32 check value, at compile time");

TEST_CASE("crc32: the check value of ISO 3309, pieces continue, any thread may call it", "[base]") {
  CHECK(crc32(std::string_view("123456789")) == 0xCBF43926u);
  CHECK(crc32(std::string_view("The quick brown fox jumps over the lazy dog")) == 0x414FA339u);
  CHECK(crc32(std::string_view("6789"), crc32(std::string_view("12345"))) == 0xCBF43926u);
  const uint8_t iend[] = {'I', 'E', 'N', 'D'}; // every PNG's last chunk
  CHECK(crc32(iend, sizeof iend) == 0xAE426082u);

  std::vector<uint32_t> got(4, 0);
  std::vector<std::thread> threads;
  for (size_t i = 0; i < got.size(); ++i)
    threads.emplace_back([&got, i] {
      uint32_t c = 0;
      for (int k = 0; k < 1000; ++k) c = crc32(std::string_view("123456789"));
      got[i] = c;
    });
  for (auto& t : threads) t.join();
  for (uint32_t c : got) CHECK(c == 0xCBF43926u);
}
