// An abstract problem planned end to end (task graph, Algorithm 1, backtracking,
// taskDistribution; then the optimal search): each run returns a plan checkPlanSemantics
// accepts, or no_solution, or one duet::Error line.
#include <cstddef>
#include <cstdint>
#include <string>

#include "duet/io/problem_io.hpp"
#include "duet/task/abstract_oracle.hpp"
#include "duet/task/task_planner.hpp"
#include "fuzz_check.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  duet::io::AbstractProblem problem;
  try {
    problem = duet::io::parseProblem(text, "fuzz.yaml");
  } catch (const duet::Error& e) {
    duet::fuzz::requireOneLine("parseProblem", e.what());
    return 0;
  }
  const duet::task::TaskProblem task = duet::io::taskProblem(problem);
  for (const bool optimal : {false, true}) {
    duet::task::AbstractOracle oracle(problem);
    duet::task::TaskSettings settings;
    settings.optimal = optimal;
    try {
      const duet::task::Plan plan = duet::task::planTasks(oracle, task, settings);
      if (plan.status == duet::task::PlanStatus::Solved) {
        if (const auto violation = duet::task::checkPlanSemantics(plan, task))
          duet::fuzz::finding(optimal ? "optimal plan" : "plan", *violation);
      } else if (plan.reason.empty()) {
        duet::fuzz::finding(optimal ? "optimal plan" : "plan", "no_solution without a reason");
      }
    } catch (const duet::Error& e) {
      duet::fuzz::requireOneLine("planTasks", e.what());
    }
  }
  return 0;
}
