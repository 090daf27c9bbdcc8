#include "mutator.hpp"

#include <algorithm>
#include <cstdio>
#include <utility>

#include "aimbot/hal/error.hpp"

namespace aimbot::fuzz {
namespace {

bool is_number_char(char c) { return (c >= '0' && c <= '9') || c == '.' || c == 'e' || c == 'E' || c == '-' || c == '+'; }
bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

// [begin, end) of every line (without its '\n').
std::vector<std::pair<std::size_t, std::size_t>> lines_of(const std::string& s) {
  std::vector<std::pair<std::size_t, std::size_t>> out;
  std::size_t start = 0;
  while (start < s.size()) {
    const std::size_t eol = s.find('\n', start);
    const std::size_t end = eol == std::string::npos ? s.size() : eol;
    out.emplace_back(start, end);
    start = end + 1;
  }
  return out;
}

// [begin, end) of every whitespace-separated token.
std::vector<std::pair<std::size_t, std::size_t>> tokens_of(const std::string& s) {
  std::vector<std::pair<std::size_t, std::size_t>> out;
  for (std::size_t i = 0; i < s.size();) {
    while (i < s.size() && is_space(s[i])) ++i;
    const std::size_t start = i;
    while (i < s.size() && !is_space(s[i])) ++i;
    if (i > start) out.emplace_back(start, i);
  }
  return out;
}

}  // namespace

const std::vector<std::string> kExtremeNumbers = {
    "nan", "inf", "-inf", "NaN", ".inf", "-1", "0", "-0", "1", "1e308", "-1e308", "1e-308", "4.9e-324", "1e400",
    "4294967295", "4294967296", "18446744073709551615", "18446744073709551616", "9.2e18", "-9.2e18",
    "9223372036854775807", "-9223372036854775808", "2147483647", "2147483648", "-2147483649", "65535", "65536",
    "255", "256", "3.4e38", "1e39", "99999999999999999999999999", "0x7fffffff", "1e-45"};

Mutator::Mutator(std::uint64_t seed, std::vector<std::string> corpus, std::size_t max_bytes)
    : rng_(seed), corpus_(std::move(corpus)), max_bytes_(max_bytes) {
  AIMBOT_CHECK(!corpus_.empty(), "the mutator needs at least one seed input");
}

std::string Mutator::next() {
  std::string s = corpus_[below(corpus_.size())];
  const std::size_t n = 1 + below(4);
  for (std::size_t i = 0; i < n; ++i) mutate_once(s);
  if (s.size() > max_bytes_) s.resize(max_bytes_);
  return s;
}

void Mutator::mutate_once(std::string& s) {
  static const char kInteresting[] = {'\0', '\xff', '\x7f', '\x80', '\n', ' ', '-', '0', '9', '[', '{', '"', '\x02', '\x03'};
  switch (below(12)) {
    case 0:  // bit flips
      for (std::size_t k = 1 + below(8); k > 0 && !s.empty(); --k) s[below(s.size())] ^= static_cast<char>(1u << below(8));
      break;
    case 1:  // one interesting byte
      if (!s.empty()) s[below(s.size())] = kInteresting[below(sizeof kInteresting)];
      break;
    case 2: {  // random bytes inserted
      std::string ins(1 + below(8), '\0');
      for (char& c : ins) c = static_cast<char>(below(256));
      s.insert(below(s.size() + 1), ins);
      break;
    }
    case 3:  // a range deleted
      if (!s.empty()) {
        const std::size_t at = below(s.size());
        s.erase(at, 1 + below(std::min<std::size_t>(64, s.size() - at)));
      }
      break;
    case 4:  // a chunk duplicated (elsewhere, up to 8 times)
      if (!s.empty()) {
        const std::size_t at = below(s.size());
        const std::string chunk = s.substr(at, 1 + below(std::min<std::size_t>(256, s.size() - at)));
        std::string copies;
        for (std::size_t k = 1 + below(8); k > 0; --k) copies += chunk;
        s.insert(below(s.size() + 1), copies);
      }
      break;
    case 5:  // truncation
      s.resize(below(s.size() + 1));
      break;
    case 6: {  // splice: our head, another entry's tail
      const std::string& other = corpus_[below(corpus_.size())];
      s = s.substr(0, below(s.size() + 1)) + other.substr(below(other.size() + 1));
      break;
    }
    case 7:
    case 8:
      replace_number(s);
      break;
    case 9:
    case 10:
      mutate_line(s);
      break;
    default:
      replace_token(s);
      break;
  }
}

void Mutator::replace_number(std::string& s) {
  // Digit runs (with sign, point and exponent), found from a random start so
  // long files do not cost a full scan each time.
  std::vector<std::pair<std::size_t, std::size_t>> numbers;
  const std::size_t from = below(s.size() + 1);
  for (std::size_t i = from; i < s.size() && numbers.size() < 64; ++i) {
    if (s[i] < '0' || s[i] > '9') continue;
    std::size_t b = i, e = i;
    while (b > 0 && is_number_char(s[b - 1])) --b;
    while (e < s.size() && is_number_char(s[e])) ++e;
    numbers.emplace_back(b, e);
    i = e;
  }
  if (numbers.empty()) {
    s.insert(below(s.size() + 1), kExtremeNumbers[below(kExtremeNumbers.size())]);
    return;
  }
  const auto [b, e] = numbers[below(numbers.size())];
  s.replace(b, e - b, kExtremeNumbers[below(kExtremeNumbers.size())]);
}

void Mutator::mutate_line(std::string& s) {
  const auto lines = lines_of(s);
  if (lines.empty()) return;
  const auto [b, e] = lines[below(lines.size())];
  const std::string line = s.substr(b, e - b) + "\n";
  switch (below(3)) {
    case 0: {  // duplicated, up to 64 times (a header key twice, one more record)
      std::string copies;
      for (std::size_t k = 1 + (below(4) == 0 ? below(64) : 0); k > 0; --k) copies += line;
      s.insert(std::min(e + 1, s.size()), copies);
      break;
    }
    case 1:  // deleted
      s.erase(b, std::min(e + 1, s.size()) - b);
      break;
    default: {  // swapped with another line
      const auto [b2, e2] = lines[below(lines.size())];
      if (b2 == b) break;
      const std::string other = s.substr(b2, e2 - b2);
      const std::string mine = s.substr(b, e - b);
      if (b < b2) {
        s.replace(b2, e2 - b2, mine);
        s.replace(b, e - b, other);
      } else {
        s.replace(b, e - b, other);
        s.replace(b2, e2 - b2, mine);
      }
    }
  }
}

void Mutator::replace_token(std::string& s) {
  const auto mine = tokens_of(s);
  const std::string& donor_text = corpus_[below(corpus_.size())];
  const auto donor = tokens_of(donor_text);
  if (mine.empty() || donor.empty()) return;
  const auto [b, e] = mine[below(mine.size())];
  const auto [db, de] = donor[below(donor.size())];
  s.replace(b, e - b, donor_text.substr(db, de - db));
}

std::string input_hash(const std::string& bytes) {
  std::uint64_t h = 14695981039346656037ull;
  for (const unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ull;
  }
  char out[17];
  std::snprintf(out, sizeof out, "%016llx", static_cast<unsigned long long>(h));
  return out;
}

}  // namespace aimbot::fuzz
