// The one seam between the discrete problem and NOX: a Thyra model evaluator over Tpetra that
// fills f or W only when asked (after Trilinos' ME_Tpetra_1DFEM example).
//   f(x, x_dot) = R(x) + M x_dot              (M: lumped reference area, diagonal)
//   W           = alpha M + beta dR/dx
// With x_dot = 0 (alpha = 0, beta = 1) this is the static residual and its tangent; NOX's
// pseudo-transient solver sets alpha = 1/delta to take damped steps (M/delta + K) dx = -R.
// This header includes Thyra: only solvers/ sees it.
#pragma once

#include <Thyra_StateFuncModelEvaluatorBase.hpp>

#include "engine/assembly/Assembler.hpp"

namespace gyrify {

class SlabModelEvaluator : public Thyra::StateFuncModelEvaluatorBase<double> {
 public:
  SlabModelEvaluator(const Assembler& assembler, RCP<Thyra::LinearOpWithSolveFactoryBase<double>> W_factory);

  void set_nominal_x(const Vector& x);
  // W = beta K(u) + alpha M (collective).
  void shifted_tangent(const Vector& u, double alpha, double beta, CrsMatrix& W) const;
  // alpha / beta of the last W assembled (0: the plain tangent; NOX's pseudo-transient steps
  // shift it by M / delta).
  double last_W_shift() const { return last_W_shift_; }
  const Assembler& assembler() const { return assembler_; }
  // Tpetra view of a NOX/Thyra vector of this model's space.
  static RCP<const Vector> tpetra(const Thyra::VectorBase<double>& v);

  RCP<const Thyra::VectorSpaceBase<double>> get_x_space() const override { return x_space_; }
  RCP<const Thyra::VectorSpaceBase<double>> get_f_space() const override { return x_space_; }
  Thyra::ModelEvaluatorBase::InArgs<double> getNominalValues() const override { return nominal_; }
  Thyra::ModelEvaluatorBase::InArgs<double> createInArgs() const override;
  RCP<Thyra::LinearOpBase<double>> create_W_op() const override;
  RCP<const Thyra::LinearOpWithSolveFactoryBase<double>> get_W_factory() const override { return W_factory_; }

 private:
  Thyra::ModelEvaluatorBase::OutArgs<double> createOutArgsImpl() const override;
  void evalModelImpl(const Thyra::ModelEvaluatorBase::InArgs<double>& in,
                     const Thyra::ModelEvaluatorBase::OutArgs<double>& out) const override;

  const Assembler& assembler_;
  RCP<Thyra::LinearOpWithSolveFactoryBase<double>> W_factory_;
  RCP<const Thyra::VectorSpaceBase<double>> x_space_;
  RCP<Vector> mass_;
  Thyra::ModelEvaluatorBase::InArgs<double> nominal_;
  mutable double last_W_shift_ = 0.0;
};

}  // namespace gyrify
