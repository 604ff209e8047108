#include "yaml_reader.hpp"

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/eventhandler.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>

#include "duet/core/error.hpp"

namespace duet::io::detail {
namespace {

/// What a node is, for the "got ..." half of a message.
std::string describe(const YAML::Node& node) {
  if (!node.IsDefined()) return "nothing";
  switch (node.Type()) {
    case YAML::NodeType::Null:
      return "nothing (null)";
    case YAML::NodeType::Scalar:
      return node.Tag() == "!" ? "the string " + inQuotes(node.Scalar()) : inQuotes(node.Scalar());
    case YAML::NodeType::Sequence:
      return "a list of " + std::to_string(node.size()) + (node.size() == 1 ? " item" : " items");
    case YAML::NodeType::Map:
      return "a map";
    default:
      return "nothing";
  }
}

/// Thrown by NodeCounter past kMaxYamlNodes.
struct TooManyNodes {
  YAML::Mark mark;
};

/// Records where each document starts and counts the nodes (aliases once, as written), so
/// that a document too big to build is refused before yaml-cpp builds it.
class NodeCounter : public YAML::EventHandler {
 public:
  explicit NodeCounter(std::vector<YAML::Mark>& starts) : starts_(starts) {}
  void OnDocumentStart(const YAML::Mark& mark) override { starts_.push_back(mark); }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t) override { count(mark); }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override { count(mark); }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                const std::string&) override {
    count(mark);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {
    count(mark);
  }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {
    count(mark);
  }
  void OnMapEnd() override {}

 private:
  void count(const YAML::Mark& mark) {
    if (++nodes_ > kMaxYamlNodes) throw TooManyNodes{mark};
  }
  std::vector<YAML::Mark>& starts_;
  std::size_t nodes_ = 0;
};

std::string megabytes(std::size_t bytes) { return std::to_string(bytes >> 20) + " MB"; }

std::string tooManyNodes() {
  return "a document of at most " + std::to_string(kMaxYamlNodes) +
         " nodes (aliases counted each time they are read)";
}

}  // namespace

std::string readTextFile(const std::string& path, std::size_t max_bytes, const std::string& what) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (ec || !fs::exists(status))
    throw Error(path + ": expected " + what + ", got " +
                (ec && ec != std::errc::no_such_file_or_directory ? ec.message() : "no such file"));
  if (fs::is_directory(status)) throw Error(path + ": expected " + what + ", got a directory");
  if (!fs::is_regular_file(status))
    throw Error(path + ": expected " + what + ", got a special file");
  const auto size = fs::file_size(path, ec);
  if (ec) throw Error(path + ": expected " + what + ", got " + ec.message());
  if (size > max_bytes)
    throw Error(path + ":1: expected " + what + " of at most " + megabytes(max_bytes) + ", got " +
                std::to_string(size) + " bytes");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": expected " + what + ", got permission denied or an I/O error");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw Error(path + ": expected " + what + ", got an I/O error");
  std::string out = text.str();
  if (out.size() > max_bytes)  // grew while being read
    throw Error(path + ":1: expected " + what + " of at most " + megabytes(max_bytes) + ", got " +
                std::to_string(out.size()) + " bytes");
  return out;
}

std::string printable(const std::string& text, std::size_t max_chars) {
  std::string out;
  for (std::size_t i = 0; i < text.size() && i < max_chars; ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c < 0x20 || c == 0x7f) {
      static const char* hex = "0123456789abcdef";
      out += "\\x";
      out += hex[c >> 4];
      out += hex[c & 15];
    } else {
      out += static_cast<char>(c);
    }
  }
  if (text.size() > max_chars) out += "...";
  return out;
}

std::string shortText(const std::string& text) { return printable(text, 40); }

std::string inQuotes(const std::string& text) {
  std::string out(1, '\'');  // appended, not "'" + s + "'": GCC 12 warns there (-Wrestrict)
  out += shortText(text);
  out += '\'';
  return out;
}

int lineOf(const YAML::Mark& mark) { return mark.line >= 0 ? mark.line + 1 : 1; }

