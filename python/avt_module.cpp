// _avt: the C++ core of the `avt` Python package (python/avt/__init__.py wraps it in the
// Gymnasium API). Observations are copied out of the engine's reused buffers into fresh
// numpy arrays, so what a caller keeps stays valid; the GIL is released while C++ steps and
// renders. Bad input raises ValueError with the CLI's message (file and field), never a crash.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <cstring>

#include "agent_bindings.h"
#include "engine/env/action_set.h"
#include "engine/env/environment.h"
#include "engine/env/episode_seeds.h"
#include "engine/env/observer_camera.h"
#include "engine/env/vector_env.h"
#include "engine/io/input_error.h"
#include "engine/io/json_reader.h"
#include "engine/scene/enum_names.h"
#include "engine/scene/scene_json.h"

namespace py = pybind11;

namespace avt {
namespace {

// The scene file with `overrides` (a JSON object of scene sections, e.g. {"chaser":
// {"actuator": "position"}}) merged in as a JSON merge patch, then validated as a whole.
SceneSpec scene_with_overrides(const std::string& path, const std::string& overrides_json) {
  nlohmann::json document = read_json_file(path, "scene file");
  nlohmann::json overrides;
  try {
    overrides = nlohmann::json::parse(overrides_json);
  } catch (const nlohmann::json::exception& e) {
    throw InputError("avt.make", "overrides", std::string("are not JSON: ") + e.what());
  }
  if (!overrides.is_object()) throw InputError("avt.make", "overrides", "must be keyword arguments of scene sections");
  document.merge_patch(overrides);
  SceneSpec scene = scene_from_json(document, path);
  scene.source_file = path;
  return scene;
}

// A discrete action is an int in 0..10; a continuous one 3 finite numbers, or 6 when the
// chaser's attitude is controlled (translation, then turn: engine/env/action_set.h).
ChaserCommand command_of(const py::handle& action, const ChaserSpec& chaser) {
  if (chaser.action_space == ActionSpace::Discrete) {
    if (!py::isinstance<py::int_>(action) && !py::hasattr(action, "__index__"))
      throw py::type_error("a discrete action is an int in 0..10 (got " + std::string(py::str(py::type::of(action))) +
                           ")");
    const long a = action.cast<long>();
    if (a < 0 || a >= kActionCount) throw py::value_error("a discrete action is in 0..10 (got " + std::to_string(a) + ")");
    return command_from_action(static_cast<int>(a), chaser);
  }
  const auto array = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(action);
  const int size = continuous_action_size(chaser);
  if (!array || array.size() != size)
    throw py::value_error("a continuous action is " + std::to_string(size) + " numbers in [-1, 1] (Box(-1, 1, (" +
                          std::to_string(size) + ",)))");
  for (int k = 0; k < size; ++k)
    if (!std::isfinite(array.data()[k])) throw py::value_error("a continuous action must be finite");
  return command_from_continuous_action(array.data(), chaser);
}

void copy_observation(const Observation& obs, std::uint8_t* rgb, float* depth) {
  copy_packed(obs.rgb, rgb);
  copy_packed(obs.depth_m, depth);
}

py::dict observation_dict(const Observation& obs) {
  py::array_t<std::uint8_t> rgb({obs.rgb.height_px(), obs.rgb.width_px(), 3});
  py::array_t<float> depth({obs.depth_m.height_px(), obs.depth_m.width_px()});
  copy_observation(obs, rgb.mutable_data(), depth.mutable_data());
  py::dict d;
  d["rgb"] = rgb;
  d["depth"] = depth;
  return d;
}

py::array_t<double> vector3(const Eigen::Vector3d& v) {
  py::array_t<double> a(3);
  for (int k = 0; k < 3; ++k) a.mutable_data()[k] = v[k];
  return a;
}

// Ground truth, kept out of the observation as in C++ (engine/env/observation.h).
py::dict info_dict(const StepResult& r) {
  const StepInfo& i = r.info;
  py::dict d;
  d["p_C_T"] = vector3(i.p_C_T_m);
  d["q_C_T"] = py::make_tuple(i.q_C_T.w(), i.q_C_T.x(), i.q_C_T.y(), i.q_C_T.z());
  d["in_view"] = i.in_view;
  d["error_m"] = i.error_m;
  d["bbox"] = py::make_tuple(i.bbox.x, i.bbox.y, i.bbox.width, i.bbox.height);
  d["collision"] = i.collision;
  d["lost_steps"] = i.lost_steps;
  d["delta_v_mps"] = i.delta_v_mps;  // m/s, the chaser's spend since reset (docs/orbit.md)
  d["pointing_error_deg"] = i.pointing_error_deg;  // deg, optical axis to the target's centre
  d["step"] = r.observation.step;
  d["time_s"] = r.observation.time_s;
  return d;
}

// One environment, for avt.Env.
class PyEnv {
 public:
  PyEnv(const std::string& scene_path, const std::string& overrides_json)
      : env_(std::make_unique<Environment>(scene_with_overrides(scene_path, overrides_json))) {}

