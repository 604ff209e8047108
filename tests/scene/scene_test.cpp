#include "duet/scene/scene.hpp"

#include <gtest/gtest.h>

namespace duet::scene {
namespace {

TEST(Scene, ObjectIndexAndIsTarget) {
  Scene s;
  for (const char* id : {"O1", "post", "O3"}) {
    Object o;
    o.id = id;
    s.objects.push_back(o);
  }
  s.targets = {2};
  EXPECT_EQ(s.objectIndex("O1"), 0);
  EXPECT_EQ(s.objectIndex("O3"), 2);
  EXPECT_EQ(s.objectIndex("O2"), -1);
  EXPECT_EQ(s.objectIndex(""), -1);
  EXPECT_TRUE(s.isTarget(2));
  EXPECT_FALSE(s.isTarget(0));
  EXPECT_FALSE(s.isTarget(-1));
}

}  // namespace
}  // namespace duet::scene
