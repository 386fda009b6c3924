// The registry of material laws (MaterialLaws.hpp) and the built-in entries.
#include "engine/material/MaterialLaws.hpp"

#include <stdexcept>

#include "engine/material/MooneyRivlin.hpp"
#include "engine/material/NeoHookean.hpp"

namespace gyrify {

namespace {

std::string no_problem(double, double, const LawParameters&) { return ""; }

MaterialLawEntry neo_hookean_entry() {
  return {"neo_hookean", {}, no_problem, [](double E, double nu, const LawParameters&) {
            return std::unique_ptr<MaterialLaw>(new NeoHookean(NeoHookean::from_E_nu(E, nu)));
          }};
}

MaterialLawEntry mooney_rivlin_entry() {
  MaterialLawEntry e;
  e.name = "mooney_rivlin";
  e.parameters = {{"i2_fraction", 0.0, 0.0, 1.0, "<= nu / (1 - 2 nu)",
                   "beta, the fraction of the small-strain shear modulus carried by the second invariant's term "
                   "(mu2 = beta mu, mu1 = (1 - beta) mu, lambda lowered by 2 mu2 so that the small-strain moduli stay "
                   "those of E and nu). 0 is the neo-Hookean law exactly; at most nu / (1 - 2 nu)."}};
  e.check = [](double, double nu, const LawParameters& p) -> std::string {
    const double beta = p.at("i2_fraction"), largest = MooneyRivlin::largest_fraction(nu);
    if (beta <= largest) return "";
    return "i2_fraction: at most nu / (1 - 2 nu) = " + std::to_string(largest) +
           " for this layer's nu (else the law's lambda would be negative)";
  };
  e.make = [](double E, double nu, const LawParameters& p) {
    return std::unique_ptr<MaterialLaw>(new MooneyRivlin(E, nu, p.at("i2_fraction")));
  };
  return e;
}

std::vector<MaterialLawEntry>& registry() {
  static std::vector<MaterialLawEntry> laws = {neo_hookean_entry(), mooney_rivlin_entry()};
  return laws;
}

}  // namespace

const std::vector<MaterialLawEntry>& material_laws() { return registry(); }

void register_material_law(MaterialLawEntry entry) {
  if (find_material_law(entry.name) != nullptr)
    throw std::invalid_argument("register_material_law: " + entry.name + " is registered already");
  registry().push_back(std::move(entry));
}

const MaterialLawEntry* find_material_law(const std::string& name) {
  for (const MaterialLawEntry& e : registry())
    if (e.name == name) return &e;
  return nullptr;
}

std::string material_law_names() {
  std::string names;
  for (const MaterialLawEntry& e : registry()) names += (names.empty() ? "" : ", ") + e.name;
  return names;
}

std::unique_ptr<MaterialLaw> make_material_law(const std::string& name, double E, double nu,
                                               const LawParameters& given) {
  const MaterialLawEntry* e = find_material_law(name);
  if (e == nullptr)
    throw std::invalid_argument("unknown material law " + name + " (laws: " + material_law_names() + ")");
  LawParameters p;
  for (const LawParameter& q : e->parameters) {
    const auto it = given.find(q.name);
    p[q.name] = it != given.end() ? it->second : q.value;
  }
  const std::string problem = e->check(E, nu, p);
  if (!problem.empty()) throw std::invalid_argument(name + "." + problem);
  return e->make(E, nu, p);
}

}  // namespace gyrify
