// Self-collision pairs from a sampled check (always in collision: skipped; never: recorded),
// cached on disk and recomputed when the entry is stale or corrupt; and from an SRDF's
// disable_collisions.

#include "duet/collision/self_collision_sampling.hpp"

#include <gtest/gtest.h>

#include <cstdlib>

#include "robot/cell_files.hpp"

namespace duet::robot {
namespace {

namespace fs = std::filesystem;
using test::writeCellFile;

/// The test's own cache directory, made XDG_CACHE_HOME (and emptied).
fs::path freshCache() {
  const fs::path cache = test::cellDir() / "sampling_cache";
  fs::remove_all(cache);
  ::setenv("XDG_CACHE_HOME", cache.c_str(), 1);
  return cache;
}

std::string data(const std::string& relative) { return io::resolveDataPath(relative); }

/// dual_ur5 with a ball of radius `radius` fixed on R1's flange (part prefix B_) and `extra`
/// top-level keys.
std::string ballCell(double radius, const std::string& extra) {
  const std::string ball =
      writeCellFile("ball.urdf",
                    "<robot name='ball'><link name='ball'><collision name='ball'><geometry>"
                    "<sphere radius='" +
                        std::to_string(radius) + "'/></geometry></collision></link></robot>");
  const std::string yaml = test::readText(data("robots/dual_ur5.yaml"));
  return "urdf: " + data("robots/dual_ur5.urdf") + "\nparts:\n  - {urdf: " + ball +
         ", prefix: B_, parent: R1_flange}\n" + extra + yaml.substr(yaml.find("arms:"));
}

int bodyIndex(const ArmModel& arm, const std::string& name) {
  for (std::size_t i = 0; i < arm.bodies.size(); ++i)
    if (arm.bodies[i].name == name) return static_cast<int>(i);
  return -1;
}

bool paired(const ArmModel& arm, const std::string& a, const std::string& b) {
  const int x = bodyIndex(arm, a), y = bodyIndex(arm, b);
  for (const auto& [i, j] : arm.self_pairs)
    if ((i == x && j == y) || (i == y && j == x)) return true;
  return false;
}

TEST(SelfCollisionSampling, AlwaysPairsAreSkippedNeverPairsKept) {
  freshCache();
  // A 0.2 m ball on the flange holds wrist 2's capsule (every point within d6 + 0.05 + 0.04 =
  // 0.17 m of the flange) in every configuration; the base is never near it in reach.
  const auto plain = io::loadRobot(writeCellFile("ball.yaml", ballCell(0.2, "")));
  const auto sampled = io::loadRobot(writeCellFile(
      "ball_sampled.yaml", ballCell(0.2, "self_collision_sampling: {samples: 300}\n")));
  const ArmModel& arm = plain.arms[0];
  ASSERT_TRUE(paired(arm, "B_ball", "R1_wrist_2_capsule"));
  EXPECT_FALSE(paired(sampled.arms[0], "B_ball", "R1_wrist_2_capsule"));

  // The sampler's own answer on the unsampled arm: the removed pairs are exactly the always
  // ones, deterministic for a seed.
  collision::SelfCollisionSamplingSettings settings;
  settings.samples = 300;
  const auto result = collision::sampleSelfCollisions(arm, settings);
  EXPECT_EQ(result.hits, collision::sampleSelfCollisions(arm, settings).hits);
  EXPECT_EQ(sampled.arms[0].self_pairs, collision::pairsToCheck(arm, settings, result));
  EXPECT_EQ(sampled.arms[0].self_pairs.size() + result.always.size(), arm.self_pairs.size());
  for (const auto& [a, b] : result.always)
    EXPECT_TRUE(arm.bodies[static_cast<std::size_t>(a)].name == "B_ball" ||
                arm.bodies[static_cast<std::size_t>(b)].name == "B_ball");
  EXPECT_FALSE(result.never.empty());  // e.g. the base and the palm
  // R2 has no ball: nothing always in collision, nothing skipped.
  EXPECT_EQ(sampled.arms[1].self_pairs, plain.arms[1].self_pairs);
  // skip_never drops the never pairs too.
  const auto skipping = io::loadRobot(
      writeCellFile("ball_never.yaml",
                    ballCell(0.2, "self_collision_sampling: {samples: 300, skip_never: true}\n")));
  EXPECT_EQ(skipping.arms[0].self_pairs.size(),
            arm.self_pairs.size() - result.always.size() - result.never.size());
}

TEST(SelfCollisionSampling, ThresholdAndSettings) {
  freshCache();
  const auto plain = io::loadRobot(writeCellFile("ball_small.yaml", ballCell(0.12, "")));
  collision::SelfCollisionSamplingSettings settings;
  settings.samples = 200;
  auto result = collision::sampleSelfCollisions(plain.arms[0], settings);
  for (std::size_t p = 0; p < result.hits.size(); ++p) {
    EXPECT_GE(result.hits[p], 0);
    EXPECT_LE(result.hits[p], 200);
  }
  settings.always_fraction = 0.5;
  collision::classifySampledPairs(plain.arms[0], settings, result);
  for (const auto& pair : result.always) {
    const auto at =
        std::find(plain.arms[0].self_pairs.begin(), plain.arms[0].self_pairs.end(), pair);
    EXPECT_GE(result.hits[static_cast<std::size_t>(at - plain.arms[0].self_pairs.begin())], 100);
  }
  settings.samples = 0;
  EXPECT_THROW(collision::sampleSelfCollisions(plain.arms[0], settings), Error);
  const std::string message = test::loadError(writeCellFile(
      "ball_bad.yaml", ballCell(0.2, "self_collision_sampling: {samples: 10, always: 1}\n")));
  EXPECT_NE(message.find("ball_bad.yaml:4: key 'self_collision_sampling.always': expected a key "
                         "of self-collision sampling settings (samples, seed, always_fraction, "
                         "skip_never), got unknown key 'always'"),
            std::string::npos)
      << message;
}

std::vector<fs::path> cacheEntries(const fs::path& cache) {
  std::vector<fs::path> out;
  std::error_code ec;
  for (const auto& e : fs::recursive_directory_iterator(cache, ec))
    if (e.is_regular_file()) out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

TEST(SelfCollisionSampling, CacheIsWarmAndNeverTrustedBlindly) {
  const fs::path cache = freshCache();
  const std::string file =
      writeCellFile("ball_cache.yaml", ballCell(0.2, "self_collision_sampling: {samples: 200}\n"));
  const auto cold = io::loadRobot(file);
  const auto entries = cacheEntries(cache);
  ASSERT_EQ(entries.size(), 2u);  // one per arm
  EXPECT_EQ(entries[0].parent_path(), cache / "duet" / "self_collision");
  const std::string entry = test::readText(entries[0].string());
  EXPECT_EQ(io::loadRobot(file).arms[0].self_pairs, cold.arms[0].self_pairs);
  EXPECT_EQ(test::readText(entries[0].string()), entry);

  // Corrupt (a hit count changed without its checksum), truncated, or garbage: recomputed.
  for (const std::string& bad :
       {entry.substr(0, entry.size() / 2), std::string("garbage\n"),
        entry.substr(0, entry.rfind("pair 0 ")) + "pair 0 199" +
            entry.substr(entry.find(' ', entry.find(' ', entry.rfind("pair 0 ") + 7) + 1))}) {
    std::ofstream(entries[0]) << bad;
    EXPECT_EQ(io::loadRobot(file).arms[0].self_pairs, cold.arms[0].self_pairs);
    EXPECT_EQ(test::readText(entries[0].string()), entry);
  }
  // Another sample count is another entry for each arm; another geometry of R1 one for R1.
  io::loadRobot(
      writeCellFile("ball_cache.yaml", ballCell(0.2, "self_collision_sampling: {samples: 201}\n")));
  io::loadRobot(writeCellFile("ball_cache.yaml",
                              ballCell(0.21, "self_collision_sampling: {samples: 200}\n")));
  EXPECT_EQ(cacheEntries(cache).size(), 5u);
}

TEST(SelfCollisionSampling, SrdfDisablesPairs) {
  freshCache();
  const std::string srdf = writeCellFile(
      "cell.srdf",
      "<?xml version='1.0'?>\n<robot name='dual_ur5'>\n"
      "  <!-- <disable_collisions link1='R1_base_link' link2='R1_hand'/> -->\n"
      "  <disable_collisions link1=\"R1_upper_arm_link\" link2=\"R1_wrist_2_link\" "
      "reason=\"Never\"/>\n"
      "  <disable_collisions link1='R1_shoulder_link' link2='table' reason='Adjacent' />\n"
      "</robot>\n");
  const std::string yaml = test::readText(data("robots/dual_ur5.yaml"));
  const auto plain = io::loadRobot("dual_ur5");
  const auto model = io::loadRobot(
      writeCellFile("srdf.yaml", "urdf: " + data("robots/dual_ur5.urdf") + "\nsrdf: " + srdf +
                                     "\n" + yaml.substr(yaml.find("table_link:"))));
  const ArmModel& arm = model.arms[0];
  EXPECT_TRUE(paired(plain.arms[0], "R1_upper_arm_capsule", "R1_wrist_2_capsule"));
  EXPECT_FALSE(paired(arm, "R1_upper_arm_capsule", "R1_wrist_2_capsule"));
  EXPECT_TRUE(paired(arm, "R1_base", "R1_palm"));  // the commented-out element
  EXPECT_EQ(arm.self_pairs.size() + 1, plain.arms[0].self_pairs.size());
  EXPECT_EQ(arm.cell_exclusions.size(), plain.arms[0].cell_exclusions.size() + 1);
  EXPECT_EQ(model.arms[1].self_pairs, plain.arms[1].self_pairs);

  const std::string bad = writeCellFile(
      "bad.srdf", "<robot name='x'>\n<disable_collisions link1='a' reason='x'/>\n</robot>\n");
  const std::string message = test::loadError(
      writeCellFile("bad_srdf.yaml", "urdf: " + data("robots/dual_ur5.urdf") + "\nsrdf: " + bad +
                                         "\n" + yaml.substr(yaml.find("table_link:"))));
  EXPECT_NE(message.find("bad.srdf:2: disable_collisions: expected attributes link1 and link2, "
                         "got no link2"),
            std::string::npos)
      << message;
  EXPECT_NE(
      test::loadError(writeCellFile("no_srdf.yaml", "urdf: " + data("robots/dual_ur5.urdf") +
                                                        "\nsrdf: none.srdf\n" +
                                                        yaml.substr(yaml.find("table_link:"))))
          .find("no_srdf.yaml:2: key 'srdf': expected an existing SRDF file, got 'none.srdf'"),
      std::string::npos);
}

TEST(SelfCollisionSampling, PartSrdfNamesArePrefixed) {
  freshCache();
  // ur5.srdf names the UR's links before the part's prefix: R1_upper_arm_link, R1_wrist_2_link.
  const std::string srdf = writeCellFile(
      "ur5.srdf",
      "<robot name='ur5'><disable_collisions link1='upper_arm_link' link2='wrist_2_link' "
      "reason='Never'/></robot>\n");
  std::string text = test::readText(data("robots/dual_ur5_official.yaml"));
  const std::string first = "    pose: {xyz: [0, 0.3, 0]}\n";
  text.replace(text.find(first), first.size(), first + "    srdf: " + srdf + "\n");
  for (const std::string& f : {"dual_ur5_cell.urdf", "hands/standin_hand.urdf"}) {
    fs::create_directories(test::cellDir() / "srdf_part" / "hands");
    fs::copy_file(data("robots/" + f), test::cellDir() / "srdf_part" / f,
                  fs::copy_options::overwrite_existing);
  }
  text.replace(text.find("self_collision_sampling"), 0, "# ");
  RobotModel model;
  DUET_SKIP_WITHOUT_MESHES(model = io::loadRobot(writeCellFile("srdf_part/robot.yaml", text)));
  EXPECT_EQ(model.arms[0].self_pairs.size() + 1, model.arms[1].self_pairs.size());
  EXPECT_FALSE(paired(model.arms[0], "R1_upper_arm_link/0", "R1_wrist_2_link/0"));
  EXPECT_TRUE(paired(model.arms[1], "R2_upper_arm_link/0", "R2_wrist_2_link/0"));
}

}  // namespace
}  // namespace duet::robot