std::string join(const std::vector<std::string>& items, std::size_t max_items) {
  std::string out;
  for (std::size_t i = 0; i < items.size() && i < max_items; ++i) out += (i ? ", " : "") + items[i];
  if (items.size() > max_items) out += ", ...";
  return out;
}

Value YamlReader::document(const std::string& text, std::size_t max_bytes, const std::string& kind,
                           const std::string& keys) const {
  if (text.size() > max_bytes)
    fail(1, "", kind + " of at most " + megabytes(max_bytes),
         std::to_string(text.size()) + " bytes");
  YAML::Node root;
  std::vector<YAML::Mark> starts;
  try {
    // Count the documents and nodes with a bounded number of parser calls first: YAML::LoadAll
    // loops forever (allocating) on a stray ',' because yaml-cpp 0.7 then returns an empty
    // document without consuming anything.
    std::istringstream stream(text);
    YAML::Parser events(stream);
    NodeCounter handler(starts);
    for (int i = 0; i < 2 && events.HandleNextDocument(handler); ++i) {
    }
    root = YAML::Load(text);
  } catch (const TooManyNodes& e) {
    fail(lineOf(e.mark), "", tooManyNodes(), "more");
  } catch (const YAML::DeepRecursion& e) {
    fail(lineOf(e.mark), "", "YAML nested at most " + std::to_string(e.depth()) + " deep",
         "deeper nesting");
  } catch (const YAML::Exception& e) {
    fail(lineOf(e.mark), "", "valid YAML", printable(e.msg));  // it may quote a raw '\n'
  }
  if (starts.size() >= 2 && starts[1].pos == starts[0].pos) {
    const auto pos = static_cast<std::size_t>(std::max(starts[0].pos, 0));
    fail(lineOf(starts[0]), "", "valid YAML", "an unexpected " + inQuotes(text.substr(pos, 1)));
  }
  if (starts.size() >= 2) fail(lineOf(starts[1]), "", "one YAML document", "more than one");
  if (root.IsNull())
    fail(1, "", kind + " (a YAML map with keys " + keys + ")", "an empty document");
  return Value{root, lineOf(root.Mark()), ""};
}

void YamlReader::fail(int line, const std::string& path, const std::string& expected,
                      const std::string& got) const {
  std::string message = source_ + ":" + std::to_string(line) + ": ";
  if (!path.empty()) message += "key '" + path + "': ";
  throw Error(message + "expected " + expected + ", got " + got);
}

void YamlReader::fail(const Value& v, const std::string& expected) const {
  fail(v.line, v.path, expected, describe(v.node));
}

void YamlReader::visit(const Value& v, std::size_t n) const {
  visited_ += n;
  if (visited_ > kMaxYamlNodes) fail(v.line, v.path, tooManyNodes(), "more");
}

std::vector<std::pair<std::string, Value>> YamlReader::entries(
    const Value& v, const std::vector<std::string>& allowed, const std::string& what) const {
  if (!v.node.IsMap())
    fail(v, allowed.empty() ? what : what + " (a map with keys " + join(allowed, 99) + ")");
  visit(v, v.node.size());
  std::vector<std::pair<std::string, Value>> out;
  std::map<std::string, int> seen;
  for (auto it = v.node.begin(); it != v.node.end(); ++it) {
    // Copies: `it->` returns a temporary proxy, a reference into it would dangle.
    const YAML::Node key = it->first;
    const int key_line = lineOf(key.Mark());
    if (!key.IsScalar())
      fail(key_line, v.path,
           allowed.empty() ? "a name as key" : "a key name (one of " + join(allowed, 99) + ")",
           describe(key));
    const std::string name = key.Scalar();
    const std::string path = (v.path.empty() ? "" : v.path + ".") + shortText(name);
    if (!allowed.empty() && std::find(allowed.begin(), allowed.end(), name) == allowed.end())
      fail(key_line, path, "a key of " + what + " (" + join(allowed, 99) + ")",
           "unknown key " + inQuotes(name));
    const auto [first, inserted] = seen.emplace(name, key_line);
    if (!inserted)
      fail(key_line, path, "each key once",
           "a second " + inQuotes(name) + " (first at line " + std::to_string(first->second) + ")");
    const YAML::Node value = it->second;
    // A null value (`key:`) is marked at the next token; name the key's line instead.
    const int line = value.IsNull() || value.Mark().line < 0 ? key_line : lineOf(value.Mark());
    out.emplace_back(name, Value{value, line, path});
  }
  return out;
}

