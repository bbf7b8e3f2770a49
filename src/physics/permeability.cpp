#include "physics/permeability.hpp"

#include <cmath>

#include "physics/mixture.hpp"

namespace otm {

double hydraulic_conductivity(const PermeabilityLaw& law, double k0, double porosity0, double J) {
  switch (law.type) {
    case PermeabilityLaw::Type::constant:
      return k0;
    case PermeabilityLaw::Type::power_of_J:
      return k0 * std::pow(J, law.exponent);
    case PermeabilityLaw::Type::kozeny_carman: {
      // k ~ n^3 / (1 - n)^2; with n = 1 - (1 - n0)/J the ratio to the initial value is
      // ((J - 1 + n0) / n0)^3 / J. Pores closed (n <= 0): impervious.
      const double n = porosity_from_J(porosity0, J);
      if (n <= 0.0) return 0.0;
      const double ratio = (J - 1.0 + porosity0) / porosity0;
      return k0 * ratio * ratio * ratio / J;
    }
  }
  return k0;
}

double hydraulic_conductivity_derivative(const PermeabilityLaw& law, double k0, double porosity0,
                                         double J) {
  switch (law.type) {
    case PermeabilityLaw::Type::constant:
      return 0.0;
    case PermeabilityLaw::Type::power_of_J:
      return law.exponent * k0 * std::pow(J, law.exponent - 1.0);
    case PermeabilityLaw::Type::kozeny_carman: {
      if (porosity_from_J(porosity0, J) <= 0.0) return 0.0;
      // k = k0 r^3 / J with r = (J - 1 + n0) / n0: dk/dJ = k (3 / (J - 1 + n0) - 1 / J).
      const double k = hydraulic_conductivity(law, k0, porosity0, J);
      return k * (3.0 / (J - 1.0 + porosity0) - 1.0 / J);
    }
  }
  return 0.0;
}

}  // namespace otm
