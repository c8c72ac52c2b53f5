#include "agent_bindings.h"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <csignal>
#include <cstring>

#include "agents/agent_fit.h"
#include "agents/registry.h"
#include "app/eval/eval_report.h"
#include "app/eval/evaluation.h"
#include "engine/env/action_set.h"
#include "engine/scene/scene_json.h"

namespace py = pybind11;

namespace avt {

namespace {

// A numpy observation dict as the engine's Observation (a copy: the agent may keep frames).
Observation observation_of(const py::dict& obs, int step) {
  const auto rgb = py::array_t<std::uint8_t, py::array::c_style | py::array::forcecast>::ensure(obs["rgb"]);
  const auto depth = py::array_t<float, py::array::c_style | py::array::forcecast>::ensure(obs["depth"]);
  if (!rgb || rgb.ndim() != 3 || rgb.shape(2) != 3) throw py::value_error("obs['rgb'] must be uint8 H x W x 3");
  if (!depth || depth.ndim() != 2 || depth.shape(0) != rgb.shape(0) || depth.shape(1) != rgb.shape(1))
    throw py::value_error("obs['depth'] must be float32 H x W, the size of obs['rgb']");
  Observation o;
  const int h = static_cast<int>(rgb.shape(0)), w = static_cast<int>(rgb.shape(1));
  o.rgb.create(w, h);
  o.depth_m.create(w, h);
  std::copy(rgb.data(), rgb.data() + o.rgb.value_count(), o.rgb.data());
  std::copy(depth.data(), depth.data() + o.depth_m.value_count(), o.depth_m.data());
  o.step = step;
  return o;
}

// A discrete action as its index; any other command (PBVS's PID) as the continuous action
// a = u / bound in [-1, 1]^3, which a scene with chaser.action_space "continuous" takes.
py::object action_of(const ChaserCommand& command, const ChaserSpec& chaser) {
  if (command.action >= 0) return py::int_(command.action);
  py::array_t<float> a(3);
  const double bound = action_unit(chaser);
  for (int k = 0; k < 3; ++k) a.mutable_data()[k] = static_cast<float>(std::clamp(command.u_B[k] / bound, -1.0, 1.0));
  return a;
}

// One of our agents (pbvs:kcf, dqn:PATH, random, ...) driven from Python, bound to a scene.
class PyAgent {
 public:
  PyAgent(const std::string& spec, const std::string& scene_path)
      : agent_(make_agent(spec)), scene_(load_scene(scene_path)) {
    if (agent_->needs_ground_truth())
      throw py::value_error(spec + " reads the ground truth; run it through avt.evaluate instead");
  }
  std::string name() const { return agent_->name(); }
  // As the CLI does before any work: an agent that does not fit the scene is a ValueError
  // (InputError) naming the scene's field, not a silent misreading of its frames.
  void reset(std::uint64_t seed) {
    require_agent_fits(*agent_, scene_);
    agent_->reset(make_agent_context(scene_, Intrinsics::from_camera(scene_.camera), seed));
    step_ = 0;
  }
  py::object act(const py::dict& obs) {
    const Observation o = observation_of(obs, step_++);
    ChaserCommand command;
    {
      py::gil_scoped_release release;
      command = agent_->act(o);
    }
    return action_of(command, scene_.chaser);
  }
  std::vector<double> q_values() const { return agent_->telemetry().q_values; }

 private:
  std::unique_ptr<Agent> agent_;
  SceneSpec scene_;
  int step_ = 0;
};

// A Python callable obs -> action as an Agent, so the C++ protocol can run it.
class CallbackAgent : public Agent {
 public:
  explicit CallbackAgent(py::object policy) : policy_(std::move(policy)) {}
  std::string name() const override { return "python"; }
  void reset(const AgentContext& context) override { chaser_ = context.chaser; }
  ChaserCommand act(const Observation& observation) override {
    py::gil_scoped_acquire acquire;
    py::array_t<std::uint8_t> rgb({observation.rgb.height_px(), observation.rgb.width_px(), 3});
    py::array_t<float> depth({observation.depth_m.height_px(), observation.depth_m.width_px()});
    copy_packed(observation.rgb, rgb.mutable_data());
    copy_packed(observation.depth_m, depth.mutable_data());
    py::dict obs;
    obs["rgb"] = rgb;
    obs["depth"] = depth;
    const py::object action = policy_(obs);
    if (chaser_.action_space == ActionSpace::Continuous) {
      const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(action);
      const int size = continuous_action_size(chaser_);
      if (!a || a.size() != size)
        throw py::value_error("the policy must return " + std::to_string(size) + " numbers for this continuous scene");
      return command_from_continuous_action(a.data(), chaser_);
    }
    const long index = action.cast<long>();
    if (index < 0 || index >= kActionCount) throw py::value_error("the policy returned action " + std::to_string(index));
    return command_from_action(static_cast<int>(index), chaser_);
  }

 private:
  py::object policy_;
  ChaserSpec chaser_;
};

// The protocol installs its own SIGINT handler (Ctrl-C keeps finished rows); this puts
// Python's back when the evaluation ends, however it ends.
struct KeepSigintHandler {
  struct sigaction previous {};
  KeepSigintHandler() { sigaction(SIGINT, nullptr, &previous); }
  ~KeepSigintHandler() { sigaction(SIGINT, &previous, nullptr); }
};

// avt.evaluate: the `avt eval` protocol, summary as a dict (the summary.json of `out`).
py::dict evaluate(const py::object& agent, const EvalOptions& options) {
  EvalResult result;
  {
    const KeepSigintHandler keep;
    if (py::isinstance<py::str>(agent)) {
      EvalOptions o = options;
      o.agent = agent.cast<std::string>();
      py::gil_scoped_release release;
      result = run_evaluation(o);
    } else {
      CallbackAgent callback(agent);
      py::gil_scoped_release release;
      result = run_evaluation(options, callback);
    }
  }
  return py::module_::import("json").attr("loads")(eval_summary_json(result).dump());
}

}  // namespace

void bind_agents(py::module_& m) {
  py::class_<PyAgent>(m, "Agent")
      .def(py::init<const std::string&, const std::string&>(), py::arg("spec"), py::arg("scene_path"))
      .def_property_readonly("name", &PyAgent::name)
      .def("reset", &PyAgent::reset, py::arg("seed") = 0)
      .def("act", &PyAgent::act, py::arg("obs"))
      .def("q_values", &PyAgent::q_values);
  m.def(
      "evaluate",
      [](const py::object& agent, const std::string& split, const std::string& targets, int repeats,
         std::uint64_t seed, const std::string& actuator, const std::string& perturb, const std::string& scene,
         int max_steps, const std::string& out, const std::string& label) {
        EvalOptions o;
        o.agent = label;
        o.split = split;
        o.targets = targets;
        o.repeats = repeats;
        o.seed = seed;
        o.actuator = actuator;
        o.perturb = perturb;
        o.scene = scene;
        o.max_steps = max_steps;
        o.out = out;
        o.quiet = true;
        return evaluate(agent, o);
      },
      py::arg("agent"), py::arg("split"), py::arg("targets"), py::arg("repeats"), py::arg("seed"), py::arg("actuator"),
      py::arg("perturb"), py::arg("scene"), py::arg("max_steps"), py::arg("out"), py::arg("label"));
}

}  // namespace avt
