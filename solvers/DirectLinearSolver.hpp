// The direct route of the Newton linear solves (solver.linear.method: direct): a Thyra
// linear-solve factory whose operators solve with the MUMPS L D L^T factorisation of the Jacobian
// (SymmetricFactorization). NOX's Thyra group hands it each new Jacobian through initializeOp;
// all operators it makes share one factorisation object, so the symbolic analysis is kept from one
// Newton iteration, NOX solve and growth step to the next while the sparsity pattern holds. An
// operator whose matrix is no longer the one factored (another operator was initialised since)
// factors its own again before it solves. The inertia of the last factorisation is readable
// through factorization().
// This header includes Thyra: only solvers/ sees it.
#pragma once

#include <Thyra_LinearOpWithSolveFactoryBase.hpp>

#include "solvers/SymmetricFactorization.hpp"

namespace gyrify {

class DirectSolveFactory : public Thyra::LinearOpWithSolveFactoryBase<double> {
 public:
  // Every factorisation uses the fill-reducing pivot order of `reference_pattern` (the Jacobian's
  // graph in the reference configuration; SymmetricFactorization::fix_pivot_order); without it,
  // each pattern is ordered on its own.
  explicit DirectSolveFactory(const RCP<const Comm>& comm,
                              const RCP<const CrsGraph>& reference_pattern = Teuchos::null);

  SymmetricFactorization& factorization() const { return *factorization_; }

  bool isCompatible(const Thyra::LinearOpSourceBase<double>& source) const override;
  RCP<Thyra::LinearOpWithSolveBase<double>> createOp() const override;
  void initializeOp(const RCP<const Thyra::LinearOpSourceBase<double>>& source,
                    Thyra::LinearOpWithSolveBase<double>* op, Thyra::ESupportSolveUse use) const override;
  void initializePreconditionedOp(const RCP<const Thyra::LinearOpSourceBase<double>>& source,
                                  const RCP<const Thyra::PreconditionerBase<double>>& prec,
                                  Thyra::LinearOpWithSolveBase<double>* op, Thyra::ESupportSolveUse use) const override;
  void uninitializeOp(Thyra::LinearOpWithSolveBase<double>* op, RCP<const Thyra::LinearOpSourceBase<double>>* source,
                      RCP<const Thyra::PreconditionerBase<double>>* prec,
                      RCP<const Thyra::LinearOpSourceBase<double>>* approx_source,
                      Thyra::ESupportSolveUse* use) const override;

  void setParameterList(const RCP<Teuchos::ParameterList>& list) override { params_ = list; }
  RCP<Teuchos::ParameterList> getNonconstParameterList() override { return params_; }
  RCP<Teuchos::ParameterList> unsetParameterList() override;

 private:
  RCP<SymmetricFactorization> factorization_;
  RCP<Teuchos::ParameterList> params_;
};

}  // namespace gyrify
