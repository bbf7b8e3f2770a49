// The scene's JSON text and the --set overrides, checked before the blocks are read.
#include "scene/json_text.hpp"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <set>
#include <sstream>
#include <utility>
#include <vector>

#include "scene/reader_support.hpp"

namespace otm::scene_reader {

namespace {

// Nested arrays and objects a scene may use (the schema needs 5): deeper text is rejected
// before it becomes JSON values, whose destruction and printing recurse once per level.
constexpr std::size_t kMaxNesting = 64;

// A text that is not JSON at all (a syntax error); the message starts with "line L, column C".
struct MalformedJson {
  std::string what;
};

// The checks nlohmann::json leaves to its user, run over the text before it is parsed into
// values: nesting depth, duplicate keys (merged silently by the parser) and numbers beyond
// the double range (reported without their place). Each is a SceneError "<where><key path>:
// ..."; a syntax error is a MalformedJson.
class StructureCheck : public nlohmann::json_sax<json> {
 public:
  StructureCheck(const std::string& text, std::string where, std::string root)
      : text_(text), where_(std::move(where)), root_(std::move(root)) {}

  bool null() override { return value(); }
  bool boolean(bool) override { return value(); }
  bool number_integer(number_integer_t) override { return value(); }
  bool number_unsigned(number_unsigned_t) override { return value(); }
  bool number_float(number_float_t, const string_t&) override { return value(); }
  bool string(string_t&) override { return value(); }
  bool binary(binary_t&) override { return value(); }
  bool start_object(std::size_t) override { return open(false); }
  bool start_array(std::size_t) override { return open(true); }
  bool end_object() override { return close(); }
  bool end_array() override { return close(); }
  bool key(string_t& name) override {
    Frame& top = stack_.back();
    top.key = name;
    if (!top.keys.insert(name).second) fail("duplicate key; a key may appear once per object");
    return true;
  }
  bool parse_error(std::size_t position, const std::string& token,
                   const nlohmann::detail::exception& e) override {
    if (e.id == 406)  // out_of_range.406: number overflow
      fail(excerpt(token) + " (" + place(position, token) +
           ") is out of range; allowed numbers of magnitude below 1.8e308");
    // e.what(): "[json.exception.parse_error.101] parse error at line 3, column 6: <why>",
    // <why> holding "; last read: '<token>'" (then perhaps "; expected <token kind>"), the
    // text since the token began (a whole comment block, say): that part is cut to an excerpt.
    std::string what = e.what();
    const auto at = what.find("line ");
    if (at != std::string::npos) what = what.substr(at);
    const std::string last_read = "; last read: '";
    const auto cut = what.find(last_read);
    if (cut != std::string::npos) {
      // The token ends at the quote before "; expected <token kind>", if any, else at the end.
      const std::size_t begin = cut + last_read.size();
      const std::size_t expected = what.rfind("'; expected ");
      const std::size_t end = expected != std::string::npos && expected >= begin ? expected
                              : what.back() == '\''                              ? what.size() - 1
                                                                                 : what.size();
      what = what.substr(0, begin) + excerpt(what.substr(begin, end - begin)) + what.substr(end);
    }
    throw MalformedJson{what};
  }

 private:
  struct Frame {
    bool is_array = false;
    std::size_t index = 0;  // array: element being read
    std::string key;        // object: key being read
    std::set<std::string> keys;
  };

