#include "duet/task/abstract_oracle.hpp"

#include "duet/core/error.hpp"

namespace duet::task {

AbstractOracle::AbstractOracle(AbstractProblem problem) : problem_(std::move(problem)) {
  DUET_THROW_UNLESS(problem_.paths.size() == problem_.objects.size(),
                    "abstract problem: paths and objects differ in size");
  DUET_THROW_UNLESS(problem_.objects.size() <= kMaxObjects,
                    "abstract problem: more than " + std::to_string(kMaxObjects) + " objects");
}

std::string AbstractOracle::objectName(ObjectId object) const {
  if (object < 0 || static_cast<std::size_t>(object) >= problem_.objects.size())
    return std::string("#").append(std::to_string(object));
  return problem_.objects[object];
}

planning::MotionResult AbstractOracle::query(const planning::MotionQuery& query) {
  DUET_THROW_UNLESS(query.object >= 0 && query.object < numObjects(),
                    "abstract oracle: object id " + std::to_string(query.object) + " out of range");
  DUET_THROW_UNLESS(query.arm >= 0 && query.arm < kNumArms,
                    "abstract oracle: arm " + std::to_string(query.arm) + " out of range");
  planning::MotionResult result;
  result.stats.paths_computed = 1;
  const auto& answer = problem_.paths[query.object][query.arm];
  if (!answer) {
    result.status = planning::MotionStatus::Unreachable;
    result.reason = "no path for " + armName(query.arm) + " in the problem";
    return result;
  }
  result.status = planning::MotionStatus::Found;
  result.blocking_set = *answer & ~query.gone;
  result.blocking_set.reset(query.object);
  return result;
}

}  // namespace duet::task
