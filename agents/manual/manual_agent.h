#pragma once
// Keyboard (and button) teleoperation: the studio feeds key events, act() returns the action
// of the key held now. A held key repeats its action every step, so in force mode it means
// continuous thrust; with nothing held the chaser gets action 0.
//
// Key map (directions in the camera/body frame: x right, y down, z forward):
//   W  5 forward (+z)     S  6 back (-z)
//   D  1 right (+x)       A  2 left (-x)
//   F  3 down (+y)        R  4 up (-y)
//   C  7 right-down       Z  8 left-down      (Q, E, Z, C sit at the corners of W/A/S/D)
//   E  9 right-up         Q 10 left-up
// When several keys are held, the one pressed last wins; releasing it falls back to the
// one held before. Keys take precedence over a button held with set_held_action().
#include <vector>

#include "agents/agent.h"

namespace avt {

enum class ManualKey { W, S, A, D, R, F, Q, E, Z, C };

// The discrete action (1..10) a key stands for.
int action_for_key(ManualKey key);

class ManualAgent : public Agent {
 public:
  std::string name() const override { return "manual"; }
  // Forgets held keys and buttons: a new episode starts with nothing pressed.
  void reset(const AgentContext& context) override;
  ChaserCommand act(const Observation& observation) override;

  void press(ManualKey key);
  void release(ManualKey key);
  // A UI button held down: action 0..10 (0 releases it). Throws InputError outside 0..10.
  void set_held_action(int action);
  void release_all();
  // The action act() would return now.
  int held_action() const;

 private:
  ChaserSpec chaser_;
  std::vector<ManualKey> held_keys_;  // in press order, each at most once
  int button_action_ = 0;             // action held by a UI button, 0 when none
};

}  // namespace avt
