#include "app/train/validation_selection.h"

#include <cstdio>

#include "app/train/validation_eval.h"
#include "engine/io/atomic_file.h"

namespace avt {

std::string record_validation(const TrainOptions& o, TrainingLog& log, int episode, double wall_s,
                              const Aggregate& validation, const std::filesystem::path& snapshot,
                              const std::filesystem::path& selected, nlohmann::json& best) {
  log.write_eval(episode, validation, wall_s);
  if (best.is_null() || better_validation(validation, Aggregate{0, best.at("ael"), best.at("aer")})) {
    best = {{"episode", episode}, {"ael", validation.ael}, {"aer", validation.aer}, {"wall_s", wall_s}};
    copy_file_atomically(snapshot, selected);
    write_file_atomically(selected.parent_path() / "selection.json",
                          nlohmann::json{{"selected", best},
                                         {"rule", "highest validation AEL, then AER, on training targets with "
                                                  "seeds disjoint from every evaluation protocol"},
                                         {"validate", o.validate},
                                         {"validation_seed_base", kValidationSeedBase + o.seed}}
                                  .dump(2) + "\n");
  }
  char text[64];
  std::snprintf(text, sizeof text, "%.0f/%.0f", validation.ael, validation.aer);
  return text;
}

}  // namespace avt
