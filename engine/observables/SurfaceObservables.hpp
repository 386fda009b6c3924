// Per-step observables of the deformed top surface (docs/physics.md, What is measured): contour length, mean
// squared curvature, cortical thickness (mean, in sulci, in gyri) and the spectrum of u_y along
// the top surface with its mean wavenumber and wavelength; and theta_c, the first growth at which
// a series reaches a threshold. Pure functions: no Trilinos, no MPI (give them the whole surface).
//
// The top surface and the interface are closed periodic polylines: after the last node comes
// node 0 shifted by (width, 0), before node 0 the last node shifted by (-width, 0).
#pragma once

#include <cstddef>
#include <functional>
#include <vector>

namespace gyrify {

struct SurfaceGeometry {
  double width = 0.0;             // L_b, the period in x (reference)
  std::vector<double> X;          // reference x of the n top-surface nodes, increasing, within one
                                  // period (X[n-1] < X[0] + L_b); uniform or following the cortex
  std::vector<double> top;        // deformed top-surface positions, 2 per node (x, y)
  std::vector<double> interface;  // deformed gray/white interface positions, 2 per node, same
                                  // columns (any count >= 2 is accepted)
  std::vector<double> top_uy;     // u_y of the top-surface nodes (spectrum, material coordinate)
  double fold_depth = 0.0;        // the shallowest sulcus that count_folds counts [cm]
};

struct SurfaceObservables {
  double contour_length = 0.0;     // sum of the segment lengths over one period
  double mean_sq_curvature = 0.0;  // length-weighted mean of k^2 (cm^-2)
  double mean_thickness = 0.0;     // length-weighted mean of the local thickness
  double sulcal_thickness = 0.0;   // ... over nodes with k > 0 (NaN if none)
  double gyral_thickness = 0.0;    // ... over nodes with k < 0 (NaN if none)
  double mean_wavenumber = 0.0;    // sum k |h_k|^2 / sum |h_k|^2, k = 2 pi m / L_b (NaN if all 0)
  double mean_wavelength = 0.0;    // 2 pi / mean_wavenumber (NaN if the spectrum is all zero)
  std::vector<double> spectrum;    // |h_m|^2 for m = 1 .. N/2 (index 0 -> mode 1); N = n on uniform
                                   // nodes, L_b / (smallest spacing) otherwise (resampled)
  double folds = 0.0;              // sulci: count_folds
};

// Which groups measure_surface computes; the others are left NaN (spectrum: empty). The
// thickness in sulci and gyri needs the curvature's sign, which is then computed either way.
struct SurfaceSelection {
  bool contour_length = true;
  bool curvature = true;  // mean_sq_curvature
  bool thickness = true;  // mean, sulcal and gyral thickness (the costliest: O(n m))
  bool spectrum = true;   // spectrum, mean_wavenumber, mean_wavelength (O(n^2))
  bool folds = true;      // folds (O(n))
};

// A share of the two costly loops (the thickness search over top nodes, the Fourier modes) for
// computing them in parallel: the caller runs measure_surface on `parts` processes with the
// same surface, each with its `part`, and `sum` adds a vector over all of them in place (an
// MPI all-reduce; the engine stays free of MPI). Every part then holds the same observables.
struct SurfaceShare {
  std::size_t part = 0;
  std::size_t parts = 1;
  std::function<void(std::vector<double>&)> sum;  // empty when parts == 1
};

// Throws std::invalid_argument on inconsistent sizes, n < 3, width <= 0 or X not increasing within a period.
SurfaceObservables measure_surface(const SurfaceGeometry& g, const SurfaceSelection& what = {},
                                   const SurfaceShare& share = {});

// Per-node pieces of measure_surface (same conventions), exposed for tests and output.
// Signed Menger curvature of the top polyline: > 0 in a valley seen from above (sulcus).
std::vector<double> surface_curvature(const SurfaceGeometry& g);
// Node weights l_i = half the lengths of the two top segments at node i.
std::vector<double> surface_node_weights(const SurfaceGeometry& g);
// The number of sulci of the top surface: minima of its height y whose depth below the crests
// on both sides is at least a tenth of max y - min y and at least g.fold_depth (0 when flat).
int count_folds(const SurfaceGeometry& g);
// Distance from each top node to the (periodic) deformed interface polyline; with a share, only
// the nodes i = part (mod parts), the others 0.
std::vector<double> surface_thickness(const SurfaceGeometry& g, const SurfaceShare& share = {});

// theta_c: the first growth at which series reaches threshold (series >= threshold), interpolated
// between the step before and the step that reaches it: linearly in the series, or (geometric)
// linearly in its logarithm where both samples are positive, which is exact for a series that
// grows exponentially between the two steps (docs/accuracy.md, The increment and theta_c);
// theta[0] if series[0] already does; NaN if never (or empty). Non-finite samples never count as
// reaching it; if the sample before the crossing is not finite, the crossing step's theta is
// returned. Throws std::invalid_argument if the sizes differ.
double first_crossing(const std::vector<double>& theta, const std::vector<double>& series, double threshold,
                      bool geometric = false);
// Whether one sample reaches the threshold: value >= threshold (false for NaN, true for +inf).
inline bool reaches_threshold(double value, double threshold) { return value >= threshold; }

}  // namespace gyrify
