// Conversions for the page's card motion and its FOLD files: the engine's per-patch poses
// (motion.h) sampled over the whole opening, and the verdict of checkPlan (checks.h). The page
// interpolates between the samples (a rotation slerp and a translation lerp per patch), so a
// frame costs no engine call.
#pragma once

#include <emscripten/val.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "convert.h"
#include "popcard/checks.h"
#include "popcard/motion.h"

namespace popcard::wasm {

/// Floats per patch and angle in motionValue's poses: rotation row-major (9), translation mm (3).
constexpr size_t kPoseFloats = 12;

/// Appends the 12 numbers of every patch's fromOpen motion in `pose` (plan.patches order).
template <typename T>
void appendPose(const PlanPose& pose, std::vector<T>& out) {
  for (const PatchPose& patch : pose.patches) {
    const RigidMotion& m = patch.fromOpen;
    for (const auto& row : m.rotation) out.insert(out.end(), {T(row[0]), T(row[1]), T(row[2])});
    out.insert(out.end(), {T(m.translationMm.x), T(m.translationMm.y), T(m.translationMm.z)});
  }
}

/// The poses at `angles` (one block of patches x 12 per angle, NaN where the plan has no
/// configuration) and the message of the failure nearest to 90 degrees, if any. posesAt
/// answers all or nothing, so a plan that locks somewhere is sampled angle by angle.
inline std::vector<float> sampledPoses(const PlanMotion& motion, const std::vector<double>& angles,
                                       size_t patchCount, std::string& lockMessage) {
  std::vector<float> out;
  out.reserve(angles.size() * patchCount * kPoseFloats);
  auto all = motion.posesAt(angles);
  if (all.isOk()) {
    for (const PlanPose& pose : all.value()) appendPose(pose, out);
    return out;
  }
  double nearest = std::numeric_limits<double>::infinity();
  for (double angle : angles) {
    auto pose = motion.poseAt(angle);
    if (pose.isOk()) {
      appendPose(pose.value(), out);
      continue;
    }
    out.insert(out.end(), patchCount * kPoseFloats, std::numeric_limits<float>::quiet_NaN());
    if (std::fabs(angle - 90) < nearest) nearest = std::fabs(angle - 90), lockMessage = pose.status().message();
  }
  return out;
}

/// The motion of `plan` sampled every stepDeg from 0 to 180 degrees (stepDeg divides 180):
/// {anglesDeg: Float64Array, patchIds: Int32Array (plan.patches order), poses: Float32Array
/// (angle-major, patch, then kPoseFloats: the rigid motion from the patch's 90-degree place,
/// p -> R p + t in mm; NaN where the plan has no configuration), openFromDeg, openToDeg (the
/// sampled range around 90 degrees where it has one), lockMessage (the engine's reason
/// nearest 90 degrees, or '')}. The errors of planMotion; InvalidArgument for a bad step.
inline Result<val> motionValue(const Plan& plan, double stepDeg) {
  const double count = 180 / stepDeg;
  if (!(stepDeg > 0) || std::fabs(count - std::round(count)) > 1e-9 || count > 3600)
    return Status(ErrorCode::InvalidArgument, "stepDeg must divide 180 into at most 3600 steps");
  auto motion = planMotion(plan);
  if (!motion.isOk()) return motion.status();
  std::vector<double> angles;
  for (int k = 0; k <= int(std::round(count)); ++k) angles.push_back(k * stepDeg);
  std::vector<int32_t> ids;
  for (const Patch& patch : plan.patches) ids.push_back(patch.id);
  std::string lockMessage;
  const std::vector<float> poses = sampledPoses(motion.value(), angles, ids.size(), lockMessage);
  const size_t block = ids.size() * kPoseFloats;
  const auto reached = [&](size_t k) { return block == 0 || !std::isnan(poses[k * block]); };
  size_t middle = size_t(std::round(90 / stepDeg)), from = middle, to = middle;
  while (from > 0 && reached(from - 1)) --from;
  while (to + 1 < angles.size() && reached(to + 1)) ++to;
  val out = val::object();
  out.set("anglesDeg", copyToJs(angles));
  out.set("patchIds", copyToJs(ids));
  out.set("poses", copyToJs(poses));
  out.set("openFromDeg", angles[from]);
  out.set("openToDeg", angles[to]);
  out.set("lockMessage", lockMessage);
  return out;
}

/// The engine's own poseAt at one angle, 12 doubles per patch as in motionValue (the reference
/// the page's interpolation is tested against). The errors of poseAt.
inline Result<val> poseAtValue(const Plan& plan, double angleDeg) {
  auto pose = poseAt(plan, angleDeg);
  if (!pose.isOk()) return pose.status();
  std::vector<double> out;
  appendPose(pose.value(), out);
  return copyToJs(out);
}

/// Indices into plan.folds of the fold ids `foldIds` (the page's plan has no fold ids).
inline val foldIndices(const Plan& plan, const std::vector<int32_t>& foldIds) {
  std::vector<int32_t> out;
  for (int32_t id : foldIds)
    for (size_t k = 0; k < plan.folds.size(); ++k)
      if (plan.folds[k].id == id) out.push_back(int32_t(k));
  return copyToJs(out);
}

/// checkPlan's verdict: {parallel, foldable, stable, degreesOfFreedom, movablePatches:
/// Int32Array, violations: [{kind, message, patchIds: Int32Array, folds: Int32Array of indices
/// into plan.folds}]}.
inline val verdictValue(const Plan& plan, const PlanVerdict& verdict) {
  val violations = val::array();
  for (size_t k = 0; k < verdict.foldability.violations.size(); ++k) {
    const Violation& v = verdict.foldability.violations[k];
    val item = val::object();
    item.set("kind", std::string(violationKindName(v.kind)));
    item.set("message", v.message);
    item.set("patchIds", copyToJs(v.patchIds));
    item.set("folds", foldIndices(plan, v.foldIds));
    violations.set(k, item);
  }
  val out = val::object();
  out.set("parallel", verdict.parallel);
  out.set("foldable", verdict.foldability.foldable());
  out.set("stable", verdict.stability.stable);
  out.set("degreesOfFreedom", verdict.stability.degreesOfFreedom);
  out.set("movablePatches", copyToJs(verdict.stability.movablePatches));
  out.set("violations", violations);
  return out;
}

/// A plan read from a FOLD file, for the page: {plan, verdict, motion} (planValue,
/// verdictValue, motionValue at stepDeg, or null with motionMessage when the plan has no motion
/// at all). The errors of checkPlan.
inline Result<val> foldFileValue(const Plan& plan, double stepDeg) {
  auto verdict = checkPlan(plan);
  if (!verdict.isOk()) return verdict.status();
  auto motion = motionValue(plan, stepDeg);
  val out = val::object();
  out.set("plan", planValue(plan));
  out.set("verdict", verdictValue(plan, verdict.value()));
  out.set("motion", motion.isOk() ? motion.value() : val::null());
  out.set("motionMessage", motion.isOk() ? std::string() : motion.status().message());
  return out;
}

}  // namespace popcard::wasm
