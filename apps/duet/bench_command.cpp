#include <unistd.h>

#include <algorithm>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "commands.hpp"
#include "duet/core/error.hpp"
#include "duet/io/paths.hpp"
#include "duet/io/scene_generator.hpp"
#include "duet/io/scene_io.hpp"
#include "duet/io/world.hpp"
#include "duet/planning/planner_factory.hpp"
#include "output.hpp"

namespace duet::cli {
namespace {

struct BenchOptions {
  std::vector<std::string> scenes;
  std::vector<std::string> planners = planning::plannerNames();
  int seeds = 5;
  std::vector<int> generated;  ///< object counts of generated scenes
  int per_size = 3;            ///< generated scenes per object count
  std::uint64_t generator_seed = 1;
  std::string layout = "dense";        ///< of generated scenes: io::parseLayout
  std::string objective = "removals";  ///< parseObjective
  std::optional<std::string> dispose;  ///< scene::parseDispose; none: each scene's
  bool csv = false, json = false;
  std::string output = "-";
};

/// One planning run.
struct Sample {
  bool solved = false;
  int removals = 0, steps = 0;
  double makespan = 0.0, wall_s = 0.0;
  std::array<task::ArmStats, kNumArms> arms{};
};

struct Case {
  std::string name;
  std::vector<scene::Scene> scenes;
};

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

/// Median over the samples of one (case, planner) of the quantity `f`.
template <class F>
double medianOf(const std::vector<Sample>& samples, F f) {
  std::vector<double> v;
  for (const auto& s : samples) v.push_back(f(s));
  return median(v);
}

class Progress {
 public:
  explicit Progress(int total) : total_(total), tty_(isatty(STDERR_FILENO)) {}
  void tick(const std::string& what) {
    ++done_;
    if (!tty_) return;
    const int width = 30, filled = total_ ? done_ * width / total_ : width;
    std::cerr << "\r[" << std::string(filled, '#') << std::string(width - filled, ' ') << "] "
              << done_ << "/" << total_ << " " << std::left << std::setw(36) << what << std::flush;
    if (done_ == total_) std::cerr << "\n";
  }

