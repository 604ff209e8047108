#pragma once

#include <array>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "duet/planning/motion_planner.hpp"

namespace duet::task {

/// A robot's state at a node of the manipulation task graph (paper IV-A).
enum class RobotState {
  Empty,    ///< no path computed yet
  Null,     ///< cannot reach the object, or using the arc would create a loop
  Free,     ///< a path with an empty blocking set
  Blocked,  ///< a path whose blocking set is not empty
};

/// One node of the manipulation task graph G (paper IV-A, Fig. 1(a)), as plain data.
struct GraphNode {
  ObjectId object = -1;                           ///< the node's id: the object it represents
  std::vector<ObjectId> roots;                    ///< root id(s): the targets it serves
  std::map<ObjectId, int> root_cost;              ///< per root: objects to remove up to the root
  std::array<int, kNumArms> local_cost{};         ///< per robot: its siblings under the same arc
  std::array<RobotState, kNumArms> state{};       ///< per robot
  std::array<ObjectSet, kNumArms> blocking_set;   ///< per robot: SO_ij (children of the arc)
  std::array<std::string, kNumArms> null_reason;  ///< why Null ("unreachable", "loop via O2")
  std::vector<ObjectId> parents;                  ///< nodes whose blocking set holds this one
  bool is_target = false;                         ///< a root of G (a target object)
};

/// What the motion planner said about one (object, arm) pair, as the graph records it.
struct ArcAnswer {
  bool reachable = false;  ///< false: the paper's Null (unreachable, or not the assigned arm)
  ObjectSet blocking_set;  ///< SO(arm, object) when reachable
  std::string reason;      ///< why not reachable ("unreachable", "assigned to R1")
  std::shared_ptr<const planning::ActionPath> path;  ///< null for the abstract oracle
  bool proven = true;                                ///< the answer is exact (MotionResult::proven)
};

/// The manipulation task graph G of the paper (IV-A), an AND/OR graph over objects.
///
/// A node per object; the arc of robot r from node O goes to every object of SO(r, O): a
/// single object is an OR arc (robots are alternatives), several objects form an AND arc (all
/// must go). Targets are the roots. Derived properties, recomputed after every change:
/// - parents: nodes with a live (Blocked) arc holding the node;
/// - roots / root_cost: the targets that reach the node through live arcs, and per root the
///   fewest objects on the arcs of a chain from the root down to the node (the sum of the arc
///   sizes along the chain: the paper's "obstacles to remove to reach the root");
/// - local_cost[r]: the node's siblings under the robot-r arcs of its parents (min over parents).
///
/// Loop detection (IV-C): when the arc of robot r from O holds an object that is already an
/// ancestor of O (or O itself), the arc is Null ("loop via X") and none of its objects become
/// children. Hence the live arcs always form a DAG. Null propagation: a node that is Null for
/// every robot makes each live parent arc holding it Null ("needs X, which no arm can take"),
/// recursively up the branch.
class ManipulationTaskGraph {
 public:
  /// Names objects in null reasons ("loop via O2"); the default gives "#<id>".
  using NameFn = std::function<std::string(ObjectId)>;
  /// G with the targets as roots (unexplored: state Empty for every robot).
  explicit ManipulationTaskGraph(const std::vector<ObjectId>& targets, NameFn name = {});

  bool contains(ObjectId object) const { return index_.count(object) > 0; }
  /// A node not reached by any arc (used by the exact search to show every queried object).
  void addNode(ObjectId object);
  /// Records the planner's answers for a node (it must exist and be unexplored) and expands G:
  /// new children, loop detection, Null propagation, derived properties.
  void expand(ObjectId object, const std::array<ArcAnswer, kNumArms>& answers);

  /// The unexplored node (all states Empty) serving `root` with the least root cost, ties by
  /// the smallest ObjectId; nullopt when none is left.
  std::optional<ObjectId> nextUnexplored(ObjectId root) const;

  const GraphNode& node(ObjectId object) const;
  bool explored(ObjectId object) const;
  /// Node `object` is dead: explored and Null for every robot.
  bool dead(ObjectId object) const;
  /// The raw answer recorded for (object, arm) (before loop detection made it Null).
  const ArcAnswer& answer(ObjectId object, ArmId arm) const;
  /// True when `ancestor` reaches `object` through live arcs (or is `object`).
  bool reaches(ObjectId ancestor, ObjectId object) const;
  const std::vector<ObjectId>& targets() const { return targets_; }
  /// Objects in the order they entered G.
  std::vector<ObjectId> objects() const;

  /// G as plain data for the plan (insertion order).
  std::vector<GraphNode> nodes() const;

 private:
  struct Entry {
    GraphNode node;
    bool explored = false;
    std::array<ArcAnswer, kNumArms> answers;
  };
  Entry& entry(ObjectId object);
  const Entry& entry(ObjectId object) const;
  void propagateNull();
  void recompute();

  std::vector<ObjectId> targets_;
  NameFn name_;
  std::vector<Entry> entries_;
  std::map<ObjectId, std::size_t> index_;
};

/// Short name of a robot state as in the paper's figures: "E" (Empty), "N", "F", "B".
const char* stateLetter(RobotState state);

}  // namespace duet::task
