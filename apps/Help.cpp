#include "apps/Help.hpp"

#include <cstring>

namespace gyrify {

namespace {

const char* kRunUsage =
    "usage: gyrify run SCENE.yaml [-o OUT.h5] [--set key.path=value ...] [--from RESULT.h5 | --resume]\n"
    "                  [--quiet] [--max-memory SIZE]\n"
    "  grow the slab through the scene's schedule and write the result file (docs/observables.md)\n"
    "  -o, --output OUT.h5    result file (default: the scene's name with .h5, in the current folder)\n"
    "  --set key.path=value   change one scene key (gyrify check --explain lists them); repeatable\n"
    "  --from RESULT.h5       start from the last stored field (and its growth) of an earlier result\n"
    "  --resume               continue from OUT.h5.checkpoint (written every output.checkpoint_every\n"
    "                         steps and on SIGTERM/SIGUSR1/SIGINT, after which a run exits with 4);\n"
    "                         on a converged OUT.h5 of this scene and version it says so and\n"
    "                         exits 0 (computes nothing)\n"
    "  -q, --quiet            no progress lines\n"
    "  --max-memory SIZE      refuse a scene estimated to need more (512M, 8G; default: what the\n"
    "                         machine has available)\n"
    "  exit status: 0 converged, 2 nothing computed (command line, scene, output path, memory),\n"
    "  3 a step would not converge or the computation failed, 4 stopped by a signal after writing\n"
    "  the checkpoint (docs/safety.md, Exit codes)\n";

const char* kCheckUsage =
    "usage: gyrify check SCENE.yaml [--set key.path=value ...] [--max-memory SIZE]\n"
    "       gyrify check --explain [KEY | BLOCK | --markdown]\n"
    "  validate the scene and print it with all defaults, the mesh it gives and the memory it needs;\n"
    "  --explain: what a scene key means (its type, default, allowed values and meaning), every key\n"
    "  without an argument, every key of a block such as solver.newton with one; --markdown: every\n"
    "  key as a row of configs/README.md's key tables\n";

const char* kStabilityUsage =
    "usage: gyrify stability [--kappa-ratio R] [--E-hat E] [--gamma G | --threshold] [--modes N]\n"
    "                        [--count K] [--points P] [-o OUT.h5]\n"
    "  linear stability of a plate of varying rigidity on a half-space (docs/physics.md, The\n"
    "  analytic model)\n"
    "  R = kappa1 / kappa0 in [0, 1) (default 0), E = E_hat L^3 / kappa0 > 0 (default 2000),\n"
    "  G = gamma L^2 / kappa0 (default 0; --threshold: gamma_c, the buckling threshold),\n"
    "  N Fourier wavenumbers (default 64), K lowest modes reported (default 4), P profile points\n"
    "  (default 512), OUT.h5 (default plate_stability.h5)\n"
    "       gyrify stability --bilayer [SCENE.yaml] [--set key.path=value ...] [--out OUT.h5] [--modes N]\n"
    "                        [--theta X]\n"
    "  linear stability of the scene's homogeneous bilayer (A = 0) from its 1-D Fourier-mode problem\n"
    "  (docs/bilayer_stability.md): theta_b and the critical wavelength for continuous k and for the\n"
    "  box's k = 2 pi n / L_b; only geometry and materials are read (no scene: the defaults)\n"
    "  N admitted modes reported (default 5), X: also lambda_min of K v = lambda M v at theta = X,\n"
    "  OUT.h5 (default bilayer_stability.h5; -o too)\n"
    "  exit status: 0 done, 2 nothing computed (command line, scene, A != 0, output path), 3 failed\n";

const char* kSweepUsage =
    "usage: gyrify sweep <action> SWEEP.yaml [options]   (docs/sweeps.md, docs/cluster.md)\n"
    "  expand SWEEP.yaml [--dry-run]     write the manifest, the point scenes and the SLURM array\n"
    "                                    script (--dry-run: print them, write nothing)\n"
    "  run    SWEEP.yaml [-j J] [--retry-failed] [--quiet]\n"
    "                                    run the points here, J at a time, each under mpirun;\n"
    "                                    done points are skipped, interrupted ones resumed\n"
    "  status SWEEP.yaml [--all]         done / failed / running / interrupted / pending\n"
    "  reduce SWEEP.yaml [-o OUT.h5]     the phase map (default <output>/phase_map.h5)\n"
    "  task   SWEEP.yaml --index I [--retry-failed] [--quiet]\n"
    "                                    run point I (what each array task does)\n";

const char* kProgramUsage =
    "usage: gyrify <command> [arguments]      (gyrify <command> --help for its options)\n"
    "  run SCENE.yaml      grow the slab through the scene's schedule, write the result file\n"
    "  check SCENE.yaml    validate a scene, print it with all defaults, its mesh and memory;\n"
    "  check --explain     what the scene keys mean\n"
    "  stability           linear stability of the plate model (docs/physics.md); --bilayer:\n"
    "                      of a scene's homogeneous bilayer (docs/bilayer_stability.md)\n"
    "  sweep ACTION SWEEP.yaml\n"
    "                      expand|run|status|reduce|task: a sweep over scene keys, SLURM array\n"
    "                      script, local runs, phase map\n"
    "  --version           the build's version\n";

}  // namespace

bool is_command(const std::string& name) {
  return name == "run" || name == "check" || name == "stability" || name == "sweep";
}

const char* usage_of(const std::string& command) {
  if (command == "run") return kRunUsage;
  if (command == "check") return kCheckUsage;
  if (command == "stability") return kStabilityUsage;
  if (command == "sweep") return kSweepUsage;
  return kProgramUsage;
}

bool asks_for_help(int argc, char** argv) {
  for (int k = 1; k < argc; ++k) {
    if (!std::strcmp(argv[k], "--set") || !std::strcmp(argv[k], "-o") || !std::strcmp(argv[k], "--output") ||
        !std::strcmp(argv[k], "--out")) {
      ++k;  // a value, whatever it spells
      continue;
    }
    if (!std::strcmp(argv[k], "-h") || !std::strcmp(argv[k], "--help")) return true;
  }
  return false;
}

}  // namespace gyrify
