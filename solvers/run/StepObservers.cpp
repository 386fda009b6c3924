#include "solvers/run/StepObservers.hpp"

#include <Tpetra_Vector.hpp>

#include "engine/contact/SurfaceContactTerm.hpp"
#include "engine/io/ResultSchema.hpp"
#include "engine/scene/Scene.hpp"
#include "solvers/GrowthContinuation.hpp"
#include "solvers/SlabModelEvaluator.hpp"
#include "solvers/run/SurfaceProbe.hpp"

namespace gyrify {

namespace step = schema::step;

namespace {

// How the step was solved: the schedule's place and the solve's counts, over all its attempts.
class SolveObserver : public StepObserver {
 public:
  void observe(const StepRecord& r, const Vector&, StepObservations& out) const override {
    const StepOutcome& s = r.outcome;
    out.series.insert({{step::theta, r.theta},
                       {step::increment, r.increment},
                       {step::newton_iterations, s.newton_iterations},
                       {step::linear_iterations, s.linear_iterations},
                       {step::descent_iterations, s.descent_iterations},
                       {step::converged_by_descent, s.converged_by_descent ? 1.0 : 0.0},
                       {step::cuts, r.cuts},
                       {step::wall_seconds, r.wall_seconds},
                       {step::residual_norm, s.residual_norm},
                       {step::negative_eigenvalues, double(s.negative_eigenvalues)}});
  }
};

// The state's energy and its least det F (every quadrature point: the invariant det F > 0).
class StateObserver : public StepObserver {
 public:
  explicit StateObserver(const SlabModelEvaluator& model) : model_(model) {}
  void observe(const StepRecord&, const Vector& u, StepObservations& out) const override {
    out.series[step::energy] = model_.energy(u);
    out.series[step::min_det_F] = model_.min_det_F(u);
  }

 private:
  const SlabModelEvaluator& model_;
};

// The groups of observables.compute measured on the deformed surface (SurfaceProbe).
class SurfaceObserver : public StepObserver {
 public:
  explicit SurfaceObserver(const SurfaceProbe& probe) : probe_(probe) {}
  void observe(const StepRecord&, const Vector& u, StepObservations& out) const override {
    StepObservations surface = probe_.observe(u);
    out.series.insert(surface.series.begin(), surface.series.end());
    out.spectrum = std::move(surface.spectrum);
  }

 private:
  const SurfaceProbe& probe_;
};

// The node-segment pairs within the contact distance at the state (the contact term's last
// refresh of them).
class ContactObserver : public StepObserver {
 public:
  explicit ContactObserver(const SurfaceContactTerm& contact) : contact_(contact) {}
  void observe(const StepRecord&, const Vector&, StepObservations& out) const override {
    out.series[step::active_contacts] = contact_.active_pairs();
  }

 private:
  const SurfaceContactTerm& contact_;
};

// The stability test of branch switching (solver.branch_switching).
class BranchObserver : public StepObserver {
 public:
  void observe(const StepRecord& r, const Vector&, StepObservations& out) const override {
    out.series[step::stability_tested] = r.branch.tested ? 1.0 : 0.0;
    // 0 where the stiffness was not tested or found positive definite
    out.series[step::negative_eigenvalue] = r.branch.eigenvalue < 0.0 ? r.branch.eigenvalue : 0.0;
    out.series[step::branch_switched] = r.branch.switched ? 1.0 : 0.0;
  }
};

// A surface group is asked for (the bifurcation group is no step value).
bool wants_surface(const ObservablesSpec& spec) {
  for (const char* group : schema::group::all)
    if (group != std::string(schema::group::bifurcation) && spec.wants(group)) return true;
  return false;
}

}  // namespace

StepObservers::StepObservers(const Scene& scene, const SlabModelEvaluator& model, const SurfaceProbe& surface,
                             const SurfaceContactTerm* contact) {
  observers_.push_back(std::make_unique<SolveObserver>());
  observers_.push_back(std::make_unique<StateObserver>(model));
  if (wants_surface(scene.observables)) observers_.push_back(std::make_unique<SurfaceObserver>(surface));
  if (contact) observers_.push_back(std::make_unique<ContactObserver>(*contact));
  if (scene.solver.branch_switching) observers_.push_back(std::make_unique<BranchObserver>());
}

StepObservers::~StepObservers() = default;

StepObservations StepObservers::observe(const StepRecord& rec, const Vector& u) const {
  StepObservations out;
  for (const auto& observer : observers_) observer->observe(rec, u, out);
  return out;
}

}  // namespace gyrify
