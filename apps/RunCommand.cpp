// gyrify run SCENE.yaml: the command line of one simulation (apps/Simulation.hpp).
#include <Tpetra_Core.hpp>

#include "apps/Commands.hpp"
#include "apps/SceneArgument.hpp"
#include "apps/Simulation.hpp"

namespace gyrify {

int run_command(const std::vector<std::string>& args) {
  const bool root = Tpetra::getDefaultComm()->getRank() == 0;
  const auto input = parse_scene_command(args, "run", root);
  if (!input) return kExitUsage;
  SimulationRequest request;
  request.scene = input->scene;
  request.output_path = input->args.output_path;
  request.initial_state = input->args.initial_state;
  request.resume = input->args.resume;
  request.quiet = input->args.quiet;
  request.max_memory = input->args.max_memory;
  return run_simulation(request);
}

}  // namespace gyrify