  py::tuple reset(std::uint64_t seed) {
    {
      py::gil_scoped_release release;
      env_->reset(seed);
    }
    return py::make_tuple(observation_dict(env_->last().observation), info_dict(env_->last()));
  }

  py::tuple step(const py::handle& action) {
    const ChaserCommand command = command_of(action, env_->world()->scene().chaser);
    const StepResult* r = nullptr;
    {
      py::gil_scoped_release release;
      r = &env_->step(command);
    }
    return py::make_tuple(observation_dict(r->observation), r->reward, r->terminated, r->truncated, info_dict(*r));
  }

  py::array_t<std::uint8_t> render() {
    const CameraImages* images = nullptr;
    {
      py::gil_scoped_release release;
      if (!observer_) observer_ = std::make_unique<ObserverCamera>(env_->world());
      images = &observer_->render(env_->last().info, env_->state());
    }
    py::array_t<std::uint8_t> rgb({images->rgb.height_px(), images->rgb.width_px(), 3});
    copy_packed(images->rgb, rgb.mutable_data());
    return rgb;
  }

  py::dict spec() const { return spec_dict(env_->world()->scene()); }

  static py::dict spec_dict(const SceneSpec& s) {
    py::dict d;
    d["width"] = s.camera.width_px;
    d["height"] = s.camera.height_px;
    d["far_m"] = s.camera.far_m;
    d["action_space"] = to_string(s.chaser.action_space);
    d["action_size"] = continuous_action_size(s.chaser);  // numbers in a continuous action (3, or 6 when turning)
    d["attitude"] = to_string(s.chaser.attitude);
    d["actuator"] = to_string(s.chaser.actuator);
    d["max_steps"] = s.episode.max_steps;
    d["control_period_s"] = s.episode.control_period_s;
    return d;
  }

 private:
  std::unique_ptr<Environment> env_;
  std::unique_ptr<ObserverCamera> observer_;  // made on the first render()
};

// N environments on one compiled world, for avt.VectorEnv.
class PyVectorEnv {
 public:
  PyVectorEnv(const std::string& scene_path, int num_envs, const std::string& overrides_json, bool batch_render)
      : vec_(std::make_unique<VectorEnv>(scene_with_overrides(scene_path, overrides_json), num_envs, batch_render)) {}

  py::tuple reset(std::uint64_t seed) {
    {
      py::gil_scoped_release release;
      vec_->reset(seed);
    }
    return py::make_tuple(observations(), infos());
  }

  py::tuple step(const py::handle& actions) {
    if (!py::isinstance<py::sequence>(actions) && !py::isinstance<py::array>(actions))
      throw py::type_error("actions must be a sequence or array with one action per environment");
    if (static_cast<int>(py::len(actions)) != vec_->size())
      throw py::value_error("actions must hold " + std::to_string(vec_->size()) + " actions (got " +
                            std::to_string(py::len(actions)) + ")");
    std::vector<ChaserCommand> commands;
    const ChaserSpec& chaser = vec_->world()->scene().chaser;
    for (py::ssize_t i = 0; i < static_cast<py::ssize_t>(py::len(actions)); ++i)
      commands.push_back(command_of(actions[py::int_(i)], chaser));
    {
      py::gil_scoped_release release;
      vec_->step(commands);
    }
    const int n = vec_->size();
    py::array_t<double> rewards(n);
    py::array_t<bool> terminated(n), truncated(n);
    for (int i = 0; i < n; ++i) {
      rewards.mutable_data()[i] = vec_->result(i).reward;
      terminated.mutable_data()[i] = vec_->result(i).terminated;
      truncated.mutable_data()[i] = vec_->result(i).truncated;
    }
    return py::make_tuple(observations(), rewards, terminated, truncated, infos());
  }

