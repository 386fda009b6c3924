// What is recorded of every accepted growth step (the /steps series, docs/observables.md): each
// observer measures one part of the step, its solve or its state, and hands back the values
// under the schema's names (engine/io/ResultSchema.hpp, namespace step). Only the observers a
// scene calls for exist: the solve and the state always, the surface groups listed in
// observables.compute, the contact pairs with contact on, the stability test with branch
// switching. Collective: every rank observes; rank 0's values are the ones written.
#pragma once

#include <memory>
#include <vector>

#include "engine/dofs/TpetraTypes.hpp"
#include "engine/observables/StepObservables.hpp"

namespace gyrify {

struct Scene;
struct StepRecord;
class SlabModelEvaluator;
class SurfaceProbe;
class SurfaceContactTerm;

class StepObserver {
 public:
  virtual ~StepObserver() = default;
  // Adds this observer's values (and, for the surface, the spectrum) of the accepted state u of
  // step `rec` to `out`. Collective.
  virtual void observe(const StepRecord& rec, const Vector& u, StepObservations& out) const = 0;
};

class StepObservers {
 public:
  // `model` at the growth of the step observed; `contact` nullptr without contact.
  StepObservers(const Scene& scene, const SlabModelEvaluator& model, const SurfaceProbe& surface,
                const SurfaceContactTerm* contact);
  ~StepObservers();

  StepObservations observe(const StepRecord& rec, const Vector& u) const;  // collective

 private:
  std::vector<std::unique_ptr<StepObserver>> observers_;
};

}  // namespace gyrify
