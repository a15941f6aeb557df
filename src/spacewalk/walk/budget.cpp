// The crossing budget's words (see budget.hpp).
#include <spacewalk/walk/budget.hpp>

#include <fmt/format.h>

#include <cmath>

namespace sw::walk {

BudgetError over_budget(double estimate, long long budget, const std::string& what,
                        const std::string& option) {
  return BudgetError(fmt::format("over the crossing budget: {} would make about {:.3g} "
                                 "crossings, more than {} {} (raise it, or walk less)",
                                 what, estimate, option, budget),
                     estimate, budget);
}

BudgetError budget_reached(long long crossings, double walked, double requested, long long budget,
                           const std::string& what, const std::string& option) {
  const double estimate =
      walked > 0 ? double(crossings) * std::abs(requested) / std::abs(walked) : double(crossings);
  return BudgetError(
      fmt::format("over the crossing budget: {} reached {} {} after length {:.6g} "
                  "of {:.6g}; at that rate it would make about {:.3g} crossings "
                  "(raise it, or walk less)",
                  what, option, budget, std::abs(walked), std::abs(requested), estimate),
      estimate, budget);
}

void check_budget_value(long long budget, const std::string& option) {
  if (budget < 1 || budget > kLargestMaxCrossings)
    throw ArgumentError(
        fmt::format("{} must be in 1..{}, got {}", option, kLargestMaxCrossings, budget));
}

}  // namespace sw::walk
