#include <iostream>
#include <memory>

#include "commands.hpp"
#include "duet/io/scene_generator.hpp"
#include "duet/io/scene_io.hpp"
#include "output.hpp"

namespace duet::cli {

void addGenerateCommand(CLI::App& app, int& exit_code) {
  auto settings = std::make_shared<io::GeneratorSettings>();
  auto out = std::make_shared<std::string>("-");
  CLI::App* cmd = app.add_subcommand(
      "generate", "Write a random, reachable, non-overlapping clutter scene with two targets");
  cmd->add_option("--objects", settings->num_objects, "removable objects, targets included")
      ->check(CLI::Range(2, static_cast<int>(kMaxObjects)));
  cmd->add_option("--seed", settings->seed, "random seed");
  auto layout = std::make_shared<std::string>("dense");
  cmd->add_option("--layout", *layout,
                  "dense: all in the reachable region (default); sparse: targets apart, at most "
                  "3 blockers each, the rest scattered over the table")
      ->check(CLI::IsMember({"dense", "sparse"}));
  cmd->add_option("-o,--output", *out, "scene file to write (- for stdout)");
  cmd->callback([settings, layout, out, &exit_code] {
    settings->layout = io::parseLayout(*layout);
    const scene::Scene scene = io::generateScene(*settings);
    writeText(*out, io::writeScene(scene));
    exit_code = kExitOk;
  });
}

}  // namespace duet::cli
