#pragma once
// The paper's published figures (Tables 2 and 3), set beside ours in every report.
#include <optional>
#include <string>

namespace avt {

struct PaperFigure {
  std::string row;      // the paper's row name
  double ael = 0;       // steps
  double aer = 0;       // return
  double speed_hz = 0;  // decisions per second on the paper's P100 machine (0: not given)
};

// Table 2 row for an agent spec and actuator (random, pbvs:kcf; SiamRPN rows are reported for
// other PBVS trackers as the nearest published reference). nullopt when the paper has none.
std::optional<PaperFigure> paper_table2(const std::string& agent, const std::string& actuator);
// Table 3 PBVS (SiamRPN, force) row for a perturbation set ("noise", "blur3", "noise+delay+blur3").
std::optional<PaperFigure> paper_table3(const std::string& perturbations);
// Table 3 DRLAVT (ConvNet, RGB-D, position) row for a perturbation set.
std::optional<PaperFigure> paper_table3_drlavt(const std::string& perturbations);
// The row to set beside an evaluation: by agent spec (random, pbvs:*), or, for a trained
// network, by the agent's own name (dqn-convnet-rgbd, dqn-convnet-color), since its spec
// is a file path.
std::optional<PaperFigure> paper_reference(const std::string& agent_spec, const std::string& agent_name,
                                           const std::string& actuator, const std::string& perturbations);

}  // namespace avt
