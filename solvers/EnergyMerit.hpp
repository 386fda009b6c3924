// The energy W(u) as NOX merit function: a line search on it accepts only steps that lower the
// energy, so pseudo-transient steps move towards a minimum, never onto a saddle.
//   f(u) = W(u),  grad f = R(u),  slope along d = R . d,  model m(d) = W + R.d + d.K d / 2
#pragma once

#include <NOX_MeritFunction_Generic.H>

namespace gyrify {

class SlabModelEvaluator;

// W at the model's nominal growth.
class EnergyMerit : public NOX::MeritFunction::Generic {
 public:
  explicit EnergyMerit(const SlabModelEvaluator& model) : model_(model) {}

  double computef(const NOX::Abstract::Group& grp) const override;
  void computeGradient(const NOX::Abstract::Group& grp, NOX::Abstract::Vector& result) const override;
  double computeSlope(const NOX::Abstract::Vector& dir, const NOX::Abstract::Group& grp) const override;
  double computeQuadraticModel(const NOX::Abstract::Vector& dir, const NOX::Abstract::Group& grp) const override;
  void computeQuadraticMinimizer(const NOX::Abstract::Group& grp, NOX::Abstract::Vector& result) const override;
  const std::string& name() const override { return name_; }

 private:
  const SlabModelEvaluator& model_;
  std::string name_ = "energy";
};

}  // namespace gyrify
