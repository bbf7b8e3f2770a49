// Sums over large index ranges whose result does not depend on the thread count: fixed-size
// chunks are summed in index order, in parallel, then the chunk sums in chunk order.
#pragma once

#include <cstddef>
#include <vector>

namespace otm {

template <class Term>
double ordered_sum(std::size_t n, Term term) {
  constexpr std::size_t kChunk = 1024;
  const std::size_t chunks = (n + kChunk - 1) / kChunk;
  std::vector<double> partial(chunks, 0.0);
#pragma omp parallel for schedule(static)
  for (std::size_t c = 0; c < chunks; ++c) {
    double s = 0.0;
    const std::size_t end = (c + 1) * kChunk < n ? (c + 1) * kChunk : n;
    for (std::size_t i = c * kChunk; i < end; ++i) s += term(i);
    partial[c] = s;
  }
  double total = 0.0;
  for (double s : partial) total += s;
  return total;
}

}  // namespace otm
