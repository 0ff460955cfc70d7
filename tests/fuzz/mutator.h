#pragma once
/// \file
/// A seeded, deterministic byte mutator for the mutation test (docs/fuzzing.md): the same
/// seed gives the same mutants on every platform (own integer mapping, no <random>
/// distributions, whose output differs between standard libraries).

#include <cstdint>
#include <string>

namespace dcv::fuzz {

class Mutator {
 public:
  explicit Mutator(std::uint64_t seed) : state_(seed) {}

  /// `input` with 1 to 4 mutations applied: bit flip, byte insert/replace, range delete,
  /// slice duplication, deep nesting, huge or tiny numbers (1e308, 1e999, 1e-320, 2^64),
  /// NaN/Infinity text, truncation.
  std::string mutate(const std::string& input);

  /// Uniform-ish integer in [0, n) (n > 0).
  std::uint64_t below(std::uint64_t n) { return next() % n; }

 private:
  std::uint64_t next();  ///< splitmix64
  void mutate_once(std::string& s);
  std::size_t position(const std::string& s) { return static_cast<std::size_t>(below(s.size() + 1)); }
  std::uint64_t state_;
};

}  // namespace dcv::fuzz
