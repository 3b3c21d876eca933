// Bottle rotation (Hou & Mason, ICRA 2019, section VII, Fig. 6): the hand presses on the top face
// of a tilted bottle and rotates it about its table contact; one table row per tilt.
//
// Usage: example_bottle_rotation [--authors]   (--authors: the hand pulls, gravity at the origins,
//                                               as in the authors' example file)
#include "hfvc/model/bottle_rotation.hpp"

#include <cmath>
#include <cstdio>
#include <cstring>

#include "hfvc/model/scene_model.hpp"
#include "hfvc/solver.hpp"
#include "step_table.hpp"

int main(int argc, char** argv) {
  hfvc::model::BottleRotationSetup setup;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--authors") == 0) {
      setup.pressing = false;
      setup.gravity_at_com = false;
    } else {
      std::fprintf(stderr, "example_bottle_rotation: unknown argument %s\n", argv[i]);
      return 2;
    }
  }
  const double kDeg = std::acos(-1.0) / 180.0;
  const hfvc::model::Sweep& sweep = hfvc::model::kBottleRotationSweep;
  std::printf("bottle rotation, the hand %s the top face\n",
              setup.pressing ? "pressing on" : "pulling");
  hfvc::examples::print_header("tilt[deg]");
  hfvc::Solver solver(hfvc::model::build_problem(hfvc::model::bottle_rotation_scene(setup, 0.0)));
  hfvc::Action action = solver.make_action(), previous = action;
  int solved = 0, failed = 0;
  for (int k = 0; k < sweep.steps(); ++k) {
    const hfvc::model::SceneModel model(
        hfvc::model::bottle_rotation_scene(setup, sweep.at(k) * kDeg));
    solver.solve(model.problem(), action, k > 0 ? &previous : nullptr);
    hfvc::examples::print_row(sweep.at(k), model, action);
    solved += action.solved();
    failed += hfvc::examples::failed(action);
    previous = action;
  }
  std::printf("%d of %d steps solved; %d solves failed other than as infeasible\n", solved,
              sweep.steps(), failed);
  return failed > 0 ? 1 : 0;
}
