#include "solvers/SlabModelEvaluator.hpp"

#include <Thyra_DefaultSpmdVectorSpace.hpp>
#include <Thyra_DetachedVectorView.hpp>
#include <Thyra_TpetraThyraWrappers.hpp>
#include <Tpetra_CrsMatrix.hpp>
#include <Tpetra_Map.hpp>
#include <Tpetra_Vector.hpp>

#include "engine/io/ResultSchema.hpp"
#include "solvers/TangentShift.hpp"

namespace gyrify {

using Thyra::ModelEvaluatorBase;
using TOVE = Thyra::TpetraOperatorVectorExtraction<double, LO, GO, Tpetra::Map<>::node_type>;

SlabModelEvaluator::SlabModelEvaluator(Assembler& assembler, RCP<Thyra::LinearOpWithSolveFactoryBase<double>> W_factory)
    : assembler_(assembler),
      W_factory_(std::move(W_factory)),
      x_space_(Thyra::createVectorSpace<double, LO, GO, Tpetra::Map<>::node_type>(assembler.dofs().owned_map())),
      p_space_(Thyra::locallyReplicatedDefaultSpmdVectorSpace<double>(
          Thyra::convertTpetraToThyraComm(assembler.dofs().comm()), 1)),
      mass_(assembler.lumped_area()) {
  ModelEvaluatorBase::InArgsSetup<double> in;
  in.setModelEvalDescription(description());
  in.set_Np(1);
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
  nominal_.set_p(0, p_ = Thyra::createMember(p_space_));
  set_growth(growth_.theta, growth_.step);
}

void SlabModelEvaluator::set_growth(double theta, int step) {
  // In place: the in-args of every NOX group made from this model share the nominal vector, so
  // they evaluate at the growth in force, as energy() and the merit function do.
  growth_ = Growth{theta, step};
  Thyra::set_ele(0, theta, p_.ptr());
}

RCP<const Thyra::VectorSpaceBase<double>> SlabModelEvaluator::get_p_space(int l) const {
  TEUCHOS_TEST_FOR_EXCEPTION(l != 0, std::out_of_range, "SlabModelEvaluator: one parameter (the growth)");
  return p_space_;
}

RCP<const Teuchos::Array<std::string>> SlabModelEvaluator::get_p_names(int l) const {
  TEUCHOS_TEST_FOR_EXCEPTION(l != 0, std::out_of_range, "SlabModelEvaluator: one parameter (the growth)");
  return Teuchos::rcp(new Teuchos::Array<std::string>(1, schema::step::theta));  // named as in the result
}

double SlabModelEvaluator::energy(const Vector& u) const { return assembler_.energy(u, growth_); }

bool SlabModelEvaluator::residual(const Vector& u, Vector& r) const { return assembler_.residual(u, growth_, r); }

void SlabModelEvaluator::tangent(const Vector& u, CrsMatrix& K) const { assembler_.jacobian(u, growth_, K); }

double SlabModelEvaluator::min_det_F(const Vector& u) const { return assembler_.min_det_F(u, growth_); }

bool SlabModelEvaluator::refresh_couplings(const Vector& u) { return assembler_.update_couplings(u); }

RCP<CrsMatrix> SlabModelEvaluator::create_tangent() const { return assembler_.create_matrix(); }

RCP<Vector> SlabModelEvaluator::create_vector() const { return assembler_.create_vector(); }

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
  out.set_Np_Ng(1, 0);
  out.setSupports(ModelEvaluatorBase::OUT_ARG_f);
  out.setSupports(ModelEvaluatorBase::OUT_ARG_W_op);
  return out;
}

RCP<Thyra::LinearOpBase<double>> SlabModelEvaluator::create_W_op() const {
  RCP<Tpetra::Operator<>> K = assembler_.create_matrix();
  return Thyra::createLinearOp<double, LO, GO, Tpetra::Map<>::node_type>(K);
}

void SlabModelEvaluator::shifted_tangent(const Vector& u, double alpha, double beta, CrsMatrix& K) const {
  shifted_tangent(u, growth_, alpha, beta, K);
}

void SlabModelEvaluator::shifted_tangent(const Vector& u, const Growth& g, double alpha, double beta,
                                         CrsMatrix& K) const {
  assembler_.jacobian(u, g, K);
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
  // The nominal growth unless the caller gives another p(0) (reading that one costs a view).
  Growth g = growth_;
  if (const auto p = in.get_p(0); !p.is_null() && p != p_) g.theta = Thyra::get_ele(*p, 0);

  if (const auto f_thyra = out.get_f(); !f_thyra.is_null()) {
    const RCP<Vector> f = TOVE::getTpetraVector(f_thyra);
    assembler_.residual(*x, g, *f);
    if (!x_dot_thyra.is_null()) f->elementWiseMultiply(1.0, *mass_, *TOVE::getConstTpetraVector(x_dot_thyra), 1.0);
  }
  if (const auto W_thyra = out.get_W_op(); !W_thyra.is_null()) {
    const RCP<CrsMatrix> K = Teuchos::rcp_dynamic_cast<CrsMatrix>(TOVE::getTpetraOperator(W_thyra), true);
    shifted_tangent(*x, g, alpha, beta, *K);
    label_tangent_shift(K, alpha / beta);
  }
}

}  // namespace gyrify
