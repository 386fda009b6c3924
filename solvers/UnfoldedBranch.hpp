// theta_bifurcation: the growth at which the tangent stiffness of the unfolded branch loses
// positive definiteness (a second estimate of the folding onset, independent of the curvature
// threshold of theta_c; docs/observables.md).
//
// The unfolded branch is the scene's state without the perturbation forces and without
// contact, followed by line-search Newton only (pseudo-transient steps would descend the energy
// off the branch once it is unstable). With A = 0 it stays exactly flat past the bifurcation.
// Along it K is probed for a negative eigenvalue every `probe` of growth
// from `first_probe` on (K is taken as positive definite at growth.start, the ungrown body);
// the first probe that finds one brackets the loss of positive definiteness with the last that
// did not, and the bracket is bisected down to observables.bifurcation_tolerance, each trial state solved again from
// the state at the bracket's lower end. theta_bifurcation is the final bracket's midpoint. If the
// branch is lost inside the bracket (Newton fails where the tangent is nearly singular, two fold
// modes of an uneven cortex crossing zero together), the bracket reached stands, wider than the
// tolerance, and the reason says so: its ends are still states of the branch, positive definite
// and indefinite. The narrowed bracket is then crossed once more from its lower end in one step:
// a trial across a wide interval can converge to an equilibrium of another branch (a saddle,
// whose negative eigenvalue is not small), and if the branch followed is positive definite at the
// upper end, the search goes on beyond it (the reason names each such upper end; an uneven cortex
// whose fold grows smoothly, without losing stability, has no theta_bifurcation). At the
// bracket's upper end (the first state known indefinite) the critical mode is computed
// (solvers/CriticalMode.hpp): the eigenvector whose eigenvalue just crossed zero, normalised
// (engine/observables/ModeShape.hpp), with the wavelength of its dominant Fourier mode.
#pragma once

#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "engine/dofs/DofMap.hpp"
#include "engine/scene/Scene.hpp"

namespace gyrify {

struct BifurcationEstimate {
  double theta = 0.0;                                      // theta_bifurcation (NaN when not found; see reason)
  double low = std::numeric_limits<double>::quiet_NaN();   // the final bracket: positive definite
  double high = std::numeric_limits<double>::quiet_NaN();  // at low, indefinite at high
  std::string reason;                                      // how it was found, or why it was not
  std::vector<double> thetas;                              // every growth at which lambda was computed, in order
  std::vector<double> eigenvalues;                         // the negative eigenvalue of (K, M) nearest zero there
                                                           // (E / cm^2); NaN where K was positive definite
  std::vector<double> negative_counts;                     // eigenvalues below zero there (the inertia; NaN off
                                                           // the direct route)
  int eigen_iterations = 0;                                // Krylov-Schur iterations in all (one inner solve each)
  int factorizations = 0;                                  // inertia probes (one factorisation each)
  std::string method;                                      // schema::bifurcation_method: inertia | eigensolver | failed
  // The critical mode at the final bracket's upper end; NaN and empty without one (the reason
  // then says why).
  double mode_eigenvalue = std::numeric_limits<double>::quiet_NaN();  // E / cm^2, < 0
  double mode_residual = std::numeric_limits<double>::quiet_NaN();    // CriticalEigenpair::residual
  double mode_theta = std::numeric_limits<double>::quiet_NaN();       // the growth of the mode (upper end)
  double wavelength = std::numeric_limits<double>::quiet_NaN();       // L_b / n of its dominant mode n
  std::vector<double> mode;  // rank 0: 2 per mesh node, global order (normalise_mode); else empty
};

struct BifurcationSearch {
  double first_probe = 0.0;  // growth of the first probe (<= growth.start: start + probe)
  double theta_max = 2.5;    // follow the branch up to here at most
  double probe = 0.05;       // growth between probes
  // Told after every probe: the growth the branch is known positive definite to, and the growth
  // probed (for progress lines). Optional.
  std::function<void(double theta_lo, double theta_probed)> on_probe;
};

// Collective over the DofMap's communicator.
BifurcationEstimate find_bifurcation(const DofMap& dofs, const Scene& scene, const BifurcationSearch& search);

// How far past theta_c the run's search follows the unfolded branch (estimate_bifurcation).
constexpr double kBranchBeyondOnset = 0.25;

// The run's theta_bifurcation once its theta_c is known (NaN: not reached). The unfolded branch
// needs following only past the bifurcation, which comes before the folds are deep enough for
// theta_c: the search goes at most a quarter of growth beyond theta_c, and probing starts a
// little before theta_c, on the growth grid (K is positive definite until then in every case
// seen; docs/observables.md). An optional analysis: a search that throws gives theta = NaN,
// method schema::bifurcation_method::failed and the error as the reason; a stop request
// (StopRequested, solvers/StopRequest.hpp) is not a failure and propagates. Collective.
BifurcationEstimate estimate_bifurcation(const DofMap& dofs, const Scene& scene, double theta_c,
                                         std::function<void(double, double)> on_probe = {});

}  // namespace gyrify
