#include "core/shape_table.hpp"

namespace otm {

void ShapeTable::build_transpose(std::size_t node_count) {
  node_offset.assign(node_count + 1, 0);
  for (int a : node) ++node_offset[a + 1];
  for (std::size_t a = 0; a < node_count; ++a) node_offset[a + 1] += node_offset[a];
  node_entry.resize(node.size());
  node_entry_point.resize(node.size());
  std::vector<int> cursor(node_offset.begin(), node_offset.end() - 1);
  const std::size_t np = points();
  for (std::size_t p = 0; p < np; ++p) {
    for (int e = offset[p]; e < offset[p + 1]; ++e) {
      const int slot = cursor[node[e]]++;
      node_entry[slot] = e;
      node_entry_point[slot] = static_cast<int>(p);
    }
  }
}

}  // namespace otm
