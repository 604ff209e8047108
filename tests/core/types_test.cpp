#include <gtest/gtest.h>

#include "duet/core/types.hpp"

namespace duet {
namespace {

TEST(ObjectSet, MembersAreListedInIncreasingOrder) {
  ObjectSet s;
  s.set(5);
  s.set(2);
  s.set(100);
  EXPECT_EQ(members(s), (std::vector<ObjectId>{2, 5, 100}));
  EXPECT_TRUE(members(ObjectSet{}).empty());
}

TEST(ObjectSet, SubsetMatchesDefinition) {
  ObjectSet a, b;
  a.set(1);
  b.set(1);
  b.set(3);
  EXPECT_TRUE(isSubset(a, b));
  EXPECT_FALSE(isSubset(b, a));
  EXPECT_TRUE(isSubset(ObjectSet{}, a));
}

}  // namespace
}  // namespace duet
