// Which linear solver a scene's Newton iterations use on a mesh of a given size (Trilinos-free:
// the memory estimate of `gyrify check` needs it too).
#pragma once

#include <string>

#include "engine/scene/Scene.hpp"

namespace gyrify {

// Unknowns up to which `auto` picks the direct route (the measured crossover).
constexpr long long kDirectMaxDofs = 500000;

// The route in force for this scene on this mesh: gmres | cg | direct (`auto` resolved).
inline std::string linear_method(const Scene& scene, long long num_dofs) {
  const std::string& method = scene.solver.linear.method;
  if (method != "auto") return method;
  return num_dofs <= kDirectMaxDofs ? "direct" : "gmres";
}

}  // namespace gyrify
