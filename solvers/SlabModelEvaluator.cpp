#include "solvers/SlabModelEvaluator.hpp"

#include <Thyra_TpetraThyraWrappers.hpp>
#include <Tpetra_CrsMatrix.hpp>
#include <Tpetra_Map.hpp>
#include <Tpetra_Vector.hpp>

namespace gyrify {

using Thyra::ModelEvaluatorBase;
using TOVE = Thyra::TpetraOperatorVectorExtraction<double, LO, GO, Tpetra::Map<>::node_type>;

SlabModelEvaluator::SlabModelEvaluator(const Assembler& assembler,
                                       RCP<Thyra::LinearOpWithSolveFactoryBase<double>> W_factory)
    : assembler_(assembler),
      W_factory_(std::move(W_factory)),
      x_space_(Thyra::createVectorSpace<double, LO, GO, Tpetra::Map<>::node_type>(assembler.dofs().owned_map())),
      mass_(assembler.lumped_area()) {
  ModelEvaluatorBase::InArgsSetup<double> in;
  in.setModelEvalDescription(description());
  in.setSupports(ModelEvaluatorBase::IN_ARG_x);
  in.setSupports(ModelEvaluatorBase::IN_ARG_x_dot);
  in.setSupports(ModelEvaluatorBase::IN_ARG_alpha);
  in.setSupports(ModelEvaluatorBase::IN_ARG_beta);
  in.setSupports(ModelEvaluatorBase::IN_ARG_t);
  nominal_ = in;
  // Steady state by default: W = dR/dx (Thyra leaves beta at 0 unless it is set).
  nominal_.set_alpha(0.0);
  nominal_.set_beta(1.0);
  nominal_.set_t(0.0);
  set_nominal_x(*assembler.create_vector());
}

void SlabModelEvaluator::set_nominal_x(const Vector& x) {
  auto copy = Teuchos::rcp(new Vector(x, Teuchos::Copy));
  nominal_.set_x(Thyra::createVector(copy, x_space_));
}

RCP<const Vector> SlabModelEvaluator::tpetra(const Thyra::VectorBase<double>& v) {
  return TOVE::getConstTpetraVector(Teuchos::rcpFromRef(v));
}

ModelEvaluatorBase::InArgs<double> SlabModelEvaluator::createInArgs() const {
  ModelEvaluatorBase::InArgsSetup<double> in(nominal_);
  return in;
}

ModelEvaluatorBase::OutArgs<double> SlabModelEvaluator::createOutArgsImpl() const {
  ModelEvaluatorBase::OutArgsSetup<double> out;
  out.setModelEvalDescription(description());
  out.setSupports(ModelEvaluatorBase::OUT_ARG_f);
  out.setSupports(ModelEvaluatorBase::OUT_ARG_W_op);
  return out;
}

RCP<Thyra::LinearOpBase<double>> SlabModelEvaluator::create_W_op() const {
  RCP<Tpetra::Operator<>> K = assembler_.create_matrix();
  return Thyra::createLinearOp<double, LO, GO, Tpetra::Map<>::node_type>(K);
}

void SlabModelEvaluator::shifted_tangent(const Vector& u, double alpha, double beta, CrsMatrix& K) const {
  assembler_.jacobian(u, K);
  last_W_shift_ = alpha / beta;
  if (beta == 1.0 && alpha == 0.0) return;
  K.resumeFill();
  if (beta != 1.0) K.scale(beta);
  if (alpha != 0.0) {
    const Map& rows = *K.getRowMap();
    const Map& cols = *K.getColMap();
    const auto m = mass_->getData(0);
    for (LO r = 0; r < LO(rows.getNodeNumElements()); ++r) {
      const LO c = cols.getLocalElement(rows.getGlobalElement(r));
      const double v = alpha * m[r];
      K.sumIntoLocalValues(r, Teuchos::ArrayView<const LO>(&c, 1), Teuchos::ArrayView<const double>(&v, 1));
    }
  }
  K.fillComplete();
}

void SlabModelEvaluator::evalModelImpl(const ModelEvaluatorBase::InArgs<double>& in,
                                       const ModelEvaluatorBase::OutArgs<double>& out) const {
  const RCP<const Vector> x = TOVE::getConstTpetraVector(in.get_x());
  const RCP<const Thyra::VectorBase<double>> x_dot_thyra =
      in.supports(ModelEvaluatorBase::IN_ARG_x_dot) ? in.get_x_dot() : Teuchos::null;
  const double alpha = in.supports(ModelEvaluatorBase::IN_ARG_alpha) ? in.get_alpha() : 0.0;
  const double beta = in.supports(ModelEvaluatorBase::IN_ARG_beta) ? in.get_beta() : 1.0;

  if (const auto f_thyra = out.get_f(); !f_thyra.is_null()) {
    const RCP<Vector> f = TOVE::getTpetraVector(f_thyra);
    assembler_.residual(*x, *f);
    if (!x_dot_thyra.is_null()) f->elementWiseMultiply(1.0, *mass_, *TOVE::getConstTpetraVector(x_dot_thyra), 1.0);
  }
  if (const auto W_thyra = out.get_W_op(); !W_thyra.is_null()) {
    const RCP<CrsMatrix> K = Teuchos::rcp_dynamic_cast<CrsMatrix>(TOVE::getTpetraOperator(W_thyra), true);
    shifted_tangent(*x, alpha, beta, *K);
  }
}

}  // namespace gyrify
