// The terms beyond the growing elastic body, one for each effect the scene enables and nothing
// for the others (a term that is not enabled is never constructed, so it costs nothing):
//   effects.noise (amplitude > 0) -> PerturbationTerm   (engine/assembly/PerturbationTerm.hpp)
//   effects.contact               -> SurfaceContactTerm (engine/contact/SurfaceContactTerm.hpp)
// The one place that knows both the assembly and the contact folder, so that neither includes
// the other: contact implements assembly's AssemblyTerm, the Assembler is given the terms.
#pragma once

#include "engine/assembly/AssemblyTerm.hpp"
#include "engine/dofs/DofMap.hpp"

namespace gyrify {

AssemblyTerms scene_terms(const DofMap& dofs, const Scene& scene);

}  // namespace gyrify