std::map<std::string, Value> YamlReader::fields(const Value& v,
                                                const std::vector<std::string>& allowed,
                                                const std::string& what) const {
  std::map<std::string, Value> out;
  for (auto& [name, value] : entries(v, allowed, what)) out.emplace(name, std::move(value));
  return out;
}

const Value& YamlReader::required(const std::map<std::string, Value>& f, const Value& map,
                                  const std::string& name, const std::string& what) const {
  auto it = f.find(name);
  if (it == f.end())
    fail(map.line, map.path.empty() ? name : map.path + "." + name, what, "nothing (missing key)");
  return it->second;
}

const Value* YamlReader::optional(const std::map<std::string, Value>& f, const std::string& name) {
  auto it = f.find(name);
  return it == f.end() ? nullptr : &it->second;
}

std::vector<Value> YamlReader::list(const Value& v, const std::string& what) const {
  if (!v.node.IsSequence()) fail(v, what);
  visit(v, v.node.size());
  std::vector<Value> out;
  std::size_t i = 0;
  for (auto it = v.node.begin(); it != v.node.end(); ++it, ++i) {
    const YAML::Node item = *it;
    const int line = item.IsNull() || item.Mark().line < 0 ? v.line : lineOf(item.Mark());
    out.push_back(Value{item, line, v.path + "[" + std::to_string(i) + "]"});
  }
  return out;
}

std::string YamlReader::string(const Value& v, const std::string& what) const {
  if (!v.node.IsScalar() || v.node.Scalar().empty()) fail(v, what);
  return v.node.Scalar();
}

double YamlReader::number(const Value& v, const std::string& what) const {
  if (!v.node.IsScalar() || v.node.Tag() == "!") fail(v, what);
  const std::string& text = v.node.Scalar();
  const std::string finite = "a finite " + (what.size() > 2 ? what.substr(2) : what);
  std::string lower;
  for (char c : text) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  for (const char* special : {".nan", ".inf", "+.inf", "-.inf"})
    if (lower == special) fail(v.line, v.path, finite, shortText(text));
  const char* begin = text.data();
  const char* end = begin + text.size();
  if (begin != end && *begin == '+') ++begin;
  double value = 0.0;
  const auto [ptr, ec] = std::from_chars(begin, end, value);
  if (ec == std::errc::result_out_of_range) fail(v.line, v.path, finite, shortText(text));
  if (ec != std::errc() || ptr != end || begin == end) fail(v, what);
  if (!std::isfinite(value)) fail(v.line, v.path, finite, shortText(text));
  return value;
}

double YamlReader::positive(const Value& v, const std::string& what) const {
  const double value = number(v, what);
  if (!(value > 0.0)) fail(v.line, v.path, what, shortText(v.node.Scalar()));
  return value;
}

std::vector<double> YamlReader::numbers(const Value& v, const std::string& what) const {
  std::vector<double> out;
  for (const Value& item : list(v, what)) out.push_back(number(item));
  return out;
}

std::uint64_t YamlReader::unsignedInteger(const Value& v, const std::string& what) const {
  if (!v.node.IsScalar() || v.node.Tag() == "!") fail(v, what);
  const std::string& text = v.node.Scalar();
  std::uint64_t value = 0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || ptr != text.data() + text.size() || text.empty()) fail(v, what);
  return value;
}

bool YamlReader::boolean(const Value& v) const {
  bool value = false;
  if (!v.node.IsScalar() || v.node.Tag() == "!" || !YAML::convert<bool>::decode(v.node, value))
    fail(v, "true or false");
  return value;
}

}  // namespace duet::io::detail
