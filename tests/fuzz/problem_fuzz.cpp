// The abstract problem loader: YAML text in, a problem or one duet::Error line out.
#include <cstddef>
#include <cstdint>
#include <string>

#include "duet/io/problem_io.hpp"
#include "fuzz_check.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const duet::io::AbstractProblem problem = duet::io::parseProblem(text, "fuzz.yaml");
    if (problem.paths.size() != problem.objects.size())
      duet::fuzz::finding("parseProblem", "paths and objects differ in size");
  } catch (const duet::Error& e) {
    duet::fuzz::requireOneLine("parseProblem", e.what());
  }
  return 0;
}