  int size() const { return vec_->size(); }
  py::dict spec() const { return PyEnv::spec_dict(vec_->world()->scene()); }

 private:
  // Batched arrays with a leading N axis, filled without the GIL.
  py::dict observations() {
    const int n = vec_->size();
    const Observation& first = vec_->result(0).observation;
    const int h = first.rgb.height_px(), w = first.rgb.width_px();
    py::array_t<std::uint8_t> rgb({n, h, w, 3});
    py::array_t<float> depth({n, h, w});
    std::uint8_t* rgb_data = rgb.mutable_data();
    float* depth_data = depth.mutable_data();
    {
      py::gil_scoped_release release;
      for (int i = 0; i < n; ++i)
        copy_observation(vec_->result(i).observation, rgb_data + static_cast<std::size_t>(i) * h * w * 3,
                         depth_data + static_cast<std::size_t>(i) * h * w);
    }
    py::dict d;
    d["rgb"] = rgb;
    d["depth"] = depth;
    return d;
  }

  py::dict infos() {
    const int n = vec_->size();
    py::array_t<double> p_C_T({n, 3});
    py::array_t<double> error(n);
    py::array_t<bool> in_view(n), collision(n);
    py::array_t<int> step(n);
    for (int i = 0; i < n; ++i) {
      const StepResult& r = vec_->result(i);
      for (int k = 0; k < 3; ++k) p_C_T.mutable_data()[3 * i + k] = r.info.p_C_T_m[k];
      error.mutable_data()[i] = r.info.error_m;
      in_view.mutable_data()[i] = r.info.in_view;
      collision.mutable_data()[i] = r.info.collision;
      step.mutable_data()[i] = r.observation.step;
    }
    py::dict d;
    d["p_C_T"] = p_C_T;
    d["error_m"] = error;
    d["in_view"] = in_view;
    d["collision"] = collision;
    d["step"] = step;
    return d;
  }

  std::unique_ptr<VectorEnv> vec_;
};

}  // namespace
}  // namespace avt

PYBIND11_MODULE(_avt, m) {
  m.doc() = "C++ core of the avt package: the AVT Studio environment (see avt.make).";
  // The CLI's bad-input errors (exit code 2) become ValueError with the same message.
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const avt::InputError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });
  py::class_<avt::PyEnv>(m, "Env")
      .def(py::init<const std::string&, const std::string&>(), py::arg("scene_path"), py::arg("overrides_json") = "{}")
      .def("reset", &avt::PyEnv::reset, py::arg("seed"))
      .def("step", &avt::PyEnv::step, py::arg("action"))
      .def("render", &avt::PyEnv::render)
      .def("spec", &avt::PyEnv::spec);
  py::class_<avt::PyVectorEnv>(m, "VectorEnv")
      .def(py::init<const std::string&, int, const std::string&, bool>(), py::arg("scene_path"), py::arg("num_envs"),
           py::arg("overrides_json") = "{}", py::arg("batch_render") = false)
      .def("reset", &avt::PyVectorEnv::reset, py::arg("seed"))
      .def("step", &avt::PyVectorEnv::step, py::arg("actions"))
      .def("size", &avt::PyVectorEnv::size)
      .def("spec", &avt::PyVectorEnv::spec);
  m.def("episode_seed", &avt::VectorEnv::episode_seed, py::arg("seed"), py::arg("env"), py::arg("episode"));
  m.def("stream_seed", &avt::stream_seed, py::arg("first_seed"), py::arg("k"));
  avt::bind_agents(m);
  m.attr("source_dir") = AVT_SOURCE_DIR;  // where the scenes and models of this build are
}
