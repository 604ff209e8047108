#pragma once

#include <stdexcept>
#include <string>

namespace duet {

/// The one exception type of Duet: bad input or misuse. The message says what, where (file,
/// line, key) and what was expected, on one line; the CLI prints it and exits with code 2.
/// "No plan exists" is never an Error: it is a status in a result struct.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace duet

/// Throws duet::Error with `message` (anything streamable into a std::string) unless `cond`.
#define DUET_THROW_UNLESS(cond, message)                    \
  do {                                                      \
    if (!(cond)) throw ::duet::Error(std::string(message)); \
  } while (false)
