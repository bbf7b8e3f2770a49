// Deformation-dependent hydraulic conductivity of a material point (scene key
// water.permeability_law): k0 at J = 1, and k0 J^m or Kozeny-Carman in the current porosity
// n = 1 - (1 - n0)/J (incompressible grains). k = k0 J^2 is the law of the finite-strain
// consolidation solution of reference validation.md §3.2.
#pragma once

#include "scene/scene.hpp"

namespace otm {

// Hydraulic conductivity [m/s] at volume ratio J of a point with initial porosity n0.
double hydraulic_conductivity(const PermeabilityLaw& law, double k0, double porosity0, double J);
// Its derivative dk/dJ [m/s] (the implicit scheme's tangent).
double hydraulic_conductivity_derivative(const PermeabilityLaw& law, double k0, double porosity0,
                                         double J);

}  // namespace otm
