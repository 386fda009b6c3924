// The growth enters the model evaluator as its parameter p(0) = [theta], on 1 and 2 ranks: a
// Thyra evaluation with p(0) given is the assembler's residual and tangent at that growth, one
// without it is at the nominal growth set by set_growth, and the model's own evaluations agree.
// Also: every assembled W carries its shift into the factorisation's stamp, and the inertia
// descent never converges from a state whose residual is not finite.
#include <gtest/gtest.h>

#include <cmath>
#include <utility>

#include <Thyra_DetachedVectorView.hpp>
#include <Thyra_TpetraThyraWrappers.hpp>
#include <Tpetra_Core.hpp>
#include <Tpetra_CrsMatrix.hpp>
#include <Tpetra_Map.hpp>
#include <Tpetra_Vector.hpp>

#include "engine/assembly/Assembler.hpp"
#include "engine/effects/SceneTerms.hpp"
#include "solvers/InertiaDescent.hpp"
#include "solvers/SlabModelEvaluator.hpp"
#include "solvers/SymmetricFactorization.hpp"
#include "solvers/TangentShift.hpp"
#include "tests/unit/SmallSlab.hpp"

using namespace gyrify;
using gyrify::small_slab::small_scene;
using gyrify::small_slab::smooth_state;

namespace {

struct Fixture {
  Scene scene = small_scene(true);
  SlabMesh mesh{scene};
  DofMap dofs{mesh, Tpetra::getDefaultComm()};
  Assembler assembler{dofs, scene, scene_terms(dofs, scene)};
  SlabModelEvaluator model{assembler, Teuchos::null};
  RCP<Vector> u = assembler.create_vector();
  Fixture() { smooth_state(dofs, *u, 0.05, 1); }

  // f and W v from one Thyra evaluation at u, with p(0) = [theta] unless theta is NaN.
  void evaluate(double theta, const Vector& v, Vector& f, Vector& Wv) const {
    auto in = model.createInArgs();
    in.set_x(Thyra::createConstVector(Teuchos::rcp_implicit_cast<const Vector>(u), model.get_x_space()));
    // createInArgs carries the nominal p(0): given another vector, or none at all.
    RCP<Thyra::VectorBase<double>> p;
    if (!std::isnan(theta)) {
      p = Thyra::createMember(model.get_p_space(0));
      Thyra::set_ele(0, theta, p.ptr());
    }
    in.set_p(0, p);
    auto out = model.createOutArgs();
    const RCP<Vector> f_owned = Teuchos::rcp(new Vector(f.getMap()));
    out.set_f(Thyra::createVector(f_owned, model.get_f_space()));
    const RCP<Thyra::LinearOpBase<double>> W = model.create_W_op();
    out.set_W_op(W);
    model.evalModel(in, out);
    f.update(1.0, *f_owned, 0.0);
    using TOE = Thyra::TpetraOperatorVectorExtraction<double, LO, GO, Tpetra::Map<>::node_type>;
    TOE::getConstTpetraOperator(W)->apply(v, Wv);
  }

  // || a - b || / || b ||
  static double distance(const Vector& a, const Vector& b) {
    Vector d(a, Teuchos::Copy);
    d.update(-1.0, b, 1.0);
    return d.norm2() / b.norm2();
  }
};

}  // namespace

