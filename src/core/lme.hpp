// Local maximum-entropy shape functions (Arroyo & Ortiz 2006; seed slide "Local Max-Ent"):
//   p_a(x) = exp(-beta |x - x_a|^2 + lambda . (x - x_a)) / Z(x, lambda),
// lambda* minimising log Z by Newton's method (warm start, safeguarded, reference §6.1),
// grad p_a = -p_a J^{-1} (x - x_a).
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "core/neighbours.hpp"
#include "core/shape_table.hpp"
#include "core/state.hpp"

namespace otm {

struct LmeSettings {
  double gamma = 1.8;               // locality; beta = gamma / h^2
  double tolerance = 1e-6;          // shape functions below this are cut off
  double spacing = 1.0;             // nominal node spacing h [m]
  double newton_tolerance = 1e-12;  // stop when |r| < newton_tolerance * h
  int max_iterations = 50;

  double beta() const { return gamma / (spacing * spacing); }
  // r = sqrt(-ln(tol) / beta) (seed slide "Optimal Transportation Meshfree").
  double support_radius() const;
};

// A point whose Newton iteration did not converge (e.g. outside the nodes' convex hull).
class LmeFailure : public std::runtime_error {
 public:
  LmeFailure(std::size_t point, double x, double y, const std::string& why);
  std::size_t point;
  double x, y;
};

// Shape functions at (x, y) for `count` neighbour nodes at (nx[i], ny[i]).
// lambda[2] is the warm start on entry and the converged multiplier on exit.
// Writes N, dNdx, dNdy (count each). Returns the Newton iterations used, or -1 on failure.
int lme_shape_functions(double x, double y, const double* nx, const double* ny, int count,
                        const LmeSettings& settings, double lambda[2], double* N, double* dNdx,
                        double* dNdy);

// Values alone (no gradients) at any point of the CLOSED convex hull of the nodes, its boundary
// included (where lme_shape_functions fails: lambda runs off to infinity). Strictly inside,
// the functions of lme_shape_functions. On the boundary (within kHullTolerance h of a hull
// edge) the limit of the max-ent functions (Arroyo & Ortiz 2006, weak Kronecker-delta
// property): the nodes off the boundary face vanish and the face's own nodes carry the LME
// functions of the face alone, with the same beta: on an edge, the 1D LME of the nodes on the
// edge's line; at a hull vertex (within 1e-6 h of it along the edge), 1 at that node. Where the
// 2D Newton fails within 1e-6 h of the boundary, the same face limit (an error of the order of
// the distance). For probes, which may lie on the boundary.
// lambda: warm start of the interior case, updated. Returns false outside the hull (or if
// Newton fails).
inline constexpr double kHullTolerance = 1e-9;
bool lme_values_in_closed_hull(double x, double y, const double* nx, const double* ny, int count,
                               const LmeSettings& settings, double lambda[2], double* N);

// Phase 5 of the explicit algorithm ("reconnect"): neighbours of every point within the
// support radius and their LME functions at the current positions, into `table` (CSR and
// transpose). Warm-starts from points.lambda_x/y and stores the new multipliers there.
// Parallel over points; the result does not depend on the thread count.
//
// Fallback: a point that, in a badly distorted region, falls outside the convex hull of the
// nodes within its support radius is retried with those nodes joined to its previous
// neighbours. Phase 2 moved it by x_p = sum_a N_a x_a over exactly those previous neighbours
// (N_a > 0, sum N_a = 1), so it lies inside their hull and the retry has a solution. The count
// of such points is table.extended_points.
// Throws LmeFailure naming the first point that fails even so (or on the first build).
void compute_shape_table(Points& points, const Nodes& nodes, NeighbourSearch& search,
                         const LmeSettings& settings, ShapeTable& table);

}  // namespace otm
