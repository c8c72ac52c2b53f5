#pragma once
// `avt study gains`: the PID gain study behind agents/pbvs/pbvs_gains.cpp (agents/pbvs/README.md).
// Every gain set of a small grid flies TRAINING targets only, from the paper's random initial
// states (no perturbations, up to 1000 steps), and the study writes AEL / AER (r = r_vis - e),
// the episodes in which the tracker reported a loss and the mean e while it held. Held-out
// targets are never flown: the gains must not be tuned on them.
//  - agent oracle: the PID on the true p_C_T, on one training target (satellite_01) from many
//    starts: the control alone, independent of the mesh.
//  - agent pbvs:kcf: the real tracker, on all 12 training targets.
#include <string>

namespace avt {

struct GainStudyOptions {
  std::string agent = "oracle";      // oracle or pbvs:kcf
  std::string actuator = "force";    // force or velocity: which grid
  std::string out = "out/gain_study";
  int seeds_per_target = 0;          // starts per target; 0: 24 (oracle) or 2 (pbvs:kcf)
  bool quick = false;                // two gain sets, one start, 60 steps: a smoke run
};

// Writes gains.csv (one row per gain set, rewritten after every target, so an interrupted
// study keeps its numbers) and prints the table. Throws InputError on bad options.
void run_gain_study(const GainStudyOptions& options);

}  // namespace avt
