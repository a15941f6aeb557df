#pragma once
/// \file budget.hpp
/// The crossing budget: how many facet crossings one call may make — a trace, a whole
/// family, one script `walk` line, one Walker step — before it is refused. Every front end
/// checks it through walk::Walkable with these words, so a mistyped length (1e12) is one line
/// and not an hour of walking or an out-of-memory end. The estimate comes first (Walkable's
/// crossing density: Crofton's formula, walkable.hpp); a walk that meets the budget anyway is
/// stopped there and refused with the rate it had walked at.
#include <spacewalk/core/error.hpp>

#include <string>

namespace sw::walk {

/// Crossings one call may make unless the user raises the budget: a million path points are
/// about 100 MB of JSON.
inline constexpr long long kDefaultMaxCrossings = 1'000'000;
/// The largest budget a user may set.
inline constexpr long long kLargestMaxCrossings = 2'000'000'000;

/// A walk refused for the crossings it would make (a kind of ArgumentError: the request, not
/// the mesh, is at fault). what() is one line with the estimate.
class BudgetError : public ArgumentError {
 public:
  /// \param message   the line (over_budget, budget_reached)
  /// \param estimate  crossings the request would make
  /// \param budget    the budget it was held to
  BudgetError(const std::string& message, double estimate, long long budget)
      : ArgumentError(message), estimate_(estimate), budget_(budget) {}
  /// Crossings the whole walk would make (estimated).
  /// \return the estimate
  double estimate() const { return estimate_; }
  /// The budget it was held to.
  /// \return the budget
  long long budget() const { return budget_; }

 private:
  double estimate_;
  long long budget_;
};

/// The refusal before walking.
/// \param estimate  crossings the request would make
/// \param budget    the budget
/// \param what      the request, e.g. "this walk of length 1e+12"
/// \param option    the budget's name in the caller's front end ("--max-crossings",
///                  "max_crossings", "max-crossings")
/// \return the error to throw
BudgetError over_budget(double estimate, long long budget, const std::string& what,
                        const std::string& option);

/// The refusal of a walk that met the budget (the estimate is the rate so far times the whole
/// length).
/// \param crossings  crossings made
/// \param walked     length walked
/// \param requested  length asked for
/// \param budget     the budget
/// \param what       the request, as over_budget
/// \param option     the budget's name, as over_budget
/// \return the error to throw
BudgetError budget_reached(long long crossings, double walked, double requested, long long budget,
                           const std::string& what, const std::string& option);

/// \param budget  a budget a user gave
/// \param option  its name in the user's front end
/// \throw ArgumentError naming `option` unless 1 <= budget <= kLargestMaxCrossings
void check_budget_value(long long budget, const std::string& option);

}  // namespace sw::walk
