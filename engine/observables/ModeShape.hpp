// The shape of a critical mode (docs/observables.md, The critical mode): its normalisation and
// the wavelength of its dominant Fourier mode along the top surface. Pure functions: no Trilinos,
// no MPI (give them the whole field, global mesh order, 2 values per node like a displacement).
#pragma once

#include <vector>

#include "engine/mesh/SlabMesh.hpp"

namespace gyrify {

struct ModeWavelength {
  int n = 0;                // the dominant Fourier mode along the top surface (largest |h_n|^2, n >= 1)
  double wavelength = 0.0;  // L_b / n (cm)
};

// Scales `mode` so that v_y = +1 at its crest: the first top-surface node in x whose |v_y| is
// within 1e-6 of the largest there (so max |v_y| over the top surface is 1 to 1e-6; the tie
// keeps the choice from depending on round-off where crests and troughs are equally high, as in
// a periodic box). A crest is a fold rising out of the surface. Throws std::invalid_argument on a field of the
// wrong size or one whose top surface does not move.
void normalise_mode(const SlabMesh& mesh, std::vector<double>& mode);

// The dominant mode of v_y along the top surface in the material coordinate, from the spectrum of
// measure_surface (on non-uniform columns: resampled by linear interpolation in X).
ModeWavelength mode_wavelength(const SlabMesh& mesh, const std::vector<double>& mode);

}  // namespace gyrify
