#include "core/shape_table.hpp"

#include <omp.h>

namespace otm {

namespace {

// Per-thread entry counts per node, kept between calls.
std::vector<int>& thread_node_counts() {
  static thread_local std::vector<int> counts;
  return counts;
}

}  // namespace

// Parallel counting sort by node: each thread counts the entries of one contiguous block of
// points per node; a node's slots go to the threads in thread order, so every node lists its
// entries in ascending point order, the same for any number of threads.
void ShapeTable::build_transpose(std::size_t node_count) {
  const std::size_t np = points();
  if (np == 0) {
    node_offset.assign(node_count + 1, 0);
    node_entry.clear();
    node_entry_point.clear();
    return;
  }
  node_offset.resize(node_count + 1);
  node_offset[0] = 0;
  node_entry.resize(node.size());
  node_entry_point.resize(node.size());
  std::vector<int*> thread_counts;
#pragma omp parallel
  {
    const std::size_t threads = static_cast<std::size_t>(omp_get_num_threads());
    const std::size_t thread = static_cast<std::size_t>(omp_get_thread_num());
    const std::size_t p_begin = np * thread / threads, p_end = np * (thread + 1) / threads;
    const std::size_t a_begin = node_count * thread / threads;
    const std::size_t a_end = node_count * (thread + 1) / threads;
    std::vector<int>& counts = thread_node_counts();
    counts.assign(node_count, 0);
#pragma omp single
    thread_counts.resize(threads);
    // implicit barrier
    thread_counts[thread] = counts.data();
    for (int e = offset[p_begin]; e < offset[p_end]; ++e) ++counts[node[e]];
#pragma omp barrier
    // Per node: the first slot of each thread (relative to the node), and the node's total.
    for (std::size_t a = a_begin; a < a_end; ++a) {
      int sum = 0;
      for (std::size_t t = 0; t < threads; ++t) {
        const int c = thread_counts[t][a];
        thread_counts[t][a] = sum;
        sum += c;
      }
      node_offset[a + 1] = sum;
    }
#pragma omp barrier
#pragma omp single
    for (std::size_t a = 0; a < node_count; ++a) node_offset[a + 1] += node_offset[a];
    // implicit barrier
    for (std::size_t p = p_begin; p < p_end; ++p) {
      for (int e = offset[p]; e < offset[p + 1]; ++e) {
        const int a = node[e];
        const int slot = node_offset[a] + counts[a]++;
        node_entry[slot] = e;
        node_entry_point[slot] = static_cast<int>(p);
      }
    }
  }
}

}  // namespace otm
