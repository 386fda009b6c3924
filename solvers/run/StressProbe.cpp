#include "solvers/run/StressProbe.hpp"

#include <Teuchos_TimeMonitor.hpp>

#include "engine/io/ResultSchema.hpp"

namespace gyrify {

namespace {
// What each counted cell sends to rank 0: sigma_xx, sigma_yy, sigma_xy, sigma_zz, p, sigma_vM,
// J_e, J_g.
constexpr std::size_t kPerCell = 8;
}  // namespace

StressProbe::StressProbe(const Assembler& assembler) : assembler_(assembler), gather_(assembler.dofs()) {}

StressFields StressProbe::observe(const Vector& u, const Growth& g) const {
  static const auto timer = Teuchos::TimeMonitor::getNewCounter(schema::timer_name(schema::timing::stress_fields));
  Teuchos::TimeMonitor tm(*timer);
  const std::vector<CellStress> cells = assembler_.cell_stresses(u, g);  // collective
  std::vector<double> rows;
  rows.reserve(kPerCell * cells.size());
  for (const CellStress& c : cells) {
    const CauchyStress& s = c.cauchy;
    rows.insert(rows.end(),
                {s.sigma[0], s.sigma[3], s.sigma[1], s.sigma_zz, s.pressure(), s.von_mises(), s.J_e, c.J_g});
  }
  const std::vector<double> all = gather_.gather(rows, kPerCell);  // collective
  StressFields f;
  const std::size_t n = all.size() / kPerCell;
  f.cauchy_stress.resize(4 * n);
  for (std::vector<double>* v : {&f.pressure, &f.von_mises, &f.elastic_J, &f.growth}) v->resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double* r = &all[kPerCell * k];
    std::copy(r, r + 4, &f.cauchy_stress[4 * k]);
    f.pressure[k] = r[4];
    f.von_mises[k] = r[5];
    f.elastic_J[k] = r[6];
    f.growth[k] = r[7];
  }
  return f;
}

}  // namespace gyrify
