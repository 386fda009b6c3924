// Which linear solver a scene's Newton iterations use on a mesh of a given size (Trilinos-free:
// the memory estimate of `gyrify check` needs it too).
#pragma once

#include "engine/scene/Scene.hpp"

namespace gyrify {

// Unknowns up to which `auto` picks the direct route (the measured crossover).
constexpr long long kDirectMaxDofs = 500000;

// The route in force for this scene on this mesh: gmres, cg or direct (`auto` resolved).
inline LinearMethod linear_method(const Scene& scene, long long num_dofs) {
  const LinearMethod method = scene.solver.linear.method;
  if (method != LinearMethod::automatic) return method;
  return num_dofs <= kDirectMaxDofs ? LinearMethod::direct : LinearMethod::gmres;
}

}  // namespace gyrify
