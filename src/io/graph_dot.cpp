#include "duet/io/graph_dot.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "duet/core/error.hpp"
#include "duet/task/task_graph.hpp"

extern char** environ;

namespace duet::io {
namespace {

std::string escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if (c == '\n') {
      out += "\\n";
      continue;
    }
    out += c;
  }
  return out;
}

std::string nodeName(const std::vector<std::string>& names, ObjectId id) {
  if (id >= 0 && static_cast<std::size_t>(id) < names.size()) return names[id];
  return std::string("#").append(std::to_string(id));
}

struct Chosen {
  ArmId arm = 0;
  planning::ActionKind kind = planning::ActionKind::Remove;
  std::size_t step = 0;
};

}  // namespace

std::string taskGraphToDot(const task::Plan& plan, const std::vector<std::string>& names) {
  std::map<ObjectId, Chosen> chosen;
  for (std::size_t s = 0; s < plan.steps.size(); ++s)
    for (const auto& action : plan.steps[s].actions)
      if (action) chosen[action->object] = Chosen{action->arm, action->kind, s + 1};
  std::map<ObjectId, bool> present;
  for (const auto& node : plan.graph) present[node.object] = true;

  std::ostringstream dot;
  dot << "digraph task_graph {\n"
      << "  rankdir=TB;\n"
      << "  node [shape=box, style=\"rounded,filled\", fontname=\"Helvetica\", fontsize=11];\n"
      << "  edge [fontname=\"Helvetica\", fontsize=9];\n";
  for (const auto& node : plan.graph) {
    std::string label = nodeName(names, node.object) + "\n<";
    for (int r = 0; r < kNumArms; ++r) {
      if (r) label += ", ";
      label += task::stateLetter(node.state[r]);
    }
    label += ">";
    auto c = chosen.find(node.object);
    if (c != chosen.end())
      label += std::string("\n") +
               (c->second.kind == planning::ActionKind::Grasp ? "grasp " : "remove ") +
               armName(c->second.arm) + " @" + std::to_string(c->second.step);
    dot << "  n" << node.object << " [label=\"" << escape(label) << "\"";
    if (node.is_target)
      dot << ", fillcolor=\"palegreen\", peripheries=2";
    else
      dot << ", fillcolor=\"lightblue\"";
    if (c != chosen.end()) dot << ", color=\"red\", penwidth=3";
    dot << "];\n";
  }
  for (const auto& node : plan.graph) {
    for (int r = 0; r < kNumArms; ++r) {
      const bool live = node.state[r] == task::RobotState::Blocked;
      const bool loop = node.state[r] == task::RobotState::Null && node.blocking_set[r].any();
      if (!live && !loop) continue;
      std::vector<ObjectId> children;
      for (ObjectId child : members(node.blocking_set[r]))
        if (present.count(child)) children.push_back(child);
      if (children.empty()) continue;
      auto c = chosen.find(node.object);
      const bool used = c != chosen.end() && c->second.arm == r;
      std::string style;
      if (loop)
        style = ", style=dashed, color=\"grey50\", fontcolor=\"grey50\"";
      else if (used)
        style = ", color=\"red\", penwidth=2.5";
      const bool by_loop = node.null_reason[r].rfind("loop", 0) == 0;
      const std::string arm = armName(r) + (loop ? (by_loop ? " loop" : " N") : "");
      if (node.blocking_set[r].count() == 1) {
        dot << "  n" << node.object << " -> n" << children[0] << " [label=\"" << arm << "\""
            << style << "];\n";
        continue;
      }
      const std::string junction = "and" + std::to_string(node.object) + "_" + armName(r);
      dot << "  " << junction << " [shape=circle, style=solid, label=\"AND\", fontsize=7, "
          << "width=0.3, height=0.3, fixedsize=true" << (loop ? ", color=\"grey50\"" : "")
          << "];\n";
      dot << "  n" << node.object << " -> " << junction << " [label=\"" << arm
          << "\", arrowhead=none" << style << "];\n";
      for (ObjectId child : children)
        dot << "  " << junction << " -> n" << child << " ["
            << (style.empty() ? "" : style.substr(2)) << "];\n";
    }
  }
  dot << "}\n";
  return dot.str();
}

namespace {

/// A file removed when the guard goes out of scope.
struct TempFile {
  std::string path;
  int fd = -1;
  explicit TempFile(const std::string& stem) {
    std::string pattern = (std::filesystem::temp_directory_path() / (stem + "-XXXXXX")).string();
    std::vector<char> buffer(pattern.begin(), pattern.end());
    buffer.push_back('\0');
    fd = ::mkstemp(buffer.data());
    if (fd < 0)
      throw Error("renderSvg: cannot create a temporary file: " +
                  std::string(std::strerror(errno)));
    path = buffer.data();
  }
  ~TempFile() {
    if (fd >= 0) ::close(fd);
    ::unlink(path.c_str());
  }
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;
};

}  // namespace

void renderSvg(const std::string& dot_text, const std::string& out_path) {
  TempFile input("duet-graph");
  {
    std::size_t written = 0;
    while (written < dot_text.size()) {
      const ssize_t n = ::write(input.fd, dot_text.data() + written, dot_text.size() - written);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0)
        throw Error("renderSvg: cannot write a temporary file: " +
                    std::string(std::strerror(errno)));
      written += static_cast<std::size_t>(n);
    }
  }
  TempFile errors("duet-dot-err");
  const int out_fd = ::open(out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (out_fd < 0)
    throw Error(out_path + ": expected a writable SVG path, got " + std::strerror(errno));

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, out_fd, STDOUT_FILENO);
  posix_spawn_file_actions_adddup2(&actions, errors.fd, STDERR_FILENO);
  std::string arg0 = "dot", arg1 = "-Tsvg", arg2 = input.path;
  char* argv[] = {arg0.data(), arg1.data(), arg2.data(), nullptr};
  pid_t pid = 0;
  const int spawn_error = ::posix_spawnp(&pid, "dot", &actions, nullptr, argv, environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(out_fd);
  auto fail = [&](const std::string& why) {
    std::error_code ec;
    std::filesystem::remove(out_path, ec);
    throw Error("renderSvg: " + why);
  };
  if (spawn_error != 0)
    fail("cannot run Graphviz 'dot' (install the graphviz package): " +
         std::string(std::strerror(spawn_error)));
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) fail("waiting for Graphviz 'dot': " + std::string(std::strerror(errno)));
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::ifstream err(errors.path);
    std::string first_line;
    std::getline(err, first_line);
    fail("Graphviz 'dot' failed (" +
         (WIFEXITED(status) ? "exit " + std::to_string(WEXITSTATUS(status))
                            : std::string("killed")) +
         ")" + (first_line.empty() ? "" : ": " + first_line));
  }
}

}  // namespace duet::io