 private:
  int total_, done_ = 0;
  bool tty_;
};

std::vector<Case> buildCases(const BenchOptions& options) {
  std::vector<Case> cases;
  std::vector<std::string> scenes = options.scenes;
  if (scenes.empty() && options.generated.empty())
    scenes = {io::resolveDataPath("scenes/experiment1.yaml"),
              io::resolveDataPath("scenes/experiment2.yaml")};
  for (const auto& path : scenes) {
    scene::Scene scene = io::loadScene(path);
    cases.push_back({scene.name, {scene}});
  }
  for (int n : options.generated) {
    Case c{"generated-" + std::to_string(n), {}};
    for (int i = 0; i < options.per_size; ++i) {
      io::GeneratorSettings settings;
      settings.num_objects = n;
      settings.seed = options.generator_seed + static_cast<std::uint64_t>(i);
      settings.layout = io::parseLayout(options.layout);
      c.scenes.push_back(io::generateScene(settings));
    }
    cases.push_back(std::move(c));
  }
  return cases;
}

std::string fixed(double value, int digits) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << value;
  return s.str();
}

int runBench(const BenchOptions& options) {
  DUET_THROW_UNLESS(options.seeds >= 1, "bench: --seeds: expected at least 1");
  const std::vector<Case> cases = buildCases(options);
  int total = 0;
  for (const auto& c : cases)
    total += static_cast<int>(c.scenes.size() * options.planners.size()) * options.seeds;
  Progress progress(total);

  // results[case][planner] -> samples
  std::map<std::string, std::map<std::string, std::vector<Sample>>> results;
  for (const auto& c : cases) {
    for (const auto& scene : c.scenes) {
      for (const auto& planner : options.planners) {
        for (int seed = 1; seed <= options.seeds; ++seed) {
          const auto world = loadWorld(scene);
          const PlanRun run = planWorld(
              *world,
              PlanOptions{planning::parsePlannerKind(planner), static_cast<std::uint64_t>(seed),
                          false, std::nullopt, parseObjective(options.objective),
                          options.dispose ? std::optional(scene::parseDispose(*options.dispose))
                                          : std::nullopt});
          Sample s;
          s.solved = run.plan.status == task::PlanStatus::Solved;
          s.removals = run.plan.removals();
          s.steps = static_cast<int>(run.plan.steps.size());
          s.makespan = run.timed ? run.timed->makespan : 0.0;
          s.wall_s = run.wall_time_s;
          s.arms = run.plan.stats;
          results[c.name][planner].push_back(s);
          progress.tick(c.name + " " + planner + " seed " + std::to_string(seed));
        }
      }
    }
  }

  nlohmann::json rows = nlohmann::json::array();
  for (const auto& c : cases) {
    for (const auto& planner : options.planners) {
      const auto& samples = results[c.name][planner];
      int solved = 0;
      for (const auto& s : samples) solved += s.solved;
      for (int arm = 0; arm < kNumArms; ++arm) {
        nlohmann::json row;
        row["experiment"] = c.name;
        row["planner"] = planner;
        row["arm"] = armName(arm);
        row["runs"] = samples.size();
        row["solved"] = solved;
        row["paths"] = medianOf(samples, [arm](const Sample& s) {
          return static_cast<double>(s.arms[arm].paths_computed);
        });
        row["total_time_s"] =
            medianOf(samples, [arm](const Sample& s) { return s.arms[arm].total_time_s; });
        row["average_time_s"] =
            medianOf(samples, [arm](const Sample& s) { return s.arms[arm].averageTime(); });
        row["collision_checks"] = medianOf(samples, [arm](const Sample& s) {
          return static_cast<double>(s.arms[arm].collision_checks);
        });
        // Plan size and makespan over the solved runs only (an unsolved run has no plan).
        std::vector<Sample> solved_samples;
        for (const auto& s : samples)
          if (s.solved) solved_samples.push_back(s);
        row["removals"] =
            medianOf(solved_samples, [](const Sample& s) { return 1.0 * s.removals; });
        row["steps"] = medianOf(solved_samples, [](const Sample& s) { return 1.0 * s.steps; });
        row["makespan_s"] = medianOf(solved_samples, [](const Sample& s) { return s.makespan; });
        row["plan_wall_ms"] = medianOf(samples, [](const Sample& s) { return s.wall_s * 1e3; });
        rows.push_back(row);
      }
    }
  }

  std::ostringstream out;
  static const char* kColumns[] = {"experiment",       "planner",  "arm",          "runs",
                                   "solved",           "paths",    "total_time_s", "average_time_s",
                                   "collision_checks", "removals", "steps",        "makespan_s",
                                   "plan_wall_ms"};
  if (options.json) {
    out << rows.dump(2) << "\n";
  } else if (options.csv) {
    for (std::size_t i = 0; i < std::size(kColumns); ++i) out << (i ? "," : "") << kColumns[i];
    out << "\n";
    for (const auto& row : rows) {
      for (std::size_t i = 0; i < std::size(kColumns); ++i) {
        const auto& v = row[kColumns[i]];
        out << (i ? "," : "") << (v.is_string() ? v.get<std::string>() : v.dump());
      }
      out << "\n";
    }
  } else {
    out << std::left << std::setw(16) << "experiment" << std::setw(12) << "planner" << std::setw(5)
        << "arm" << std::setw(8) << "# paths" << std::setw(15) << "total time (s)" << std::setw(13)
        << "avg time (s)" << std::setw(10) << "removals" << std::setw(7) << "steps" << std::setw(14)
        << "makespan (s)" << std::setw(14) << "coll. checks" << std::setw(16) << "plan wall (ms)"
        << "solved\n";
    for (const auto& row : rows) {
      out << std::left << std::setw(16) << row["experiment"].get<std::string>() << std::setw(12)
          << row["planner"].get<std::string>() << std::setw(5) << row["arm"].get<std::string>()
          << std::setw(8) << fixed(row["paths"], 1) << std::setw(15)
          << fixed(row["total_time_s"], 6) << std::setw(13) << fixed(row["average_time_s"], 6)
          << std::setw(10) << fixed(row["removals"], 1) << std::setw(7) << fixed(row["steps"], 1)
          << std::setw(14) << fixed(row["makespan_s"], 2) << std::setw(14)
          << fixed(row["collision_checks"], 0) << std::setw(16) << fixed(row["plan_wall_ms"], 2)
          << row["solved"].get<int>() << "/" << row["runs"].get<int>() << "\n";
    }
    out << "(medians over " << options.seeds << " seed(s) per scene; paths and times per arm)\n";
    if (options.planners.size() == 2) {
      for (const auto& c : cases) {
        const double a = medianOf(results[c.name][options.planners[0]],
                                  [](const Sample& s) { return s.wall_s; });
        const double b = medianOf(results[c.name][options.planners[1]],
                                  [](const Sample& s) { return s.wall_s; });
        if (a > 0)
          out << c.name << ": " << options.planners[1] << " / " << options.planners[0]
              << " plan time = " << fixed(b / a, 1) << "x\n";
      }
    }
  }
  writeText(options.output, out.str());
  return kExitOk;
}

}  // namespace

void addBenchCommand(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<BenchOptions>();
  CLI::App* cmd = app.add_subcommand(
      "bench", "Run the planners on the shipped experiments and generated scenes (Table I)");
  cmd->add_option("--scenes", options->scenes, "scene files (default: the shipped experiments)");
  cmd->add_option("--planners", options->planners, "planners to compare")
      ->delimiter(',')
      ->check(CLI::IsMember(planning::plannerNames()));
  cmd->add_option("--seeds", options->seeds, "seeds per scene and planner");
  cmd->add_option("--generated", options->generated,
                  "object counts of generated scenes, e.g. 5,10,20")
      ->delimiter(',');
  cmd->add_option("--per-size", options->per_size, "generated scenes per object count");
  cmd->add_option("--generator-seed", options->generator_seed, "seed of the first generated scene");
  cmd->add_option("--layout", options->layout, "layout of generated scenes (see generate)")
      ->check(CLI::IsMember({"dense", "sparse"}));
  cmd->add_option("--objective", options->objective, "what plans are chosen for (see plan)")
      ->check(CLI::IsMember({"removals", "makespan"}));
  cmd->add_option("--dispose", options->dispose, "what removals do with objects (see plan)")
      ->check(CLI::IsMember({"drop", "relocate", "relocate,drop"}));
  auto* csv = cmd->add_flag("--csv", options->csv, "CSV output");
  cmd->add_flag("--json", options->json, "JSON output")->excludes(csv);
  cmd->add_option("-o,--output", options->output, "where to write (- for stdout)");
  cmd->callback([options, &exit_code] { exit_code = runBench(*options); });
}

}  // namespace duet::cli
