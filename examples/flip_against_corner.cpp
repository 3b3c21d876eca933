// Flip against a corner (the bin-picking case of Hou & Mason, ICRA 2019, section I): a point hand
// stands a board up against the wall of a bin, its near edge sliding up the wall and its far edge
// along the floor; one table row per angle.
#include "hfvc/model/flip_against_corner.hpp"

#include <cmath>
#include <cstdio>

#include "hfvc/model/scene_model.hpp"
#include "hfvc/solver.hpp"
#include "step_table.hpp"

int main() {
  const hfvc::model::FlipAgainstCornerSetup setup;
  const double kDeg = std::acos(-1.0) / 180.0;
  const hfvc::model::Sweep& sweep = hfvc::model::kFlipAgainstCornerSweep;
  std::printf("flip against a corner (contacts: hand, wall x2, floor x2)\n");
  hfvc::examples::print_header("angle[deg]");
  hfvc::Solver solver(hfvc::model::build_problem(
      hfvc::model::flip_against_corner_scene(setup, sweep.first_deg * kDeg)));
  hfvc::Action action = solver.make_action(), previous = action;
  int solved = 0, failed = 0;
  for (int k = 0; k < sweep.steps(); ++k) {
    const hfvc::model::SceneModel model(
        hfvc::model::flip_against_corner_scene(setup, sweep.at(k) * kDeg));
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
