#include "self_collision_cache.hpp"

#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "duet/core/error.hpp"
#include "resource_path.hpp"

namespace duet::io::detail {

namespace {

namespace fs = std::filesystem;

/// Bump when the entry's layout or the sampler's semantics change.
constexpr int kCacheFormat = 1;
constexpr std::size_t kMaxEntryBytes = std::size_t{4} << 20;

std::uint64_t fnv1a(const std::string& bytes, std::uint64_t h = 14695981039346656037ull) {
  for (const unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

std::string hex(std::uint64_t v) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
  return buf;
}

/// Exact text of doubles (C99 hex floats).
void put(std::ostream& out, const double* v, int n) {
  char buf[40];
  for (int i = 0; i < n; ++i) {
    std::snprintf(buf, sizeof buf, " %a", v[i]);
    out << buf;
  }
}

void put(std::ostream& out, const Pose& p) {
  const Eigen::Matrix<double, 3, 4> m = p.matrix().topRows<3>();
  put(out, m.data(), 12);
}

/// Everything the sampled hits of `arm` depend on, as text.
std::string cacheKey(const robot::ArmModel& arm,
                     const collision::SelfCollisionSamplingSettings& settings,
                     const std::string& mesh_digest) {
  std::ostringstream k;
  k << "format " << kCacheFormat << "\nsamples " << settings.samples << " seed " << settings.seed
    << "\n";
  for (const auto& j : arm.joints) {
    k << "joint";
    put(k, j.origin);
    put(k, j.axis.data(), 3);
    put(k, &j.limits.lower, 1);
    put(k, &j.limits.upper, 1);
    k << "\n";
  }
  for (const auto& l : arm.links) {
    k << "link " << l.joint << " " << l.parent;
    put(k, l.offset);
    k << "\n";
  }
  for (const auto& b : arm.bodies) {
    k << "body " << static_cast<int>(b.shape.type) << " " << b.link << " "
      << static_cast<int>(b.preshape);
    put(k, b.shape.dims.data(), 3);
    put(k, b.origin);
    k << "\n";
  }
  for (const auto& [a, b] : arm.self_pairs) k << "pair " << a << " " << b << "\n";
  k << mesh_digest;
  return k.str();
}

/// The hits an entry holds, when it is whole and for `key`.
bool readEntry(const fs::path& file, const std::string& key, std::size_t pairs, int samples,
               std::vector<int>& hits) {
  std::error_code ec;
  const auto size = fs::file_size(file, ec);
  if (ec || size > kMaxEntryBytes) return false;
  std::ifstream in(file, std::ios::binary);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  // Layout: body, then "checksum <hex of fnv1a(body)>\n".
  const std::size_t at = text.rfind("checksum ");
  if (at == std::string::npos ||
      text.compare(at, std::string::npos, "checksum " + hex(fnv1a(text.substr(0, at))) + "\n"))
    return false;
  std::istringstream body(text.substr(0, at));
  std::string word;
  std::size_t key_size = 0;
  if (!(body >> word) || word != "duet-self-collision" || !(body >> word) ||
      word != std::to_string(kCacheFormat) || !(body >> word) || word != "key" ||
      !(body >> key_size) || body.get() != '\n' || key_size != key.size())
    return false;
  std::string stored(key_size, '\0');
  if (!body.read(stored.data(), static_cast<std::streamsize>(key_size)) || stored != key)
    return false;
  std::size_t n = 0;
  if (!(body >> word) || word != "hits" || !(body >> n) || n != pairs) return false;
  hits.assign(pairs, 0);
  for (std::size_t p = 0; p < pairs; ++p) {
    std::size_t index = 0;
    if (!(body >> word) || word != "pair" || !(body >> index >> hits[p]) || index != p ||
        hits[p] < 0 || hits[p] > samples)
      return false;
    std::getline(body, word);  // the pair's names, for readers
  }
  return true;
}

void writeEntry(const fs::path& file, const std::string& key, const robot::ArmModel& arm,
                const collision::SelfCollisionSampling& r) {
  std::ostringstream out;
  out << "duet-self-collision " << kCacheFormat << " key " << key.size() << "\n"
      << key << "hits " << r.hits.size() << "\n";
  for (std::size_t p = 0; p < r.hits.size(); ++p) {
    const auto& [a, b] = arm.self_pairs[p];
    out << "pair " << p << " " << r.hits[p] << " " << arm.bodies[static_cast<std::size_t>(a)].name
        << " " << arm.bodies[static_cast<std::size_t>(b)].name << "\n";
  }
  const std::string body = out.str();
  std::error_code ec;
  fs::create_directories(file.parent_path(), ec);
  // One scratch file per process and write: threads of one process (Python's, with the GIL
  // released) may store the same entry at once.
  static std::atomic<unsigned> writes{0};
  const fs::path tmp =
      file.string() + ".tmp" + std::to_string(::getpid()) + "." + std::to_string(++writes);
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    f << body << "checksum " << hex(fnv1a(body)) << "\n";
    if (!f) return fs::remove(tmp, ec), void();
  }
  fs::rename(tmp, file, ec);  // atomic: a concurrent reader sees the old entry or this one
  if (ec) fs::remove(tmp, ec);
}

}  // namespace

collision::SelfCollisionSamplingSettings readSamplingSettings(const YamlReader& reader,
                                                              const Value& v) {
  collision::SelfCollisionSamplingSettings s;
  const auto f = reader.fields(v, {"samples", "seed", "always_fraction", "skip_never"},
                               "self-collision sampling settings");
  if (const Value* n = YamlReader::optional(f, "samples")) {
    const std::uint64_t samples = reader.unsignedInteger(*n, "a whole number in [1, 100000]");
    if (samples < 1 || samples > 100000) reader.fail(*n, "a whole number in [1, 100000]");
    s.samples = static_cast<int>(samples);
  }
  if (const Value* n = YamlReader::optional(f, "seed"))
    s.seed = reader.unsignedInteger(*n, "a whole number (seed)");
  if (const Value* n = YamlReader::optional(f, "always_fraction")) {
    s.always_fraction = reader.number(*n, "a number in (0, 1]");
    if (!(s.always_fraction > 0 && s.always_fraction <= 1)) reader.fail(*n, "a number in (0, 1]");
  }
  if (const Value* n = YamlReader::optional(f, "skip_never")) s.skip_never = reader.boolean(*n);
  return s;
}

std::string meshDigest(const urdf::ModelInterface& model, const robot::ArmModel& arm,
                       const fs::path& base_dir, const std::vector<fs::path>& search) {
  std::string out;
  for (const auto& l : arm.links) {
    const urdf::LinkConstSharedPtr link = model.getLink(l.name);
    if (!link) continue;
    for (std::size_t i = 0; i < link->collision_array.size(); ++i) {
      const auto& c = link->collision_array[i];
      if (!c || !c->geometry || c->geometry->type != urdf::Geometry::MESH) continue;
      const auto& mesh = static_cast<const urdf::Mesh&>(*c->geometry);
      out += "mesh " + std::to_string(i) + " " + mesh.filename;
      const Resource r = resolveResource(mesh.filename, base_dir, search);
      std::ifstream in(r.path, std::ios::binary);
      const std::string bytes((std::istreambuf_iterator<char>(in)),
                              std::istreambuf_iterator<char>());
      out += r.error.empty() && in ? " " + std::to_string(bytes.size()) + " " + hex(fnv1a(bytes))
                                   : std::string(" unresolved");
      char scale[96];
      std::snprintf(scale, sizeof scale, " %a %a %a\n", mesh.scale.x, mesh.scale.y, mesh.scale.z);
      out += scale;
    }
  }
  return out;
}

fs::path selfCollisionCacheDirectory() {
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg == '/')
    return fs::path(xdg) / "duet" / "self_collision";
  if (const char* home = std::getenv("HOME"); home && *home == '/')
    return fs::path(home) / ".cache" / "duet" / "self_collision";
  return {};
}

CachedSampling cachedSelfCollisions(const robot::ArmModel& arm,
                                    const collision::SelfCollisionSamplingSettings& settings,
                                    const std::string& mesh_digest) {
  CachedSampling out;
  const std::string key = cacheKey(arm, settings, mesh_digest);
  const fs::path dir = selfCollisionCacheDirectory();
  if (!dir.empty()) out.file = dir / (arm.name + "-" + hex(fnv1a(key)) + ".txt");
  if (!out.file.empty() &&
      readEntry(out.file, key, arm.self_pairs.size(), settings.samples, out.result.hits)) {
    out.result.samples = settings.samples;
    collision::classifySampledPairs(arm, settings, out.result);
    out.from_cache = true;
    return out;
  }
  out.result = collision::sampleSelfCollisions(arm, settings);
  if (!out.file.empty()) writeEntry(out.file, key, arm, out.result);
  return out;
}

}  // namespace duet::io::detail
