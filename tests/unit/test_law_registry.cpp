// A new material law is one class and one registration (docs/architecture.md, Adding a material
// law): a test law registered here becomes a scene choice with its own parameter key, validated on
// load, written back by resolved_yaml, and evaluated by the element kernel, which knows nothing of
// it. Unknown laws are refused with file, line and the list of the laws; the growth field is
// checked against the slab.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

#include "engine/assembly/QuadElement.hpp"
#include "engine/material/LayerGrowth.hpp"
#include "engine/material/MaterialLaws.hpp"
#include "engine/material/NeoHookean.hpp"
#include "engine/scene/SceneLoader.hpp"

namespace gyrify {
namespace {

// The test law: a neo-Hookean solid whose energy is scaled by `stiffening` (psi = k psi_NH).
class StiffenedNeoHookean : public MaterialLaw {
 public:
  StiffenedNeoHookean(double E, double nu, double k) : base_(NeoHookean::from_E_nu(E, nu)), k_(k) {}
  std::string name() const override { return "stiffened_neo_hookean"; }
  LawPoint at(const Mat2& H, unsigned parts) const override {
    LawPoint p = base_.at(H, parts);
    p.energy *= k_;
    p.stress_zz *= k_;
    for (double& s : p.stress) s *= k_;
    for (double& a : p.tangent) a *= k_;
    return p;
  }
  double shear_modulus() const override { return k_ * base_.mu; }
  double lame_lambda() const override { return k_ * base_.lambda; }

 private:
  NeoHookean base_;
  double k_;
};

void register_test_law() {
  if (find_material_law("stiffened_neo_hookean") != nullptr) return;
  register_material_law({"stiffened_neo_hookean",
                         {{"stiffening", 1.0, 0.5, 4.0, "", "the factor on the shear modulus"}},
                         [](double, double, const LawParameters&) { return std::string(); },
                         [](double E, double nu, const LawParameters& p) {
                           return std::unique_ptr<MaterialLaw>(new StiffenedNeoHookean(E, nu, p.at("stiffening")));
                         }});
}

const char* kScene =
    "materials:\n"
    "  gray:\n"
    "    law: stiffened_neo_hookean\n"
    "    stiffened_neo_hookean: {stiffening: 2.5}\n";

TEST(LawRegistry, ARegisteredLawIsASceneChoiceWithItsParameters) {
  register_test_law();
  const Scene s = parse_scene(kScene, "test.yaml", {});
  EXPECT_EQ(s.materials.gray.law, "stiffened_neo_hookean");
  EXPECT_EQ(s.materials.gray.parameters.at("stiffened_neo_hookean").at("stiffening"), 2.5);
  EXPECT_EQ(s.materials.white.law, "neo_hookean");
  // Written back and read again to the same values.
  const Scene again = parse_scene(resolved_yaml(s), "resolved.yaml", {});
  EXPECT_EQ(again.materials.gray.parameters.at("stiffened_neo_hookean").at("stiffening"), 2.5);
  // Its range is checked on load, at the key.
  try {
    parse_scene(kScene, "test.yaml", {"materials.gray.stiffened_neo_hookean.stiffening=9"});
    FAIL() << "an out-of-range parameter was accepted";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("materials.gray.stiffened_neo_hookean.stiffening"), std::string::npos)
        << e.what();
  }
}

TEST(LawRegistry, TheKernelEvaluatesARegisteredLaw) {
  register_test_law();
  const Scene s = parse_scene(kScene, "test.yaml", {});
  const LayerMaterial& m = s.materials.gray;
  const auto law = make_material_law(m.law, m.E, m.nu, m.parameters.at(m.law));
  const auto plain = make_material_law("neo_hookean", m.E, m.nu);
  const LayerGrowth growth;
  const CellCoords X = {0.0, 0.0, 1.0, 0.1, 1.2, 1.0, -0.1, 0.9};
  const CellVector u = {0.01, -0.02, 0.03, 0.0, -0.01, 0.02, 0.0, 0.01};
  QuadElementResult a, b;
  const unsigned all = kEnergy | kResidual | kTangent;
  evaluate_quad(element_shape(1), X, u, *law, CellGrowth{growth, Layer::gray, 1.3}, all, a);
  evaluate_quad(element_shape(1), X, u, *plain, CellGrowth{growth, Layer::gray, 1.3}, all, b);
  EXPECT_NEAR(a.energy, 2.5 * b.energy, 1e-14 * a.energy);
  for (int i = 0; i < 8; ++i) EXPECT_NEAR(a.residual[i], 2.5 * b.residual[i], 1e-14 * std::fabs(a.energy) + 1e-15);
  for (std::size_t i = 0; i < a.tangent.size(); ++i) EXPECT_NEAR(a.tangent[i], 2.5 * b.tangent[i], 1e-13);
}

TEST(LawRegistry, AnUnknownLawIsRefusedWithTheListOfLaws) {
  try {
    parse_scene("materials:\n  white:\n    law: ogdn\n", "bad.yaml", {});
    FAIL() << "an unknown law was accepted";
  } catch (const SceneError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("bad.yaml:3"), std::string::npos) << what;
    EXPECT_NE(what.find("materials.white.law"), std::string::npos) << what;
    EXPECT_NE(what.find("neo_hookean, mooney_rivlin"), std::string::npos) << what;
  }
}

TEST(LawRegistry, MooneyRivlinParameterIsCheckedAgainstNu) {
  try {
    parse_scene("materials:\n  gray:\n    nu: 0.2\n    law: mooney_rivlin\n    mooney_rivlin: {i2_fraction: 0.9}\n",
                "mr.yaml", {});
    FAIL() << "a negative lambda was accepted";
  } catch (const SceneError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("mr.yaml:5"), std::string::npos) << what;
    EXPECT_NE(what.find("materials.gray.mooney_rivlin.i2_fraction"), std::string::npos) << what;
  }
}

// The growth field must be periodic with the slab, as the thickness must.
TEST(LawRegistry, GrowthFieldPeriodMustDivideTheWidth) {
  try {
    parse_scene("geometry: {width: 10.0}\ngrowth:\n  field: {amplitude: 0.2, period: 3.0}\n", "field.yaml", {});
    FAIL() << "a growth field that does not fit the slab was accepted";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("field.yaml:3: growth.field.period: period (3) must divide width (10)"),
              std::string::npos)
        << e.what();
  }
  EXPECT_NO_THROW(parse_scene("growth:\n  field: {amplitude: 0.0, period: 3.0}\n", "off.yaml", {}));
}

}  // namespace
}  // namespace gyrify
