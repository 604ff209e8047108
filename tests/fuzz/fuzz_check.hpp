#pragma once

// What every fuzz target asserts about a rejected input: duet::Error with one line. Anything
// else (another exception, a crash, a sanitizer report, a hang) is a finding.

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "duet/core/error.hpp"

namespace duet::fuzz {

/// Aborts (a libFuzzer finding) unless `message` is one non-empty line.
inline void requireOneLine(const char* what, const char* message) {
  if (*message == '\0' || std::strchr(message, '\n') != nullptr) {
    std::fprintf(stderr, "%s: not one line: '%s'\n", what, message);
    std::abort();
  }
}

/// Aborts with `what` (an invariant the target checks failed).
[[noreturn]] inline void finding(const char* what, const std::string& detail) {
  std::fprintf(stderr, "fuzz finding: %s: %s\n", what, detail.c_str());
  std::abort();
}

}  // namespace duet::fuzz
