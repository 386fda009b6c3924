// The registry of material laws: the name a scene gives in `materials.<layer>.law`, the law's
// parameters beyond the small-strain E and nu (scene keys `materials.<layer>.<law>.<parameter>`,
// with their defaults and ranges) and how to build it. A new law is one MaterialLaw class and one
// register_material_law call (docs/architecture.md, Adding a material law); the scene loader
// offers its keys and refuses an unknown law with the list of the registered ones.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "engine/material/MaterialLaw.hpp"

namespace gyrify {

struct LawParameter {
  std::string name;
  double value = 0.0;         // default
  double lo = 0.0, hi = 0.0;  // closed range
  std::string relation;       // what `check` adds to the range, in words ("" = nothing)
  std::string meaning;        // for the key table (`gyrify check --explain`, configs/README.md)
};

using LawParameters = std::map<std::string, double>;  // by LawParameter::name

struct MaterialLawEntry {
  std::string name;
  std::vector<LawParameter> parameters;
  // "" when the law can be built from E, nu and the parameters, else "PARAMETER: why".
  std::function<std::string(double E, double nu, const LawParameters&)> check;
  std::function<std::unique_ptr<MaterialLaw>(double E, double nu, const LawParameters&)> make;
};

// The registered laws, the built-in ones first ("neo_hookean", the study's and the default; then
// "mooney_rivlin").
const std::vector<MaterialLawEntry>& material_laws();
// Adds a law (its name must be new); takes effect for scenes loaded afterwards.
void register_material_law(MaterialLawEntry entry);
// nullptr for a name that is not registered.
const MaterialLawEntry* find_material_law(const std::string& name);
// "neo_hookean, mooney_rivlin, ..."
std::string material_law_names();

// The law `name` with the small-strain E, nu and the given parameters (missing ones take their
// defaults). Throws std::invalid_argument for an unknown name or what `check` refuses.
std::unique_ptr<MaterialLaw> make_material_law(const std::string& name, double E, double nu,
                                               const LawParameters& given = {});

}  // namespace gyrify
