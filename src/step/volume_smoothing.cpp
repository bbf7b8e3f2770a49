#include <cmath>

#include "physics/mixture.hpp"
#include "step/phases.hpp"

namespace otm {

void smooth_volume_change(Points& points, const ShapeTable& s, Array& delta_ln_J,
                          Scratch& scratch) {
  // s is still the table of the configuration at the step start; so are the weights V0 J_n.
  const long np = static_cast<long>(points.count);
  const long nn = static_cast<long>(scratch.node_volume_change.size());
#pragma omp parallel for schedule(static)
  for (long p = 0; p < np; ++p) {
    scratch.start_volume[p] = points.volume[p] * std::exp(-delta_ln_J[p]);
    scratch.volume_change_V[p] = delta_ln_J[p] * scratch.start_volume[p];
  }
#pragma omp parallel for schedule(static)
  for (long a = 0; a < nn; ++a) {
    scratch.node_volume_change[a] =
        nodal_average_of(s, static_cast<std::size_t>(a), scratch.volume_change_V.data(),
                         scratch.start_volume.data());
  }
#pragma omp parallel for schedule(static)
  for (long p = 0; p < np; ++p) {
    const double smoothed =
        interpolate_at(s, static_cast<std::size_t>(p), scratch.node_volume_change.data());
    // In plane: F_zz = 1, so a factor c on the in-plane part scales J by c^2.
    const double c = std::exp(0.5 * (smoothed - delta_ln_J[p]));
    points.Fxx[p] *= c;
    points.Fxy[p] *= c;
    points.Fyx[p] *= c;
    points.Fyy[p] *= c;
    points.dFxx[p] *= c;
    points.dFxy[p] *= c;
    points.dFyx[p] *= c;
    points.dFyy[p] *= c;
    points.J[p] *= c * c;
    points.volume[p] = points.J[p] * points.volume0[p];
    points.porosity[p] = porosity_from_J(points.porosity0[p], points.J[p]);
    delta_ln_J[p] = smoothed;
  }
}

}  // namespace otm
