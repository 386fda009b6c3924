#include "engine/effects/SceneTerms.hpp"

#include "engine/assembly/PerturbationTerm.hpp"
#include "engine/contact/SurfaceContactTerm.hpp"

namespace gyrify {

AssemblyTerms scene_terms(const DofMap& dofs, const Scene& scene) {
  AssemblyTerms terms;
  if (scene.effects.noise.enabled && scene.effects.noise.amplitude > 0.0)
    terms.push_back(std::make_unique<PerturbationTerm>(dofs, scene));
  if (scene.effects.contact.enabled) terms.push_back(std::make_unique<SurfaceContactTerm>(dofs, scene));
  return terms;
}

}  // namespace gyrify
