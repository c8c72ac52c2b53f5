#pragma once
// What the panels overlay and show; pure view state, never sent to the simulation.
namespace avt {

struct ViewOptions {
  bool ground_truth_box = false;  // chaser camera: the true bounding box of the target's mask
  bool agent_overlay = true;      // chaser camera: the agent's box and estimate (PBVS telemetry)
  bool frustum = true;            // observer: the chaser camera's view pyramid
  bool trajectories = true;       // observer: chaser and target paths this episode
  bool axes = true;               // observer: I's axes at the origin and the r* marker
  bool lvlh = false;              // observer: the LVLH axes, the direction of flight and the nadir (Earth)
  bool sun_line = false;          // observer: the sun line and its draggable gizmo
  bool help = false;              // the F1 key and mouse help overlay
  bool study = false;             // the Study panel in place of the observer and plots (F2)
};

}  // namespace avt
