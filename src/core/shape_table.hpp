// Flat CSR table of LME shape functions, point -> node, rebuilt every step, and its
// transpose node -> entries for a race-free, fixed-order gather onto the nodes.
#pragma once

#include <vector>

namespace otm {

struct ShapeTable {
  // Point p owns entries [offset[p], offset[p+1]); node ids ascending within a point.
  std::vector<int> offset;
  std::vector<int> node;
  std::vector<double> N, dNdx, dNdy;

  // Node a owns transpose entries [node_offset[a], node_offset[a+1]); each names an
  // entry of the table above and its point, in ascending point order.
  std::vector<int> node_offset;
  std::vector<int> node_entry;
  std::vector<int> node_entry_point;

  std::size_t points() const { return offset.empty() ? 0 : offset.size() - 1; }
  std::size_t entries() const { return node.size(); }

  // Fills node_offset / node_entry / node_entry_point from offset and node.
  void build_transpose(std::size_t node_count);
};

}  // namespace otm
