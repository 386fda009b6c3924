// Where the mesh's columns stand along x (docs/physics.md, The body; mesh.columns):
//   uniform:          x_i = i L_b / nx;
//   follow_thickness: the column width follows the local cortical thickness, so that every column
//                     has the same number of cells per local thickness. The positions solve
//                       F(x_i) = (i / nx) F(L_b),   F(x) = integral from 0 to x of ds / T(s),
//                     so x_{i+1} - x_i = T(x_mid) F(L_b) / nx + O(1 / nx^3), x_mid the column's
//                     middle; for
//                     T = T0 + A sin(2 pi x / L_t), F(L_b) = L_b / sqrt(T0^2 - A^2).
#pragma once

#include <vector>

#include "engine/scene/Scene.hpp"

namespace gyrify {

// Whether the scene's columns follow the thickness (mesh.columns: follow_thickness, and a
// thickness that varies: with A = 0 both kinds are the same uniform columns).
bool follows_thickness(const Scene& scene);

// F(x) = integral from 0 to x of ds / T(s), in closed form.
double inverse_thickness_integral(const ThicknessSpec& t, double x);

// The ratio T(x) / (column width) of columns that follow the thickness: nx sqrt(T0^2 - A^2) / L_b.
double thickness_per_width(const Scene& scene, int nx);

// x_0 = 0 < x_1 < ... < x_nx = L_b.
std::vector<double> column_positions(const Scene& scene, int nx);

}  // namespace gyrify
