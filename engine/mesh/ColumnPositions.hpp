// Where the mesh's columns stand along x (docs/physics.md, The body; mesh.columns):
//   uniform:          x_i = i L_b / nx;
//   follow_thickness: the column width follows the local cortical thickness, so that every column
//                     has the same number of cells per local thickness. The positions solve
//                       F(x_i) = (i / nx) F(L_b),   F(x) = integral from 0 to x of ds / T(s),
//                     so x_{i+1} - x_i = T(x) F(L_b) / nx + O(1 / nx^3); for
//                     T = T0 + A sin(2 pi x / L_t), F(L_b) = L_b / sqrt(T0^2 - A^2).
#pragma once

#include <vector>

#include "engine/scene/Scene.hpp"

namespace gyrify {

// F(x) = integral from 0 to x of ds / T(s), in closed form.
double inverse_thickness_integral(const ThicknessSpec& t, double x);

// Cells per unit length of column per unit thickness when columns follow the thickness:
// T(x) / (column width) = nx sqrt(T0^2 - A^2) / L_b.
double thickness_per_width(const Scene& scene, int nx);

// x_0 = 0 < x_1 < ... < x_nx = L_b.
std::vector<double> column_positions(const Scene& scene, int nx);

}  // namespace gyrify
