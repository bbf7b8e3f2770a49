#include "scene/msh_check.hpp"

#include <algorithm>
#include <cctype>
#include <sstream>
#include <unordered_set>
#include <vector>

#include "scene/scene.hpp"

namespace otm {

namespace {

class Reader {
 public:
  Reader(std::istream& in, std::string where) : in_(in), where_(std::move(where)) {}

  // The words of the next line; fails at the end of the file (`inside`: the section).
  std::vector<std::string> words(const char* inside) {
    std::string line;
    if (!std::getline(in_, line)) fail(std::string("the file ends inside ") + inside);
    ++number_;
    std::istringstream split(line);
    std::vector<std::string> out;
    for (std::string w; split >> w;) out.push_back(w);
    return out;
  }
  bool next_line(std::string& line) {
    if (!std::getline(in_, line)) return false;
    ++number_;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    return true;
  }
  // A non-negative integer word.
  std::size_t count(const std::string& word, const char* what) {
    const bool digits =
        !word.empty() && word.size() <= 15 && std::all_of(word.begin(), word.end(), [](char c) {
          return std::isdigit(static_cast<unsigned char>(c)) != 0;
        });
    if (!digits) fail(std::string(what) + " \"" + excerpt(word) + "\" is not a count or a tag");
    return std::stoull(word);
  }
  // The next line, which must have `n` words (`what` names it in the message).
  std::vector<std::string> words(const char* inside, std::size_t n, const char* what) {
    const auto w = words(inside);
    expect_words(w, n, what);
    return w;
  }
  void expect_words(const std::vector<std::string>& w, std::size_t n, const char* what) {
    if (w.size() != n)
      fail(std::to_string(w.size()) + " numbers in " + what + "; expected " + std::to_string(n));
  }
  [[noreturn]] void fail(const std::string& why) const {
    throw SceneError(where_ + " line " + std::to_string(number_) + ": " + why);
  }

 private:
  std::istream& in_;
  std::string where_;
  std::size_t number_ = 0;
};

// Nodes per element of the types otmsoil reads (Gmsh numbering), 0 for the others.
std::size_t nodes_per_element(std::size_t type) {
  switch (type) {
    case 1:  // 2-node line
      return 2;
    case 2:  // 3-node triangle
      return 3;
    case 15:  // 1-node point
      return 1;
    default:
      return 0;
  }
}

void check_element_nodes(Reader& r, const std::vector<std::string>& node_words,
                         const std::unordered_set<std::size_t>& nodes) {
  for (const std::string& w : node_words)
    if (nodes.count(r.count(w, "node tag")) == 0)
      r.fail("the element names node " + w + ", which $Nodes does not declare");
}

std::size_t element_nodes(Reader& r, std::size_t type) {
  const std::size_t n = nodes_per_element(type);
  if (n == 0)
    r.fail("element type " + std::to_string(type) +
           "; allowed 1 (line), 2 (triangle) and 15 (point): linear elements only");
  return n;
}

void read_nodes(Reader& r, int version, std::unordered_set<std::size_t>& nodes) {
  if (version == 2) {
    const auto head = r.words("$Nodes", 1, "the $Nodes header");
    for (std::size_t i = r.count(head[0], "node count"); i > 0; --i) {
      const auto w = r.words("$Nodes", 4, "a node line (tag x y z)");
      nodes.insert(r.count(w[0], "node tag"));
    }
  } else {
    const auto head = r.words("$Nodes", 4, "the $Nodes header");
    for (std::size_t b = r.count(head[0], "block count"); b > 0; --b) {
      const auto block = r.words("$Nodes", 4, "a node block header");
      const bool parametric = r.count(block[2], "parametric flag") != 0;
      const std::size_t count = r.count(block[3], "node count");
      for (std::size_t i = 0; i < count; ++i) {
        const auto w = r.words("$Nodes", 1, "a node tag line");
        nodes.insert(r.count(w[0], "node tag"));
      }
      for (std::size_t i = 0; i < count; ++i) {
        const auto w = r.words("$Nodes");
        if (w.size() < 3 || (!parametric && w.size() != 3))
          r.fail(std::to_string(w.size()) + " numbers in a node coordinate line; expected 3");
      }
    }
  }
}

void read_elements(Reader& r, int version, const std::unordered_set<std::size_t>& nodes) {
  if (version == 2) {
    const auto head = r.words("$Elements", 1, "the $Elements header");
    for (std::size_t i = r.count(head[0], "element count"); i > 0; --i) {
      const auto w = r.words("$Elements");
      if (w.size() < 3) r.fail("an element line of " + std::to_string(w.size()) + " numbers");
      const std::size_t type = r.count(w[1], "element type");
      const std::size_t tags = r.count(w[2], "tag count");
      const std::size_t n = element_nodes(r, type);
      r.expect_words(w, 3 + tags + n, "an element line (tag, type, tags, nodes)");
      check_element_nodes(r, {w.end() - static_cast<long>(n), w.end()}, nodes);
    }
  } else {
    const auto head = r.words("$Elements", 4, "the $Elements header");
    for (std::size_t b = r.count(head[0], "block count"); b > 0; --b) {
      const auto block = r.words("$Elements", 4, "an element block header");
      const std::size_t type = r.count(block[2], "element type");
      const std::size_t n = element_nodes(r, type);
      for (std::size_t i = r.count(block[3], "element count"); i > 0; --i) {
        const auto w = r.words("$Elements", 1 + n, "an element line (tag, nodes)");
        check_element_nodes(r, {w.begin() + 1, w.end()}, nodes);
      }
    }
  }
}

}  // namespace

void check_msh(std::istream& in, const std::string& where) {
  Reader r(in, where);
  int version = 0;
  std::unordered_set<std::size_t> nodes;
  std::string line;
  while (r.next_line(line)) {
    if (line == "$MeshFormat") {
      const auto w = r.words("$MeshFormat", 3, "the format line (version, file type, size)");
      version = w[0] == "2.2" ? 2 : w[0] == "4.1" ? 4 : 0;
      if (version == 0)
        r.fail("version \"" + excerpt(w[0]) + "\"; allowed the MSH formats 2.2 and 4.1");
      if (w[1] != "0")
        r.fail("a binary .msh file; allowed an ASCII one (Gmsh option Mesh.Binary = 0)");
    } else if (line == "$Nodes" || line == "$Elements") {
      if (version == 0) r.fail(line + " before $MeshFormat");
      if (line == "$Nodes")
        read_nodes(r, version, nodes);
      else
        read_elements(r, version, nodes);
    }
  }
}

}  // namespace otm
