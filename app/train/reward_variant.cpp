#include "app/train/reward_variant.h"

#include "engine/io/input_error.h"

namespace avt {

void apply_reward_variant(const std::string& name, EpisodeSpec& episode) {
  if (name == "original") {
    episode.in_view_reward = 1;
    episode.out_of_view_reward = -5;
  } else if (name == "no-visible") {
    episode.in_view_reward = 0;
    episode.out_of_view_reward = 0;
  } else if (name == "pm1") {
    episode.in_view_reward = 1;
    episode.out_of_view_reward = -1;
  } else {
    throw InputError("command line", "--reward", "must be original, no-visible or pm1 (got \"" + name + "\")");
  }
}

}  // namespace avt
