#include <chrono>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

#include "commands.hpp"
#include "duet/core/error.hpp"
#include "duet/io/problem_io.hpp"
#include "duet/io/world.hpp"
#include "duet/planning/planner_factory.hpp"
#include "duet/planning/planner_settings.hpp"
#include "duet/task/abstract_oracle.hpp"
#include "duet/task/task_planner.hpp"
#include "output.hpp"
#include "settings_flags.hpp"
#include "view_output.hpp"

namespace duet::cli {
namespace {

struct PlanCommandOptions {
  std::string file;
  std::string planner = "mcr";
  std::optional<std::uint64_t> seed;
  bool optimal = false;
  std::string objective = "removals";
  std::optional<std::string> dispose;
  PlannerSettingFlags planner_settings;
  OutputOptions output;
  std::string html_out;
  bool quiet = false;
  io::XacroArgs xacro_args;
};

int runPlan(const PlanCommandOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  if (isAbstractProblemFile(options.file)) {
    DUET_THROW_UNLESS(
        options.html_out.empty(),
        options.file + ": --html: expected a geometric scene, got an abstract problem");
    const io::AbstractProblem problem = io::loadProblem(options.file);
    if (!problem.implicit.empty()) {
      std::string names;
      for (ObjectId o : problem.implicit)
        names += (names.empty() ? "" : ", ") + problem.objects.at(o);
      std::cerr << "duet: " << options.file << ": " << names
                << (problem.implicit.size() == 1 ? " has" : " have")
                << " no paths entry: unreachable by every robot\n";
    }
    task::AbstractOracle oracle(problem);
    task::TaskSettings settings;
    settings.optimal = options.optimal;
    const task::Plan plan = task::planTasks(oracle, io::taskProblem(problem), settings);
    const double wall = secondsSince(t0);
    PlanReport report{plan, nullptr, problem.objects, wall};
    std::ostream& table = options.output.json_out == "-" ? std::cerr : std::cout;
    if (!options.quiet) printPlan(table, report);
    writeOutputs(report, nullptr, options.output);
    return finish(plan);
  }

  const auto world = loadWorld(options.file, options.xacro_args);
  for (const std::string& warning : world->robot.warnings)
    std::cerr << "duet: warning: " << warning << "\n";
  Settings settings = world->settings(PlanOptions{
      planning::parsePlannerKind(options.planner),
      options.seed,
      options.optimal,
      {},
      parseObjective(options.objective),
      options.dispose ? std::optional(scene::parseDispose(*options.dispose)) : std::nullopt});
  options.planner_settings.apply(settings.planner);
  const PlanRun run = planWorld(*world, settings);
  PlanReport report{run.plan, run.timed ? &*run.timed : nullptr, world->objectNames(),
                    secondsSince(t0)};
  std::ostream& table = options.output.json_out == "-" ? std::cerr : std::cout;
  if (!options.quiet) printPlan(table, report);
  writeOutputs(report, &world->robot, options.output);
  if (!options.html_out.empty()) writePlayerHtml(*world, report, options.html_out);
  return finish(run.plan);
}

}  // namespace

void addPlanCommand(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<PlanCommandOptions>();
  CLI::App* cmd = app.add_subcommand(
      "plan",
      "Plan a geometric scene or an abstract problem (exit 0 solved, 1 no solution, 2 bad input)");
  cmd->add_option("file", options->file, "scene or abstract problem (YAML)")->required();
  cmd->add_option("--planner", options->planner, "motion planner")
      ->check(CLI::IsMember(planning::plannerNames()));
  cmd->add_option("--seed", options->seed, "seed (overrides the scene's)");
  cmd->add_flag("--optimal", options->optimal, "fewest actions, then fewest steps (exact search)");
  cmd->add_option("--objective", options->objective,
                  "removals: the paper's plan, step by step; makespan: the plan whose schedule "
                  "without the steps' lockstep ends first (each arm runs its own actions)")
      ->check(CLI::IsMember({"removals", "makespan"}))
      ->default_val("removals");
  cmd->add_option("--dispose", options->dispose,
                  "drop: removed objects leave the table at the arm's drop; relocate: each is set "
                  "down on the table (scene key place_regions); relocate,drop: drop those without "
                  "a place (default: the scene's dispose, else drop)")
      ->check(CLI::IsMember({"drop", "relocate", "relocate,drop"}));
  options->planner_settings.add(*cmd);
  addXacroArgOption(*cmd, options->xacro_args);
  cmd->add_option("--json", options->output.json_out, "write the plan JSON (- for stdout)");
  cmd->add_option("--ros-trajectory", options->output.trajectory_out,
                  "write each arm's whole trajectory as ROS JointTrajectory JSON (- for stdout)");
  cmd->add_option("--dot", options->output.dot_out, "write the task graph as Graphviz DOT");
  cmd->add_option("--svg", options->output.svg_out, "render the task graph as SVG");
  cmd->add_option("--html", options->html_out, "write the plan's HTML player (see duet view)");
  cmd->add_flag("--wall-times", options->output.wall_times,
                "put wall-clock statistics in the JSON (then it differs from run to run)");
  cmd->add_flag("-q,--quiet", options->quiet, "no table on stdout");
  cmd->callback([options, &exit_code] { exit_code = runPlan(*options); });
}

}  // namespace duet::cli
