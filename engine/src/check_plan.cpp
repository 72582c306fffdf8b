// checkPlan: the verdict of `popcard check` and of the page's FOLD files, one function for both.
#include <cmath>

#include "popcard/checks.h"

namespace popcard {

bool isParallelPlan(const Plan& plan, double toleranceMm) {
  for (const Patch& p : plan.patches)
    if (!parallelPlaneOf(p.frame, toleranceMm)) return false;
  for (const Fold& f : plan.folds)
    if (std::fabs(f.b.u - f.a.u) > toleranceMm) return false;
  return true;
}

Result<PlanVerdict> checkPlan(const Plan& plan, CheckOptions options) {
  PlanVerdict verdict;
  verdict.parallel = isParallelPlan(plan, options.toleranceMm);
  options.allowNonParallel = !verdict.parallel;
  auto foldability = checkFoldability(plan, options);
  if (!foldability.isOk()) return foldability.status();
  verdict.foldability = std::move(foldability).value();
  // A plan that fails foldability may have no Back or Floor to hold: then it is not stable.
  auto stability = checkStability(plan, options);
  if (stability.isOk()) verdict.stability = std::move(stability).value();
  return verdict;
}

}  // namespace popcard
