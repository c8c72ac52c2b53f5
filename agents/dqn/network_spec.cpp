#include "agents/dqn/network_spec.h"

#include <nlohmann/json.hpp>

#include "engine/io/input_error.h"
#include "engine/scene/enum_names.h"

namespace avt {

const NameTable<QNetKind>& net_kind_names() {
  static const NameTable<QNetKind> names = {{"convnet", QNetKind::ConvNet},
                                            {"resnet18", QNetKind::ResNet18},
                                            {"resnet34", QNetKind::ResNet34},
                                            {"resnet50", QNetKind::ResNet50}};
  return names;
}

const NameTable<QInput>& input_names() {
  static const NameTable<QInput> names = {{"color", QInput::Color}, {"rgbd", QInput::Rgbd}};
  return names;
}

const char* to_string(QNetKind kind) { return name_of(kind, net_kind_names()); }
const char* to_string(QInput input) { return name_of(input, input_names()); }
QNetKind parse_net_kind(const std::string& name, const std::string& field) {
  return value_named(name, net_kind_names(), "command line", field);
}
QInput parse_input(const std::string& name, const std::string& field) {
  return value_named(name, input_names(), "command line", field);
}

int default_resolution_px(QNetKind) { return 64; }

nlohmann::json to_json(const NetworkSpec& s) {
  nlohmann::json json = {{"net", to_string(s.net)},         {"input", to_string(s.input)},
                         {"history", s.history},            {"resolution_px", s.resolution_px},
                         {"depth_far_m", s.depth_far_m},    {"dropout", s.dropout},
                         {"actions", s.actions}};
  // Only when on, so files written before the dueling head read and compare as before.
  if (s.dueling) json["dueling"] = true;
  if (s.aux_outputs > 0) json["aux_outputs"] = s.aux_outputs;
  return json;
}

NetworkSpec network_spec_from_json(const nlohmann::json& j, const std::string& file) {
  NetworkSpec s;
  try {
    s.net = parse_net_kind(j.at("net").get<std::string>(), "network.net");
    s.input = parse_input(j.at("input").get<std::string>(), "network.input");
    s.history = j.at("history").get<int>();
    s.resolution_px = j.at("resolution_px").get<int>();
    s.depth_far_m = j.at("depth_far_m").get<double>();
    s.dropout = j.at("dropout").get<double>();
    s.actions = j.at("actions").get<int>();
    s.dueling = j.value("dueling", false);
    s.aux_outputs = j.value("aux_outputs", 0);
  } catch (const InputError& e) {
    throw InputError(file, e.field(), "unknown value in the checkpoint header");
  } catch (const nlohmann::json::exception& e) {
    throw InputError(file, "network", std::string("malformed network description: ") + e.what());
  }
  // The ranges the networks are built for; a header outside them is not one of ours.
  if (s.history < 1 || s.history > 16) throw InputError(file, "network.history", "must be in [1, 16]");
  if (s.resolution_px < 32 || s.resolution_px > 256)
    throw InputError(file, "network.resolution_px", "must be in [32, 256]");
  if (!(s.depth_far_m > 0)) throw InputError(file, "network.depth_far_m", "must be > 0");
  if (s.dropout < 0 || s.dropout >= 1) throw InputError(file, "network.dropout", "must be in [0, 1)");
  if (s.actions != 11) throw InputError(file, "network.actions", "must be 11 (the discrete action set)");
  if (s.dueling && s.net != QNetKind::ConvNet) throw InputError(file, "network.dueling", "applies to the convnet only");
  if (s.aux_outputs != 0 && (s.aux_outputs != 3 || s.net != QNetKind::ConvNet))
    throw InputError(file, "network.aux_outputs", "must be 0, or 3 on the convnet");
  return s;
}

}  // namespace avt
