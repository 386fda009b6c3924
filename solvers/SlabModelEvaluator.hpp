// The one seam between the discrete problem and the solvers: a Thyra model evaluator over Tpetra
// that fills f or W only when asked (after Trilinos' ME_Tpetra_1DFEM example).
//   f(x, x_dot; p) = R(x; theta) + M x_dot           (M: lumped reference area, diagonal)
//   W              = alpha M + beta dR/dx
// With x_dot = 0 (alpha = 0, beta = 1) this is the static residual and its tangent; NOX's
// pseudo-transient solver sets alpha = 1/delta to take damped steps (M/delta + K) dx = -R.
// The growth is the model's parameter p(0) = [theta] (with the step counter beside it, for noise
// redrawn at every step): the continuation sets its nominal value, an InArgs p(0) overrides it
// for one evaluation, and the evaluations below (energy, residual, tangent) are at the nominal
// growth. The Jacobian's graph follows the contact pairs through refresh_couplings.
// This header includes Thyra: only solvers/ sees it.
#pragma once

#include <Thyra_StateFuncModelEvaluatorBase.hpp>

#include "engine/assembly/Assembler.hpp"

namespace gyrify {

class SlabModelEvaluator : public Thyra::StateFuncModelEvaluatorBase<double> {
 public:
  SlabModelEvaluator(Assembler& assembler, RCP<Thyra::LinearOpWithSolveFactoryBase<double>> W_factory);

  void set_nominal_x(const Vector& x);
  // The nominal growth parameter.
  void set_growth(double theta, int step);

  // Collective, at the nominal growth.
  double energy(const Vector& u) const;
  bool residual(const Vector& u, Vector& r) const;  // false if a cell is inverted
  void tangent(const Vector& u, CrsMatrix& K) const;
  double min_det_F(const Vector& u) const;
  // W = beta K(u) + alpha M. The W of evalModel (NOX) is labelled with its shift alpha / beta
  // (solvers/TangentShift.hpp).
  void shifted_tangent(const Vector& u, double alpha, double beta, CrsMatrix& W) const;
  // Rebuilds the Jacobian's graph for the contact pairs near each other at u; true if it changed
  // (W operators made before stay on the old graph). Collective.
  bool refresh_couplings(const Vector& u);
  RCP<CrsMatrix> create_tangent() const;  // on the current graph
  RCP<Vector> create_vector() const;      // on the owned DOF map, zero
  const Assembler& assembler() const { return assembler_; }
  // Tpetra view of a NOX/Thyra vector of this model's space.
  static RCP<const Vector> tpetra(const Thyra::VectorBase<double>& v);

  RCP<const Thyra::VectorSpaceBase<double>> get_x_space() const override { return x_space_; }
  RCP<const Thyra::VectorSpaceBase<double>> get_f_space() const override { return x_space_; }
  RCP<const Thyra::VectorSpaceBase<double>> get_p_space(int l) const override;
  RCP<const Teuchos::Array<std::string>> get_p_names(int l) const override;
  Thyra::ModelEvaluatorBase::InArgs<double> getNominalValues() const override { return nominal_; }
  Thyra::ModelEvaluatorBase::InArgs<double> createInArgs() const override;
  RCP<Thyra::LinearOpBase<double>> create_W_op() const override;
  RCP<const Thyra::LinearOpWithSolveFactoryBase<double>> get_W_factory() const override { return W_factory_; }

 private:
  Thyra::ModelEvaluatorBase::OutArgs<double> createOutArgsImpl() const override;
  void evalModelImpl(const Thyra::ModelEvaluatorBase::InArgs<double>& in,
                     const Thyra::ModelEvaluatorBase::OutArgs<double>& out) const override;
  void shifted_tangent(const Vector& u, const Growth& g, double alpha, double beta, CrsMatrix& W) const;

  Assembler& assembler_;
  RCP<Thyra::LinearOpWithSolveFactoryBase<double>> W_factory_;
  RCP<const Thyra::VectorSpaceBase<double>> x_space_, p_space_;
  RCP<Vector> mass_;
  Growth growth_;
  RCP<Thyra::VectorBase<double>> p_;  // the nominal p(0) = [growth_.theta], shared by every in-args made
  Thyra::ModelEvaluatorBase::InArgs<double> nominal_;
};

}  // namespace gyrify
