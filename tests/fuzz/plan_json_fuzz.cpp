// The validator's plan JSON reader: JSON text in, a ReplayPlan or one duet::Error line out.
#include <cstddef>
#include <cstdint>
#include <string>

#include "duet/validate/validator.hpp"
#include "fuzz_check.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    duet::validate::parsePlanJson(text, "fuzz.json");
  } catch (const duet::Error& e) {
    duet::fuzz::requireOneLine("parsePlanJson", e.what());
  }
  return 0;
}
