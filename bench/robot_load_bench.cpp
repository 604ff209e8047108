// Loading a robot description: the hand-made dual_ur5 (primitives, one URDF) against
// dual_ur5_official (two official UR5 URDFs and a hand composed from parts, 14 collision meshes
// read by assimp and hulled by qhull, sampled self-collision pairs). Warm: the self-collision
// cache is in place (the first iteration fills it); cold: every load starts from an empty
// cache directory, so it samples. Run from a Release build: build/bench/robot_load_bench

#include <benchmark/benchmark.h>
#include <stdlib.h>

#include <filesystem>
#include <string>

#include "duet/io/robot_io.hpp"

namespace {

const char* robotName(const benchmark::State& state) {
  return state.range(0) == 1 ? "dual_ur5_official" : "dual_ur5";
}

void BM_LoadRobotWarm(benchmark::State& state) {
  const auto dir = std::filesystem::temp_directory_path() / "duet_robot_load_bench_warm";
  setenv("XDG_CACHE_HOME", dir.c_str(), 1);
  duet::io::loadRobot(robotName(state));  // fills the cache
  for (auto _ : state) benchmark::DoNotOptimize(duet::io::loadRobot(robotName(state)));
  state.SetLabel(robotName(state));
}

void BM_LoadRobotCold(benchmark::State& state) {
  const auto dir = std::filesystem::temp_directory_path() / "duet_robot_load_bench_cold";
  setenv("XDG_CACHE_HOME", dir.c_str(), 1);
  for (auto _ : state) {
    state.PauseTiming();
    std::filesystem::remove_all(dir);
    state.ResumeTiming();
    benchmark::DoNotOptimize(duet::io::loadRobot(robotName(state)));
  }
  state.SetLabel(robotName(state));
}

}  // namespace

BENCHMARK(BM_LoadRobotWarm)->ArgName("official")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LoadRobotCold)->ArgName("official")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
