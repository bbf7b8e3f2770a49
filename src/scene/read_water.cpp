// The water block: the pore fluid and how the permeability follows the deformation.
#include <string>

#include "scene/block_readers.hpp"

namespace otm::scene_reader {

namespace {

PermeabilityLaw parse_permeability_law(const json& j, const Loc& loc) {
  using T = PermeabilityLaw::Type;
  static const EnumTable<T> kTypes = {{"constant", T::constant},
                                      {"power_of_J", T::power_of_J},
                                      {"kozeny_carman", T::kozeny_carman}};
  PermeabilityLaw law;
  law.type = peek_enum(j, loc, "type", kTypes);
  const std::string variant = "for type " + j.at("type").dump();
  if (law.type == T::power_of_J) {
    Obj o(j, loc, {"type", "exponent"}, variant);
    o.get("type");
    law.exponent = o.number("exponent");
    if (!(law.exponent >= 0.0 && law.exponent <= 10.0))
      o.at("exponent").fail(fmt(law.exponent) + " is out of range; allowed 0 <= exponent <= 10");
    o.finish();
  } else {
    Obj o(j, loc, {"type"}, variant);
    o.get("type");
    o.finish();
  }
  return law;
}

}  // namespace

WaterSpec parse_water(const json& j, const Loc& loc) {
  Obj o(j, loc, {"bulk_modulus", "density", "permeability", "permeability_law"});
  WaterSpec w;
  w.bulk_modulus = o.positive("bulk_modulus");
  w.density = o.positive_or("density", w.density);
  w.permeability = o.positive("permeability");
  if (const json* v = o.find("permeability_law"))
    w.permeability_law = parse_permeability_law(*v, o.at("permeability_law"));
  o.finish();
  return w;
}

}  // namespace otm::scene_reader
