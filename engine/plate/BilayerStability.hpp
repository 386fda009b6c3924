// Linear stability of the growing homogeneous bilayer (docs/bilayer_stability.md): a gray-matter
// layer of thickness T on white matter, a slab periodic in x of width L_b and height H, clamped at
// y = 0, free on top, growing by F_g = diag(theta, 1) in the gray matter. Its flat pre-buckled
// state is uniform in x (the gray matter thickens by s(theta)), so the second variation of the
// energy splits into Fourier modes du = (U(y) sin kx, V(y) cos kx): one 1-D quadratic form in
// (U, V) per wavenumber k, discretised by spectral elements in y (engine/plate/BilayerOperator.hpp).
// Independent of the 2-D engine: its own moduli, mesh and factorisation. Pure C++, no Trilinos.
//
// theta_b(k): the smallest growth at which the 1-D stiffness K(k, theta) is not positive definite.
// Eigenvalues: K v = lambda M v with M the lumped L2 mass, so that lambda is the 2-D engine's
// eigenvalue of (K, M) (M the lumped reference area) for the same mode, in E / cm^2.
#pragma once

#include <vector>

namespace gyrify {

struct BilayerLayer {
  double E = 1.0;
  double nu = 0.35;  // in (-1, 1/2)
};

// The 1-D mesh in y (engine/plate/BilayerOperator.hpp): `gray_elements` equal elements across
// the cortex; below it elements growing by `white_grading` from the gray ones' height down to
// y = 0; every element then split into `subdivisions` equal ones; Lagrange degree `degree`.
struct BilayerDiscretisation {
  int degree = 6;
  int gray_elements = 4;
  double white_grading = 1.25;
  int subdivisions = 1;
};

struct BilayerModel {
  double width = 6.0;       // L_b [cm]: admits k = 2 pi n / L_b
  double height = 3.0;      // H [cm]
  double thickness = 0.25;  // T [cm], 0 < T < H
  BilayerLayer gray{3.0, 0.35};
  BilayerLayer white{1.0, 0.35};
  BilayerDiscretisation mesh;
};

// Throws std::invalid_argument (one line) on a model that has no meaning.
void validate(const BilayerModel& m);

// Lame parameters from E and nu: mu = E / (2 (1 + nu)), lambda = E nu / ((1 + nu)(1 - 2 nu)).
double shear_modulus(const BilayerLayer& l);
double lame_lambda(const BilayerLayer& l);

// s(theta): the gray matter's thickness stretch in the pre-buckled state, the root of
// mu (s^2 - 1) + lambda ln(s / theta) = 0 (Newton's method to machine precision).
double prebuckled_stretch(const BilayerLayer& gray, double theta);

// The largest growth examined: a wavenumber stable up to it has theta_b = +infinity.
inline constexpr double kMaxBilayerGrowth = 10.0;

// theta_b(k), k > 0 [1/cm]: bracketed from theta = 1 upwards, then bisected to 1e-10.
double bilayer_theta_b(const BilayerModel& m, double k);

struct CriticalWave {
  double k = 0.0;        // [1/cm]
  double theta_b = 0.0;  // min over k of theta_b(k)
  double wavelength() const;
};

// The continuous minimum of theta_b(k): a scan of k T over [0.02, 20] (log-uniform), then golden
// section on ln k about the scan's lowest point.
CriticalWave bilayer_critical_wave(const BilayerModel& m);

struct AdmittedMode {
  int n = 0;              // k = 2 pi n / L_b
  double k = 0.0;         // [1/cm]
  double wavelength = 0;  // L_b / n
  double theta_b = 0.0;
};

// The `count` admitted wavenumbers of lowest theta_b, ascending in theta_b: theta_b(k) has one
// minimum, at `critical`, so they are among the `count` integers on each side of k_c L_b / 2 pi.
std::vector<AdmittedMode> bilayer_admitted_modes(const BilayerModel& m, const CriticalWave& critical, int count);

struct BilayerMode {
  double k = 0.0, theta = 0.0;
  double eigenvalue = 0.0;      // lambda_min of K v = lambda M v [E / cm^2]
  std::vector<double> y, U, V;  // at the mesh nodes, y from 0 to H; max(|U|, |V|) = 1, the larger of U(H), V(H) > 0
};

// lambda_min(k, theta) and its eigenvector: bisection of the shift sigma for which K - sigma M
// stays positive definite, then inverse iteration just below lambda_min (Rayleigh quotient).
// At theta = theta_b(k) the eigenvalue is zero and the vector is the critical mode.
// k = 0 is allowed: the modes uniform in x (U and V decouple), which never become unstable.
BilayerMode bilayer_lowest_mode(const BilayerModel& m, double k, double theta);

// The film-on-substrate limit (E_GM / E_WM -> infinity, T << wavelength << H) of the critical
// compressive strain eps_c = (1/4) (3 Ebar_s / Ebar_f)^(2/3) and wavelength
// lambda_c = 2 pi T (Ebar_f / (3 Ebar_s))^(1/3), Ebar = E / (1 - nu^2). `bonded`: the substrate's
// surface held from sliding by the film (its in-plane displacement vanishes in the limit), whose
// normal stiffness is 4 (1 - nu_s)^2 / (3 - 4 nu_s) times that of a shear-free surface
// (docs/bilayer_stability.md): Ebar_s is multiplied by that factor.
struct FilmOnSubstrate {
  double strain = 0.0;
  double wavelength = 0.0;  // [cm]
};
FilmOnSubstrate film_on_substrate(const BilayerModel& m, bool bonded);

// The study's film-on-substrate estimate: pi T (2 E_GM / ((1 - nu^2) E_WM))^(1/3), nu the gray's.
double study_wavelength_estimate(const BilayerModel& m);

}  // namespace gyrify
