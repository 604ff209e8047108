#include "posing.hpp"

#include "duet/core/error.hpp"
#include "duet/robot/kinematics.hpp"

namespace duet::collision::detail {

Query::Query(const CollisionModel& model, CollisionContext& context)
    : m(model.data()), c(context.data()), fcl{m.request, c.result, m.distance_request, c.distance} {
  DUET_THROW_UNLESS(&context.model() == &model,
                    "collision world: the context was made for another collision model");
}

void checkArm(ArmId arm) {
  DUET_THROW_UNLESS(arm >= 0 && arm < kNumArms, "collision world: no arm " + std::to_string(arm));
}

void Query::pose(const robot::ArmModel& model, ArmId arm, const JointVector& q,
                 const Attachment* attached) {
  ArmState& d = select(arm, attached != nullptr);
  const ArmBodies& k = *d.model;
  DUET_THROW_UNLESS(q.size() == model.dof(), "collision world: arm " + model.name + ": expected " +
                                                 std::to_string(model.dof()) +
                                                 " joint values, got " + std::to_string(q.size()));
  robot::jointFrames(model, q.data(), d.joint_frames.data());
  d.box = Aabb{};
  for (auto& g : d.group_box) g = Aabb{};
  for (std::size_t i = 0; i < d.bodies.size(); ++i) {
    Body& body = d.bodies[i];  // its link is a joint index here, its origin joint <- shape
    body.placeOn(body.geo->link < 0 ? k.base_pose
                                    : d.joint_frames[static_cast<std::size_t>(body.geo->link)]);
    d.group_box[static_cast<std::size_t>(k.group_of[i])].extend(body.box);
  }
  for (const auto& g : d.group_box) d.box.extend(g);
  d.carried = nullptr;
  d.lifted = nullptr;
  d.carried_id = -1;
  if (attached) {
    DUET_THROW_UNLESS(
        attached->object >= 0 && attached->object < static_cast<int>(m.removable.size()),
        "collision world: attached object " + std::to_string(attached->object) +
            " is not a removable object of the scene");
    const auto o = static_cast<std::size_t>(attached->object);
    d.carried_slot.geo = &m.carried[o];
    d.carried = &d.carried_slot;
    d.carried_id = attached->object;
    const Pose world_T_tcp =
        (k.tip_joint < 0 ? k.base_pose : d.joint_frames[static_cast<std::size_t>(k.tip_joint)]) *
        k.joint_T_tcp;
    d.carried->place(world_T_tcp * attached->tcp_T_object);
    d.box.extend(d.carried->box);
    if (attached->lifting) {
      d.lifted_slot.geo = &m.lifted[o];
      d.lifted = &d.lifted_slot;
      d.lifted->place(world_T_tcp * attached->tcp_T_object);
    }
  }
}

}  // namespace duet::collision::detail
