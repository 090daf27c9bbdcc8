// The mutation engine of the in-project fuzzer: deterministic (the same seed
// gives the same inputs on every machine and standard library), byte-level
// like libFuzzer's and token-aware for the text formats the project reads.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "aimbot/hal/xoshiro.hpp"

namespace aimbot::fuzz {

// Numbers that break readers: not finite, at a type's edge, just past it,
// denormal, negative where counts are expected.
extern const std::vector<std::string> kExtremeNumbers;

class Mutator {
 public:
  // `corpus` must not be empty; inputs never grow past max_bytes.
  Mutator(std::uint64_t seed, std::vector<std::string> corpus, std::size_t max_bytes = 1 << 20);

  // A corpus entry with 1 to 4 mutations, each one of: bit flips, an
  // interesting byte, random bytes inserted, a range deleted, a chunk
  // duplicated, truncation, splicing with another entry, a number replaced by
  // one of kExtremeNumbers, a line duplicated (up to 64 times), deleted or
  // swapped, a token replaced by a token of any entry.
  std::string next();

 private:
  std::size_t below(std::size_t n) { return n == 0 ? 0 : static_cast<std::size_t>(rng_.below(n)); }
  void mutate_once(std::string& s);
  void replace_number(std::string& s);
  void mutate_line(std::string& s);
  void replace_token(std::string& s);

  hal::Xoshiro256 rng_;
  std::vector<std::string> corpus_;
  std::size_t max_bytes_;
};

// FNV-1a, 64 bits, as 16 hex digits: the name a saved input gets.
std::string input_hash(const std::string& bytes);

}  // namespace aimbot::fuzz
