#include "app/train/held_out_eval.h"

#include "app/eval/evaluation.h"

namespace avt {

Aggregate evaluate_held_out(const TrainOptions& o, const std::filesystem::path& model, const std::filesystem::path& out) {
  EvalOptions eval;
  eval.agent = "dqn:" + model.string();
  eval.actuator = o.actuator;
  eval.split = "eval";
  eval.repeats = o.eval_repeats;
  eval.max_steps = o.eval_max_steps;
  eval.scene = o.scene;
  eval.out = out.string();
  eval.seed = o.seed;
  eval.plot_episodes = 1;
  eval.quiet = true;
  return aggregate(run_evaluation(eval).rows);
}

}  // namespace avt
