#include "agents/dqn/q_ensemble.h"

#include <nlohmann/json.hpp>

#include "agents/dqn/model_requirements.h"
#include "engine/io/input_error.h"
#include "engine/io/json_reader.h"

namespace avt {
namespace {

// The fields that decide what a state's bytes mean and what the outputs are: two members
// must agree on them to be averaged. Architecture, dropout and head may differ.
void require_same_input(const NetworkSpec& first, const NetworkSpec& member, const std::string& file) {
  const auto refuse = [&](const std::string& field, const std::string& a, const std::string& b) {
    throw InputError(file, "network." + field, "is " + b + ", but the ensemble's first member has " + a);
  };
  if (member.input != first.input) refuse("input", to_string(first.input), to_string(member.input));
  if (member.history != first.history) refuse("history", std::to_string(first.history), std::to_string(member.history));
  if (member.resolution_px != first.resolution_px)
    refuse("resolution_px", std::to_string(first.resolution_px), std::to_string(member.resolution_px));
  if (member.depth_far_m != first.depth_far_m)
    refuse("depth_far_m", std::to_string(first.depth_far_m), std::to_string(member.depth_far_m));
  if (member.actions != first.actions) refuse("actions", std::to_string(first.actions), std::to_string(member.actions));
}

}  // namespace

QEnsemble::QEnsemble(const std::vector<std::filesystem::path>& member_files) {
  if (member_files.empty()) throw InputError("command line", "--agent", "dqn: names no model file");
  // The union of what the members declare; a field two members declare must agree, since
  // members trained for different actuators or cameras would average incompatible actions.
  // Files older than "trained_for" declare less, and add only what they have.
  nlohmann::json declared = nlohmann::json::object();
  std::string names;
  for (const std::filesystem::path& file : member_files) {
    members_.push_back(QModel::load(file));
    names += (names.empty() ? "" : "+") + file.string();
    if (members_.size() > 1) require_same_input(spec(), members_.back()->spec(), file.string());
    const nlohmann::json member_declares = to_json(members_.back()->trained_for());
    for (const auto& [field, value] : member_declares.items()) {
      if (declared.contains(field) && declared[field] != value)
        throw InputError(file.string(), "trained_for." + field,
                         "is " + value.dump() + ", but an earlier member of the ensemble has " + declared[field].dump());
      declared[field] = value;
    }
  }
  trained_for_ = requirements_from_header(
      {{"trained_for", declared}, {"network", {{"depth_far_m", spec().depth_far_m}}}}, names);
  trained_for_.declared_by = (members_.size() == 1 ? "model " : "models ") + names;
}

std::vector<std::filesystem::path> QEnsemble::member_files_of(const std::string& spec) {
  std::vector<std::filesystem::path> files;
  std::size_t begin = 0;
  while (true) {
    const std::size_t end = spec.find('+', begin);
    const std::string file = spec.substr(begin, end == std::string::npos ? std::string::npos : end - begin);
    if (file.empty()) throw InputError("command line", "--agent", "dqn:" + spec + " has an empty member (A+B+...)");
    files.emplace_back(file);
    if (end == std::string::npos) break;
    begin = end + 1;
  }
  // A lone .json names an ensemble file; in a list it would be ambiguous, so only model files.
  if (files.size() == 1 && files.front().extension() == ".json") return members_of_ensemble_file(files.front());
  return files;
}

std::vector<std::filesystem::path> QEnsemble::members_of_ensemble_file(const std::filesystem::path& file) {
  const nlohmann::json document = read_json_file(file, "ensemble file");
  JsonReader in(document, file.string(), "$");
  std::string about;  // free text for readers: how the members were chosen
  in.string("about", about);
  std::vector<std::filesystem::path> members;
  for (const auto& [element, path] : in.array("members")) {
    if (!element->is_string() || element->get<std::string>().empty())
      throw InputError(file.string(), path, "must be a model file's path (relative to the ensemble file)");
    const std::filesystem::path member = element->get<std::string>();
    if (member.extension() == ".json") throw InputError(file.string(), path, "an ensemble file cannot hold another");
    // Relative to the ensemble file, so the pair can move together.
    members.push_back(member.is_absolute() ? member : file.parent_path() / member);
  }
  if (members.empty()) in.fail("members", "needs at least one model file");
  in.reject_unknown_keys();
  return members;
}

std::vector<float> QEnsemble::q_values(const std::uint8_t* state) const {
  // One member: its values untouched, so dqn:PATH acts exactly as before ensembles existed.
  std::vector<float> mean = members_.front()->q_values(state);
  if (members_.size() == 1) return mean;
  for (std::size_t m = 1; m < members_.size(); ++m) {
    const std::vector<float> q = members_[m]->q_values(state);
    for (std::size_t a = 0; a < mean.size(); ++a) mean[a] += q[a];
  }
  for (float& value : mean) value /= static_cast<float>(members_.size());
  return mean;
}

}  // namespace avt