  bool value() {
    if (!stack_.empty() && stack_.back().is_array) ++stack_.back().index;
    return true;
  }
  bool open(bool is_array) {
    if (stack_.size() >= kMaxNesting)
      fail("nests arrays and objects deeper than " + std::to_string(kMaxNesting) +
           " levels; allowed at most " + std::to_string(kMaxNesting));
    stack_.push_back(Frame{is_array, 0, {}, {}});
    return true;
  }
  bool close() {
    stack_.pop_back();
    return value();
  }
  // "line L, column C" of the token that ends at byte `end` (both counted from 1).
  std::string place(std::size_t end, const std::string& token) const {
    const std::size_t start = std::min(end, text_.size()) - std::min(end, token.size());
    const std::size_t newline = start == 0 ? std::string::npos : text_.rfind('\n', start - 1);
    const std::size_t line_begin = newline == std::string::npos ? 0 : newline + 1;
    const auto line = 1 + std::count(text_.begin(), text_.begin() + start, '\n');
    return "line " + std::to_string(line) + ", column " + std::to_string(start - line_begin + 1);
  }
  [[noreturn]] void fail(const std::string& message) const {
    std::string path = root_;
    for (const Frame& f : stack_)
      path += (path.empty() ? "" : ".") + (f.is_array ? std::to_string(f.index) : f.key);
    throw SceneError(where_ + (path.empty() ? "(top level)" : excerpt(path)) + ": " + message);
  }

  const std::string& text_;
  std::string where_, root_;
  std::vector<Frame> stack_;
};

// Parses `text` (comments allowed) after the structure check; `root` is the key path of the
// text's value (empty for a scene, the overridden key for a --set value).
json parse_checked(const std::string& text, const std::string& where, const std::string& root) {
  StructureCheck check(text, where, root);
  json::sax_parse(text, &check, json::input_format_t::json, /*strict=*/true,
                  /*ignore_comments=*/true);
  return json::parse(text, nullptr, /*allow_exceptions=*/true, /*ignore_comments=*/true);
}

}  // namespace

json parse_json(const std::string& text, const std::string& file) {
  try {
    return parse_checked(text, file + ": ", "");
  } catch (const MalformedJson& e) {
    std::string what = e.what;
    std::replace(what.begin(), what.end(), '\n', ' ');
    throw SceneError(file + ": malformed JSON at " + what);
  }
}

void apply_override(json& root, const std::string& text, const std::string& file) {
  const std::string where = file + ": --set \"" + excerpt(text) + "\": ";
  const auto eq = text.find('=');
  if (eq == std::string::npos)
    throw SceneError(where + "malformed override; expected key.path=value");
  const std::string key = text.substr(0, eq), value_text = text.substr(eq + 1);

  std::vector<std::string> parts;
  std::stringstream split(key);
  for (std::string part; std::getline(split, part, '.');) parts.push_back(part);
  if (key.empty() || key.back() == '.' ||
      std::any_of(parts.begin(), parts.end(), [](const std::string& p) { return p.empty(); }))
    throw SceneError(where + "malformed key path \"" + excerpt(key) +
                     "\"; expected key.path=value");
  if (parts.size() > kMaxNesting)
    throw SceneError(where + "key path of " + std::to_string(parts.size()) +
                     " parts; allowed at most " + std::to_string(kMaxNesting));

  json value;
  try {
    value = parse_checked(value_text, where, key);
  } catch (const MalformedJson&) {
    value = value_text;  // a plain string: --set soil.model=hencky
  }

  json* node = &root;
  std::string walked;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const std::string& part = parts[i];
    if (node->is_null()) *node = json::object();
    if (node->is_array()) {
      const bool numeric = std::all_of(part.begin(), part.end(), [](char c) {
        return std::isdigit(static_cast<unsigned char>(c)) != 0;
      });
      const std::size_t index = numeric && part.size() < 10 ? std::stoul(part) : SIZE_MAX;
      if (index > node->size())
        throw SceneError(where + excerpt(walked) + " is an array of " +
                         std::to_string(node->size()) + " entries; \"" + excerpt(part) +
                         "\" is not an index in 0.." + std::to_string(node->size()));
      if (index == node->size()) node->push_back(nullptr);  // index == size appends
      node = &(*node)[index];
    } else if (node->is_object()) {
      node = &(*node)[part];
    } else {
      throw SceneError(where + excerpt(walked) + " is " + described_type(*node) +
                       "; cannot set key \"" + excerpt(part) + "\" inside it");
    }
    walked += (walked.empty() ? "" : ".") + part;
  }
  *node = std::move(value);
}

}  // namespace otm::scene_reader
