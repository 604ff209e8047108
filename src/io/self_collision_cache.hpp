#pragma once

// The sampled self-collision check, computed once per arm and cached on disk: a file under
// $XDG_CACHE_HOME/duet/self_collision (else ~/.cache/duet/self_collision) named by a hash of
// everything the result depends on, holding that whole key so that a hash collision, a stale
// or a corrupt entry is recomputed, never trusted. Private to io.

#include <urdf_model/model.h>
#include <urdf_world/types.h>

#include <filesystem>
#include <string>
#include <vector>

#include "duet/collision/self_collision_sampling.hpp"
#include "yaml_reader.hpp"

namespace duet::io::detail {

/// The robot file's `self_collision_sampling: {samples, seed, always_fraction, skip_never}`.
collision::SelfCollisionSamplingSettings readSamplingSettings(const YamlReader& reader,
                                                              const Value& v);

/// Size and FNV-1a hash of every mesh file the collision elements of `arm`'s links name in
/// `model` (resolved against `base_dir` and `search`; "unresolved" when not found), one line
/// each: the part of the cache key that the arm model itself does not hold.
std::string meshDigest(const urdf::ModelInterface& model, const robot::ArmModel& arm,
                       const std::filesystem::path& base_dir,
                       const std::vector<std::filesystem::path>& search);

/// The cache directory, or empty when neither XDG_CACHE_HOME nor HOME is set.
std::filesystem::path selfCollisionCacheDirectory();

/// What the sampled check found for `arm` (its self_pairs before sampling), and whether it
/// came from the cache.
struct CachedSampling {
  collision::SelfCollisionSampling result;
  bool from_cache = false;
  std::filesystem::path file;  ///< the cache entry (empty when there is no cache directory)
};

/// The sampled check of `arm` from a valid cache entry, else computed and stored (a store
/// that fails leaves the result uncached). `mesh_digest` is meshDigest().
CachedSampling cachedSelfCollisions(const robot::ArmModel& arm,
                                    const collision::SelfCollisionSamplingSettings& settings,
                                    const std::string& mesh_digest);

}  // namespace duet::io::detail
