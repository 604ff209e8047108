#include "duet/task/plan.hpp"

namespace duet::task {

int Plan::removals() const {
  int n = 0;
  for (const auto& step : steps)
    for (const auto& action : step.actions)
      if (action && action->kind == ActionKind::Remove) ++n;
  return n;
}

}  // namespace duet::task
