/// \file
/// Each robot's share of the frontier, s̃_i = s̃ ∩ V_i (section 4.1), by sampling and
/// bisection on the owner function.

#include <cmath>
#include <stdexcept>
#include <string>

#include "dcv/engine/explored/explored_set.h"

namespace dcv {
namespace {

/// Appends segment [a, b] of `robot`'s share, chaining onto its last polyline when it
/// continues it.
void append(std::vector<FrontierShare>& shares, std::size_t robot, Vec2 a, Vec2 b) {
  if (a == b) return;
  FrontierShare& share = shares[robot];
  if (!share.pieces.empty() && share.pieces.back().back() == a) {
    share.pieces.back().push_back(b);
  } else {
    share.pieces.push_back({a, b});
  }
  share.length += distance(a, b);
}

class Splitter {
 public:
  Splitter(std::vector<FrontierShare>& shares, const OwnerFunction& owner, double tolerance)
      : shares_(shares), owner_(owner), tolerance_(tolerance) {}

  /// The owner of p; if p has none, the owner of the first point that has one on the way
  /// from p to `toward` (at fractions 2^-40, 2^-30, …, 1 of the way).
  std::size_t owner_of(Vec2 p, Vec2 toward) const {
    std::size_t i = owner_(p);
    for (int e = 40; i == kNoOwner && e >= 0; e -= 10) {
      i = owner_(p + std::ldexp(1.0, -e) * (toward - p));
    }
    if (i == kNoOwner) {
      throw std::logic_error("split_frontier: no point of the frontier segment from (" +
                             std::to_string(p.x) + ", " + std::to_string(p.y) + ") to (" +
                             std::to_string(toward.x) + ", " + std::to_string(toward.y) +
                             ") has an owner");
    }
    if (i >= shares_.size()) {
      throw std::out_of_range("split_frontier: owner returned robot " + std::to_string(i) +
                              " but robot_count is " + std::to_string(shares_.size()));
    }
    return i;
  }

  /// Assigns [a, b] given the owners at both ends: equal owners → one piece; otherwise
  /// bisect for a change point c to within the tolerance and recurse on [c, b].
  void assign(Vec2 a, std::size_t owner_a, Vec2 b, std::size_t owner_b) {
    while (owner_a != owner_b) {
      Vec2 lo = a, hi = b;
      std::size_t owner_hi = owner_b;
      while (distance(lo, hi) > tolerance_) {
        const Vec2 mid = 0.5 * (lo + hi);
        const std::size_t owner_mid = owner_of(mid, lo);
        if (owner_mid == owner_a) {
          lo = mid;
        } else {
          hi = mid;
          owner_hi = owner_mid;
        }
        if (lo == mid && hi == mid) break;  // no further progress in double precision
      }
      const Vec2 cut = 0.5 * (lo + hi);
      append(shares_, owner_a, a, cut);
      a = cut;
      owner_a = owner_hi;
    }
    append(shares_, owner_a, a, b);
  }

 private:
  std::vector<FrontierShare>& shares_;
  const OwnerFunction& owner_;
  double tolerance_;
};

}  // namespace

std::vector<FrontierShare> split_frontier(const std::vector<Polyline>& frontier,
                                          std::size_t robot_count, const OwnerFunction& owner,
                                          double tolerance, double sample_spacing) {
  if (!(tolerance > 0.0)) throw std::invalid_argument("split_frontier: tolerance must be > 0");
  if (!(sample_spacing > 0.0)) {
    throw std::invalid_argument("split_frontier: sample_spacing must be > 0");
  }
  std::vector<FrontierShare> shares(robot_count);
  if (frontier.empty()) return shares;
  if (robot_count == 0) throw std::out_of_range("split_frontier: robot_count is 0");
  Splitter splitter(shares, owner, tolerance);
  for (const Polyline& line : frontier) {
    if (line.size() < 2) continue;
    Vec2 prev = line.front();
    std::size_t prev_owner = splitter.owner_of(prev, line[1]);
    for (std::size_t k = 1; k < line.size(); ++k) {
      const Vec2 a = line[k - 1], b = line[k];
      const double length = distance(a, b);
      const auto samples = static_cast<std::size_t>(std::ceil(length / sample_spacing));
      for (std::size_t s = 1; s <= samples; ++s) {
        const Vec2 p = s == samples ? b : a + (static_cast<double>(s) / static_cast<double>(samples)) * (b - a);
        const std::size_t p_owner = splitter.owner_of(p, a);
        splitter.assign(prev, prev_owner, p, p_owner);
        prev = p;
        prev_owner = p_owner;
      }
    }
  }
  return shares;
}

}  // namespace dcv
