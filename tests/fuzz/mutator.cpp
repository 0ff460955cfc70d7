#include "mutator.h"

#include <algorithm>
#include <array>
#include <string_view>

namespace dcv::fuzz {
namespace {

constexpr std::array<std::string_view, 24> kTokens{
    "1e308", "-1e308", "1e999", "-1e999", "1e-320", "1.7976931348623157e308", "4.9e-324",
    "18446744073709551616", "-9223372036854775809", "2147483648", "NaN", "nan", "-inf",
    "Infinity", "null", "true", "\"\"", "[]", "{}", "0", "-0", "1e6", "100000", "\\u0000"};
using namespace std::string_view_literals;
constexpr std::string_view kBytes = "[]{},:\"-+.eE0123456789 \n\r\t#\\\0\xff P2P5"sv;  // with the NUL

bool is_number_char(char c) {
  return (c >= '0' && c <= '9') || c == '.' || c == '-' || c == '+' || c == 'e' || c == 'E';
}

}  // namespace

std::uint64_t Mutator::next() {
  std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

std::string Mutator::mutate(const std::string& input) {
  std::string s = input;
  const std::uint64_t rounds = 1 + below(4);
  for (std::uint64_t k = 0; k < rounds; ++k) mutate_once(s);
  return s;
}

void Mutator::mutate_once(std::string& s) {
  switch (below(11)) {
    case 0:  // flip one bit
      if (!s.empty()) s[below(s.size())] ^= static_cast<char>(1u << below(8));
      break;
    case 1:  // insert a few bytes
      for (std::uint64_t n = 1 + below(4); n > 0; --n) {
        s.insert(s.begin() + static_cast<std::ptrdiff_t>(position(s)), kBytes[below(kBytes.size())]);
      }
      break;
    case 2:  // replace a byte
      if (!s.empty()) s[below(s.size())] = kBytes[below(kBytes.size())];
      break;
    case 3: {  // delete a range
      const std::size_t at = position(s);
      s.erase(at, static_cast<std::size_t>(below(1 + std::min<std::size_t>(64, s.size() - at))));
      break;
    }
    case 4: {  // duplicate a slice somewhere else
      const std::size_t at = position(s);
      const std::string slice = s.substr(at, static_cast<std::size_t>(below(1 + std::min<std::size_t>(256, s.size() - at))));
      s.insert(position(s), slice);
      break;
    }
    case 5: {  // deep nesting: usually a little past the limit, sometimes very deep
      const std::size_t depth = below(8) == 0 ? 100000 : 1 + below(200);
      const std::size_t at = position(s);
      const char open = below(2) ? '[' : '{';
      s.insert(at, std::string(depth, open));
      if (below(2)) s.insert(position(s), std::string(depth, open == '[' ? ']' : '}'));
      break;
    }
    case 6:
    case 7: {  // replace a number (or any position) by a huge, tiny or non-finite one
      const std::string_view token = kTokens[below(kTokens.size())];
      std::size_t at = position(s), end = at;
      const std::size_t digit = s.find_first_of("0123456789", at);
      if (digit != std::string::npos) {
        at = digit;
        while (at > 0 && is_number_char(s[at - 1])) --at;
        end = digit;
        while (end < s.size() && is_number_char(s[end])) ++end;
      }
      s.replace(at, end - at, token);
      break;
    }
    case 8:  // NaN or Infinity text anywhere
      s.insert(position(s), below(2) ? "NaN" : "-Infinity");
      break;
    case 9:  // truncate
      s.resize(position(s));
      break;
    default: {  // swap two slices' order: cut a slice and paste it elsewhere
      const std::size_t at = position(s);
      const std::string slice = s.substr(at, static_cast<std::size_t>(below(1 + std::min<std::size_t>(32, s.size() - at))));
      s.erase(at, slice.size());
      s.insert(position(s), slice);
      break;
    }
  }
}

}  // namespace dcv::fuzz
