#include "solvers/EnergyMerit.hpp"

#include <NOX_Abstract_Group.H>
#include <NOX_Thyra_Vector.H>
#include <Tpetra_Vector.hpp>

#include "solvers/SlabModelEvaluator.hpp"

namespace gyrify {

namespace {
const Thyra::VectorBase<double>& thyra(const NOX::Abstract::Vector& v) {
  return dynamic_cast<const NOX::Thyra::Vector&>(v).getThyraVector();
}
}  // namespace

double EnergyMerit::computef(const NOX::Abstract::Group& grp) const {
  return model_.energy(*SlabModelEvaluator::tpetra(thyra(grp.getX())));
}

void EnergyMerit::computeGradient(const NOX::Abstract::Group& grp, NOX::Abstract::Vector& result) const {
  result = grp.getF();
}

double EnergyMerit::computeSlope(const NOX::Abstract::Vector& dir, const NOX::Abstract::Group& grp) const {
  return grp.getF().innerProduct(dir);
}

double EnergyMerit::computeQuadraticModel(const NOX::Abstract::Vector& dir, const NOX::Abstract::Group& grp) const {
  Teuchos::RCP<NOX::Abstract::Vector> Kd = dir.clone(NOX::ShapeCopy);
  grp.applyJacobian(dir, *Kd);
  return computef(grp) + grp.getF().innerProduct(dir) + 0.5 * dir.innerProduct(*Kd);
}

void EnergyMerit::computeQuadraticMinimizer(const NOX::Abstract::Group& grp, NOX::Abstract::Vector& result) const {
  const NOX::Abstract::Vector& g = grp.getF();
  Teuchos::RCP<NOX::Abstract::Vector> Kg = g.clone(NOX::ShapeCopy);
  grp.applyJacobian(g, *Kg);
  const double curvature = g.innerProduct(*Kg);
  result.update(curvature > 0.0 ? -g.innerProduct(g) / curvature : -1.0, g, 0.0);
}

}  // namespace gyrify
