#include "solvers/DirectLinearSolver.hpp"

#include <Thyra_LinearOpWithSolveBase.hpp>
#include <Thyra_MultiVectorStdOps.hpp>
#include <Thyra_TpetraThyraWrappers.hpp>
#include <Tpetra_CrsGraph.hpp>
#include <Tpetra_CrsMatrix.hpp>
#include <Tpetra_Map.hpp>
#include <Tpetra_MultiVector.hpp>

#include "solvers/TangentShift.hpp"

namespace gyrify {

namespace {

using TOVE = Thyra::TpetraOperatorVectorExtraction<double, LO, GO, Tpetra::Map<>::node_type>;

// Solves with the shared factorisation of its matrix, refactoring first if another matrix was
// factored since.
class DirectSolveOp : public Thyra::LinearOpWithSolveBase<double> {
 public:
  void initialize(const RCP<const Thyra::LinearOpSourceBase<double>>& source,
                  const RCP<SymmetricFactorization>& factorization) {
    source_ = source;
    op_ = source->getOp();
    K_ = Teuchos::rcp_dynamic_cast<const CrsMatrix>(TOVE::getConstTpetraOperator(op_), true);
    factorization_ = factorization;
    factor();
  }
  RCP<const Thyra::LinearOpSourceBase<double>> release() {
    auto source = source_;
    source_ = Teuchos::null;
    op_ = Teuchos::null;
    K_ = Teuchos::null;
    return source;
  }

  RCP<const Thyra::VectorSpaceBase<double>> range() const override { return op_->range(); }
  RCP<const Thyra::VectorSpaceBase<double>> domain() const override { return op_->domain(); }

 protected:
  // K is symmetric: K^T = K.
  bool opSupportedImpl(Thyra::EOpTransp) const override { return true; }
  void applyImpl(Thyra::EOpTransp transp, const Thyra::MultiVectorBase<double>& X,
                 const Teuchos::Ptr<Thyra::MultiVectorBase<double>>& Y, double alpha, double beta) const override {
    Thyra::apply(*op_, transp, X, Y, alpha, beta);
  }
  bool solveSupportsImpl(Thyra::EOpTransp) const override { return true; }
  bool solveSupportsSolveMeasureTypeImpl(Thyra::EOpTransp, const Thyra::SolveMeasureType&) const override {
    return true;  // a direct solve meets any tolerance
  }
  Thyra::SolveStatus<double> solveImpl(Thyra::EOpTransp, const Thyra::MultiVectorBase<double>& B,
                                       const Teuchos::Ptr<Thyra::MultiVectorBase<double>>& X,
                                       const Teuchos::Ptr<const Thyra::SolveCriteria<double>>) const override {
    Thyra::SolveStatus<double> status;
    if (factorization_->stamp().serial != serial_ || !factorization_->factored()) factor();
    if (!factorization_->factored()) {
      Thyra::assign(X, 0.0);
      status.solveStatus = Thyra::SOLVE_STATUS_UNCONVERGED;
      status.message = factorization_->error();
      return status;
    }
    const auto b = TOVE::getConstTpetraMultiVector(Teuchos::rcpFromRef(B));
    const auto x = TOVE::getTpetraMultiVector(Teuchos::rcpFromPtr(X));
    factorization_->solve(*b, *x);
    status.solveStatus = Thyra::SOLVE_STATUS_CONVERGED;
    status.extraParameters = Teuchos::rcp(new Teuchos::ParameterList);
    status.extraParameters->set("Iteration Count", 0);
    return status;
  }

 private:
  void factor() const {
    factorization_->factor(*K_, tangent_shift(K_));
    serial_ = factorization_->stamp().serial;
  }

  RCP<const Thyra::LinearOpSourceBase<double>> source_;
  RCP<const Thyra::LinearOpBase<double>> op_;
  RCP<const CrsMatrix> K_;
  RCP<SymmetricFactorization> factorization_;
  mutable std::uint64_t serial_ = 0;
};

}  // namespace

DirectSolveFactory::DirectSolveFactory(const RCP<const Comm>& comm, const RCP<const CrsGraph>& reference_pattern)
    : factorization_(Teuchos::rcp(new SymmetricFactorization(comm))) {
  if (!reference_pattern.is_null()) factorization_->fix_pivot_order(*reference_pattern);
}

bool DirectSolveFactory::isCompatible(const Thyra::LinearOpSourceBase<double>& source) const {
  const auto op = TOVE::getConstTpetraOperator(source.getOp());
  return dynamic_cast<const CrsMatrix*>(op.get()) != nullptr;
}

RCP<Thyra::LinearOpWithSolveBase<double>> DirectSolveFactory::createOp() const {
  return Teuchos::rcp(new DirectSolveOp);
}

void DirectSolveFactory::initializeOp(const RCP<const Thyra::LinearOpSourceBase<double>>& source,
                                      Thyra::LinearOpWithSolveBase<double>* op, Thyra::ESupportSolveUse) const {
  Teuchos::dyn_cast<DirectSolveOp>(*op).initialize(source, factorization_);
}

void DirectSolveFactory::initializePreconditionedOp(const RCP<const Thyra::LinearOpSourceBase<double>>& source,
                                                    const RCP<const Thyra::PreconditionerBase<double>>&,
                                                    Thyra::LinearOpWithSolveBase<double>* op,
                                                    Thyra::ESupportSolveUse use) const {
  initializeOp(source, op, use);  // a direct solve needs no preconditioner
}

void DirectSolveFactory::uninitializeOp(Thyra::LinearOpWithSolveBase<double>* op,
                                        RCP<const Thyra::LinearOpSourceBase<double>>* source,
                                        RCP<const Thyra::PreconditionerBase<double>>* prec,
                                        RCP<const Thyra::LinearOpSourceBase<double>>* approx_source,
                                        Thyra::ESupportSolveUse*) const {
  const auto released = Teuchos::dyn_cast<DirectSolveOp>(*op).release();
  if (source) *source = released;
  if (prec) *prec = Teuchos::null;
  if (approx_source) *approx_source = Teuchos::null;
}

RCP<Teuchos::ParameterList> DirectSolveFactory::unsetParameterList() {
  auto old = params_;
  params_ = Teuchos::null;
  return old;
}

}  // namespace gyrify
