// theta_c located inside the growth step in which <C^2> first reaches the threshold
// (docs/observables.md, theta_c). At the onset <C^2> often jumps tenfold within one step of the
// schedule (the folds snap), so interpolating between the stored steps knows theta_c only to
// the step. The step is re-solved instead: the bracket [theta_below, theta_above] is bisected
// down to observables.onset_bracket, each trial growth solved by the step solver from the state
// at the bracket's lower end (which follows the branch the schedule followed, as the schedule's
// own cut steps do) and its <C^2> measured; a trial below the threshold becomes the lower end,
// one at or above it the upper end. theta_c is then interpolated inside the final bracket by
// first_crossing (engine/observables/SurfaceObservables.hpp: the one place the crossing is
// defined). The schedule and its stored steps are not touched: the caller restores the growth.
#pragma once

#include <functional>
#include <string>

#include "engine/dofs/TpetraTypes.hpp"
#include "engine/observables/OnsetTracker.hpp"
#include "engine/scene/Scene.hpp"

namespace gyrify {

class StepSolver;

// <C^2> of a state (collective; every rank returns the same).
using CurvatureOf = std::function<double(const Vector&)>;

// Collective. `state_below` is the accepted state at below.theta (<C^2> below the threshold),
// `above` the step that reached it (OnsetTracker::end); `step` the step's index (the perturbation's stream with
// effects.noise.redraw_each_step). Throws StopRequested (solvers/StopRequest.hpp) on a stop signal.
OnsetBracket bracket_onset(StepSolver& solver, const Vector& state_below, OnsetEnd below, OnsetEnd above, int step,
                           const CurvatureOf& mean_sq_curvature, const ObservablesSpec& spec);

}  // namespace gyrify
