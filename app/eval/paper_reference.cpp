#include "app/eval/paper_reference.h"

#include <map>
#include <regex>
#include <utility>

namespace avt {

namespace {

// The row of a perturbation table, if the paper published one.
std::optional<PaperFigure> find_figure(const std::map<std::string, PaperFigure>& table, const std::string& key) {
  const auto it = table.find(key);
  if (it == table.end()) return std::nullopt;
  return it->second;
}

}  // namespace

std::optional<PaperFigure> paper_table2(const std::string& agent, const std::string& actuator) {
  static const std::map<std::pair<std::string, std::string>, PaperFigure> table = {
      {{"random", "force"}, {"Random, force", 60.72, -863.89, 7194.12}},
      {{"random", "velocity"}, {"Random, velocity", 28.94, -969.64, 6905.11}},
      {{"random", "position"}, {"Random, position", 128.40, -1083.20, 7230.89}},
      {{"pbvs:kcf", "force"}, {"PBVS (KCF), force", 366.58, 904.32, 91.11}},
      {{"pbvs:kcf", "velocity"}, {"PBVS (KCF), velocity", 591.06, 245.40, 87.02}},
      {{"pbvs:siamrpn", "force"}, {"PBVS (SiamRPN), force", 409.10, 1182.91, 76.99}},
      {{"pbvs:siamrpn", "velocity"}, {"PBVS (SiamRPN), velocity", 679.56, 2790.78, 74.31}},
      {{"dqn:convnet-color", "position"}, {"DRLAVT (ConvNet), colour", 963.52, -569.24, 743.68}},
      {{"dqn:convnet-rgbd", "position"}, {"DRLAVT (ConvNet), RGB-D", 1001, 381.74, 683.42}},
  };
  auto it = table.find({agent, actuator});
  if (it == table.end() && agent.rfind("pbvs:", 0) == 0) it = table.find({"pbvs:siamrpn", actuator});
  if (it == table.end()) return std::nullopt;
  return it->second;
}

std::optional<PaperFigure> paper_table3(const std::string& perturbations) {
  static const std::map<std::string, PaperFigure> table = {
      {"noise", {"PBVS (SiamRPN), actuator noise", 220.18, 39.73, 0}},
      {"delay", {"PBVS (SiamRPN), time delay", 423.67, 1186.23, 0}},
      {"blur1", {"PBVS (SiamRPN), blur 1", 409.85, 1182.91, 0}},
      {"blur2", {"PBVS (SiamRPN), blur 2", 390.48, 1050.84, 0}},
      {"blur3", {"PBVS (SiamRPN), blur 3", 402.52, 1108.77, 0}},
      {"blur4", {"PBVS (SiamRPN), blur 4", 393.74, 1072.30, 0}},
      {"noise+delay+blur3", {"PBVS (SiamRPN), noise + delay + blur 3", 189.41, -83.41, 0}},
  };
  return find_figure(table, perturbations);
}

std::optional<PaperFigure> paper_table3_drlavt(const std::string& perturbations) {
  static const std::map<std::string, PaperFigure> table = {
      {"noise", {"DRLAVT (ConvNet), actuator noise", 985.54, -89.90, 0}},
      {"delay", {"DRLAVT (ConvNet), time delay", 997.04, -36.80, 0}},
      {"blur1", {"DRLAVT (ConvNet), blur 1", 1001, 211.26, 0}},
      {"blur2", {"DRLAVT (ConvNet), blur 2", 1001, 112.13, 0}},
      {"blur3", {"DRLAVT (ConvNet), blur 3", 1001, 35.85, 0}},
      {"blur4", {"DRLAVT (ConvNet), blur 4", 1001, -37.66, 0}},
      {"noise+delay+blur3", {"DRLAVT (ConvNet), noise + delay + blur 3", 983.50, -60.78, 0}},
  };
  return find_figure(table, perturbations);
}

std::optional<PaperFigure> paper_reference(const std::string& agent_spec, const std::string& agent_name,
                                           const std::string& actuator, const std::string& perturbations) {
  // "dqn-convnet-rgbd" -> the table key "dqn:convnet-rgbd"; other networks have no paper row here.
  // An ensemble of such networks ("dqn-convnet-rgbd-x3") is compared with the same paper row.
  const bool convnet = agent_name.rfind("dqn-convnet-", 0) == 0;
  static const std::regex ensemble_suffix("-x[0-9]+$");
  const std::string network = std::regex_replace(agent_name, ensemble_suffix, "");
  if (perturbations == "none")
    return paper_table2(convnet ? "dqn:" + network.substr(4) : agent_spec, actuator);
  if (convnet) return network == "dqn-convnet-rgbd" ? paper_table3_drlavt(perturbations) : std::nullopt;
  return agent_spec.rfind("pbvs:", 0) == 0 ? paper_table3(perturbations) : std::nullopt;
}

}  // namespace avt
