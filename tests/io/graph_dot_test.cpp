#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "duet/core/error.hpp"
#include "duet/io/graph_dot.hpp"
#include "duet/io/problem_io.hpp"
#include "duet/task/abstract_oracle.hpp"
#include "duet/task/task_planner.hpp"

namespace duet::io {
namespace {

struct Drawn {
  AbstractProblem problem;
  task::Plan plan;
  std::string dot;
};

Drawn draw(const std::string& name) {
  Drawn d{loadProblem(std::string(DUET_DATA_DIR) + "/problems/" + name + ".yaml"), {}, {}};
  task::AbstractOracle oracle(d.problem);
  d.plan = task::planTasks(oracle, d.problem.taskProblem());
  d.dot = taskGraphToDot(d.plan, d.problem.objects);
  return d;
}

std::string lineWith(const std::string& text, const std::string& needle) {
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
    if (line.find(needle) != std::string::npos) return line;
  return "";
}

TEST(GraphDot, Fig1ShowsStatesArcsAndChosenActions) {
  const Drawn d = draw("fig1");
  ASSERT_EQ(d.plan.status, task::PlanStatus::Solved);
  const std::string& dot = d.dot;
  EXPECT_EQ(dot.rfind("digraph task_graph {", 0), 0u);
  // Node labels: name and <R1, R2> state pair, plus the chosen action.
  const std::string o1 = lineWith(dot, "  n0 [");
  EXPECT_NE(o1.find("label=\"O1\\n<B, B>\\ngrasp R1 @2\""), std::string::npos) << o1;
  EXPECT_NE(o1.find("peripheries=2"), std::string::npos);  // a target
  EXPECT_NE(o1.find("color=\"red\""), std::string::npos);  // acted on
  const std::string o4 = lineWith(dot, "  n2 [");
  EXPECT_NE(o4.find("O4\\n<F, F>\\nremove R1 @1"), std::string::npos) << o4;
  EXPECT_EQ(o4.find("peripheries"), std::string::npos);
  EXPECT_NE(lineWith(dot, "  n3 [").find("O5\\n<E, E>\""), std::string::npos);
  // OR arc O1 -R1-> O4 (chosen: red), AND arc O1 -R2-> {O5, O7} through a junction.
  EXPECT_NE(lineWith(dot, "n0 -> n2 [").find("label=\"R1\", color=\"red\""), std::string::npos);
  EXPECT_NE(lineWith(dot, "n0 -> and0_R2").find("label=\"R2\""), std::string::npos);
  EXPECT_NE(lineWith(dot, "and0_R2 [").find("label=\"AND\""), std::string::npos);
  EXPECT_FALSE(lineWith(dot, "and0_R2 -> n3").empty());
  EXPECT_FALSE(lineWith(dot, "and0_R2 -> n5").empty());
  EXPECT_NE(lineWith(dot, "n1 -> n2 [").find("label=\"R2\", color=\"red\""), std::string::npos);
  // Deterministic.
  EXPECT_EQ(draw("fig1").dot, dot);
}

TEST(GraphDot, LoopArcsAreDashed) {
  const Drawn d = draw("experiment1");
  const std::string arc = lineWith(d.dot, "n1 -> n0 [");  // O2 -R2-> O1: a loop
  EXPECT_NE(arc.find("R2 loop"), std::string::npos) << d.dot;
  EXPECT_NE(arc.find("dashed"), std::string::npos);
}

TEST(GraphDot, SvgIsRenderedAndWellFormed) {
  const Drawn d = draw("experiment1");
  const auto out = std::filesystem::temp_directory_path() / "duet_graph_dot_test.svg";
  renderSvg(d.dot, out.string());
  std::ifstream in(out);
  std::stringstream text;
  text << in.rdbuf();
  const std::string svg = text.str();
  std::filesystem::remove(out);
  ASSERT_FALSE(svg.empty());
  EXPECT_TRUE(svg.rfind("<?xml", 0) == 0 || svg.rfind("<svg", 0) == 0);
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
  EXPECT_NE(svg.find(">O7<"), std::string::npos);  // node text
  // Crude well-formedness: every element opened is closed, in order.
  std::vector<std::string> stack;
  for (std::size_t i = svg.find('<'); i != std::string::npos; i = svg.find('<', i + 1)) {
    if (svg.compare(i, 2, "<?") == 0 || svg.compare(i, 2, "<!") == 0) continue;
    const std::size_t end = svg.find('>', i);
    ASSERT_NE(end, std::string::npos);
    const bool closing = svg[i + 1] == '/';
    const bool self = svg[end - 1] == '/';
    const std::size_t name_start = i + (closing ? 2 : 1);
    const std::size_t name_end = svg.find_first_of(" \t\n/>", name_start);
    const std::string name = svg.substr(name_start, name_end - name_start);
    if (closing) {
      ASSERT_FALSE(stack.empty()) << name;
      ASSERT_EQ(stack.back(), name);
      stack.pop_back();
    } else if (!self) {
      stack.push_back(name);
    }
  }
  EXPECT_TRUE(stack.empty());
}

TEST(GraphDot, BadDotIsAnError) {
  const auto out = std::filesystem::temp_directory_path() / "duet_graph_dot_bad.svg";
  EXPECT_THROW(renderSvg("digraph { this is not dot", out.string()), Error);
  EXPECT_FALSE(std::filesystem::exists(out));
  EXPECT_THROW(renderSvg("digraph {}", "/nonexistent-dir/x.svg"), Error);
  // A name with shell metacharacters is only a file name.
  const auto odd = std::filesystem::temp_directory_path() / "duet; echo hacked > x.svg";
  renderSvg("digraph { a -> b }", odd.string());
  EXPECT_TRUE(std::filesystem::exists(odd));
  std::filesystem::remove(odd);
}

}  // namespace
}  // namespace duet::io
