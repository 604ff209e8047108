#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <type_traits>
#include <variant>

#include "commands.hpp"
#include "settings_flags.hpp"

namespace duet::cli {

void PlannerSettingFlags::add(CLI::App& command) {
  for (const planning::SettingField& field : planning::plannerSettingFields()) {
    std::string help =
        std::string(field.description) + " (default " + planning::settingValue(field);
    if (field.robot_key) help += ", or the robot file's " + std::string(field.name);
    help += ")";
    std::visit(
        [&](auto member) {
          using T = std::remove_reference_t<decltype(planning::PlannerSettings{}.*member)>;
          auto held = std::make_shared<std::optional<T>>();
          CLI::Option* option = command.add_option(planning::settingFlag(field), *held, help);
          if constexpr (!std::is_same_v<T, bool>)
            option->check(CLI::Range(static_cast<T>(field.min), static_cast<T>(field.max)));
          appliers_.push_back([held, member](planning::PlannerSettings& settings) {
            if (*held) settings.*member = **held;
          });
        },
        field.member);
  }
}

void PlannerSettingFlags::apply(planning::PlannerSettings& settings) const {
  for (const auto& apply_one : appliers_) apply_one(settings);
}

void addSettingsCommand(CLI::App& app, int& exit_code) {
  auto markdown = std::make_shared<bool>(false);
  CLI::App* cmd = app.add_subcommand(
      "settings", "List the planner settings that duet plan's flags set (default, range, meaning)");
  cmd->add_flag("--markdown", *markdown, "as the table in docs/formats.md");
  cmd->callback([markdown, &exit_code] {
    if (*markdown) {
      std::cout << planning::plannerSettingsMarkdown();
    } else {
      for (const planning::SettingField& f : planning::plannerSettingFields())
        std::cout << planning::settingFlag(f) << " " << planning::settingValue(f) << " "
                  << planning::settingRange(f) << ": " << f.description << "\n";
    }
    exit_code = kExitOk;
  });
}

}  // namespace duet::cli