TEST(SlabModelEvaluator, GrowthIsTheParameter) {
  Fixture f;
  ASSERT_EQ(f.model.Np(), 1);
  EXPECT_EQ(f.model.get_p_space(0)->dim(), 1);
  EXPECT_EQ((*f.model.get_p_names(0))[0], "theta");
  f.model.set_growth(1.3, 0);
  EXPECT_EQ(Thyra::get_ele(*f.model.getNominalValues().get_p(0), 0), 1.3);

  Vector v(f.dofs.owned_map()), r(f.dofs.owned_map()), Kv(f.dofs.owned_map());
  smooth_state(f.dofs, v, 1.0, 7);
  Vector f_model(f.dofs.owned_map()), Wv(f.dofs.owned_map());
  for (double theta : {1.7, std::nan("")}) {
    const Growth g{std::isnan(theta) ? 1.3 : theta, 0};
    f.evaluate(theta, v, f_model, Wv);
    ASSERT_TRUE(f.assembler.residual(*f.u, g, r));
    const RCP<CrsMatrix> K = f.assembler.create_matrix();
    f.assembler.jacobian(*f.u, g, *K);
    K->apply(v, Kv);
    EXPECT_EQ(Fixture::distance(f_model, r), 0.0) << "theta " << g.theta;
    EXPECT_EQ(Fixture::distance(Wv, Kv), 0.0) << "theta " << g.theta;
  }
  // The growth changes the residual: the two evaluations above are not the same by accident.
  Vector r17(f.dofs.owned_map());
  f.assembler.residual(*f.u, Growth{1.7, 0}, r17);
  EXPECT_GT(Fixture::distance(r17, r), 1e-3);
  // The model's own evaluations are at the nominal growth.
  Vector r_model(f.dofs.owned_map());
  ASSERT_TRUE(f.model.residual(*f.u, r_model));
  EXPECT_EQ(Fixture::distance(r_model, r), 0.0);
  EXPECT_EQ(f.model.energy(*f.u), f.assembler.energy(*f.u, Growth{1.3, 0}));
  // In-args made before a change of growth (a NOX group's) see the new one: they share the
  // nominal vector, so the solver and the merit function never evaluate at two growths.
  const auto early = f.model.createInArgs();
  f.model.set_growth(1.5, 1);
  EXPECT_EQ(Thyra::get_ele(*early.get_p(0), 0), 1.5);
}

// Each W the model assembles for NOX (W = alpha M + beta K) carries its shift alpha / beta, and
// the direct route's factorisation of it is stamped with that shift and the inertia of the
// matrix itself: a shifted W is never taken for the plain tangent (solvers/TangentShift.hpp).
TEST(SlabModelEvaluator, EveryAssembledTangentCarriesItsShift) {
  Fixture f;
  using TOE = Thyra::TpetraOperatorVectorExtraction<double, LO, GO, Tpetra::Map<>::node_type>;
  SymmetricFactorization factorization(f.dofs.comm());
  const RCP<Thyra::LinearOpBase<double>> W = f.model.create_W_op();
  EXPECT_TRUE(std::isnan(tangent_shift(Teuchos::rcp_dynamic_cast<const CrsMatrix>(TOE::getConstTpetraOperator(W)))));
  for (const auto& [alpha, beta] : {std::pair{0.0, 1.0}, std::pair{3.0, 2.0}, std::pair{0.0, 1.0}}) {
    auto in = f.model.createInArgs();
    in.set_x(Thyra::createConstVector(Teuchos::rcp_implicit_cast<const Vector>(f.u), f.model.get_x_space()));
    in.set_alpha(alpha);
    in.set_beta(beta);
    auto out = f.model.createOutArgs();
    out.set_W_op(W);
    f.model.evalModel(in, out);
    const auto K = Teuchos::rcp_dynamic_cast<const CrsMatrix>(TOE::getConstTpetraOperator(W), true);
    EXPECT_EQ(tangent_shift(K), alpha / beta);
    ASSERT_TRUE(factorization.factor(*K, tangent_shift(K)));
    EXPECT_EQ(factorization.stamp().shift, alpha / beta);
    EXPECT_EQ(factorization.stamp().plain_tangent_since(factorization.stamp().serial - 1), alpha == 0.0);
  }
}

// A state with an inverted cell (infinite residual) is never a converged descent, not even
// relatively (inf <= rel_tolerance * inf once let such a state through as converged).
TEST(InertiaDescent, NeverConvergesFromAnInfiniteResidual) {
  Fixture f;
  smooth_state(f.dofs, *f.u, 50.0, 2);  // inverts cells (tests/unit/test_assembler.cpp)
  auto r = f.assembler.create_vector();
  ASSERT_FALSE(f.model.residual(*f.u, *r));
  SymmetricFactorization factorization(Tpetra::getDefaultComm());
  const DescentOutcome d =
      inertia_descent(f.model, factorization, f.scene, 1e-8, f.scene.solver.newton.descent_max_iterations, *f.u);
  EXPECT_FALSE(d.converged);
  EXPECT_FALSE(std::isfinite(d.residual_norm));
}
