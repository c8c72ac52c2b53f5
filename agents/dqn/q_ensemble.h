#pragma once
// Several trained Q-networks acting as one: Q(s, a) is the mean of the members' Q(s, a)
// (Averaged-DQN, Anschel et al. 2017, averages Q estimates to cut their variance). One file is
// the ensemble of one, which gives exactly that file's values.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "agents/dqn/q_model.h"

namespace avt {

class QEnsemble {
 public:
  // Loads every file now. Throws InputError naming the file when one is unreadable, when it
  // takes another input than the first (channels, history, resolution, depth divisor, actions:
  // the frames would mean different things to it) or declares a training scene that
  // contradicts an earlier member's.
  explicit QEnsemble(const std::vector<std::filesystem::path>& member_files);
  // The dqn:SPEC argument: "A+B+C", split at '+', or one ensemble file, E.json:
  //   {"about": "how the members were chosen", "members": ["a.avtdqn", "b.avtdqn"]}
  // with members relative to E.json's folder. Throws InputError for an empty member, or naming
  // E.json and the field for an ensemble file that is malformed.
  static std::vector<std::filesystem::path> member_files_of(const std::string& spec);
  static std::vector<std::filesystem::path> members_of_ensemble_file(const std::filesystem::path& file);

  // The first member's; every member shares what the frame encoder and history read from it.
  const NetworkSpec& spec() const { return members_.front()->spec(); }
  // What the members declare together (every field any of them declares).
  const AgentRequirements& trained_for() const { return trained_for_; }
  int size() const { return static_cast<int>(members_.size()); }

  // The members' mean Q(s, ·) for one state of spec().state_bytes() bytes: 11 values.
  std::vector<float> q_values(const std::uint8_t* state) const;

 private:
  std::vector<std::unique_ptr<QModel>> members_;
  AgentRequirements trained_for_;
};

}  // namespace avt
