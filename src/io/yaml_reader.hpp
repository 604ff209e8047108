#pragma once

// The one YAML reader of every io format (scene, abstract problem, robot description): one
// message shape, `<file>:<line>: key '<a.b[2]>': expected <what>, got <what>`, and the limits
// on what a document may cost (docs/hardening.md).

#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace duet::io::detail {

/// Nodes a document may hold (counted before it is built) and a reader may visit, aliases
/// counted each time they are read: a document whose anchors expand exponentially (billion
/// laughs) is refused at this count. A scene of kMaxObjects (512) objects with 8 grasps
/// each has about 64 000.
inline constexpr std::size_t kMaxYamlNodes = 200'000;

/// Text of `path`, at most `max_bytes`; `what` names the file's kind in messages ("a scene
/// file"). @throws duet::Error `<path>: expected <what>, got ...` (no such file, a directory, a
/// special file, unreadable) or `<path>:1: expected <what> of at most N MB, got M bytes`.
std::string readTextFile(const std::string& path, std::size_t max_bytes, const std::string& what);

/// `text` with control bytes as \xNN, cut after `max_chars` characters ("..." then): one line.
std::string printable(const std::string& text, std::size_t max_chars = 200);
/// printable(text, 40): a scalar in a message.
std::string shortText(const std::string& text);
/// shortText in single quotes.
std::string inQuotes(const std::string& text);
/// 1-based line of a mark (1 for a node without one).
int lineOf(const YAML::Mark& mark);
/// Comma-separated `items`, the first `max_items` of them.
std::string join(const std::vector<std::string>& items, std::size_t max_items = 8);

/// A node of the document: the node, its line (1-based) and its key path ("objects[2].xyz").
struct Value {
  YAML::Node node;
  int line = 1;
  std::string path;
};

class YamlReader {
 public:
  explicit YamlReader(std::string source) : source_(std::move(source)) {}

  const std::string& source() const { return source_; }

  /// The single document of `text` (at most `max_bytes`; nesting bounded by yaml-cpp's depth
  /// guard); `kind` names it ("a scene"), `keys` its main keys for the message on an empty
  /// document. @throws duet::Error on invalid YAML, more than one document, or an empty one.
  Value document(const std::string& text, std::size_t max_bytes, const std::string& kind,
                 const std::string& keys) const;

  [[noreturn]] void fail(int line, const std::string& path, const std::string& expected,
                         const std::string& got) const;
  /// "expected <expected>, got <what v is>".
  [[noreturn]] void fail(const Value& v, const std::string& expected) const;

  /// The entries of map `v` in document order: scalar keys, each once, each one of `allowed`
  /// unless `allowed` is empty. `what` names the map ("an object").
  std::vector<std::pair<std::string, Value>> entries(const Value& v,
                                                     const std::vector<std::string>& allowed,
                                                     const std::string& what) const;
  /// entries() by key.
  std::map<std::string, Value> fields(const Value& v, const std::vector<std::string>& allowed,
                                      const std::string& what) const;
  /// Field `name` of `map` (read by fields()); missing: "expected <what>, got nothing (missing
  /// key)".
  const Value& required(const std::map<std::string, Value>& f, const Value& map,
                        const std::string& name, const std::string& what) const;
  static const Value* optional(const std::map<std::string, Value>& f, const std::string& name);

  /// The items of list `v`.
  std::vector<Value> list(const Value& v, const std::string& what) const;
  /// A non-empty scalar.
  std::string string(const Value& v, const std::string& what) const;
  /// A plain (unquoted) finite number; `what` starts with "a " ("a number", "a positive number
  /// (m)") so that ".nan" reads "expected a finite number, got .nan".
  double number(const Value& v, const std::string& what = "a number") const;
  double positive(const Value& v, const std::string& what = "a positive number (m)") const;
  std::vector<double> numbers(const Value& v, const std::string& what) const;
  std::uint64_t unsignedInteger(const Value& v, const std::string& what) const;
  /// A plain boolean scalar (yaml-cpp's spellings: true/false, yes/no, on/off, y/n).
  bool boolean(const Value& v) const;

  /// Counts `n` more visited nodes (below `v`) against kMaxYamlNodes; list() and entries()
  /// count theirs, a walk of its own must call this.
  void visit(const Value& v, std::size_t n) const;

 private:
  std::string source_;
  mutable std::size_t visited_ = 0;
};

}  // namespace duet::io::detail
