#pragma once
// What a Q-network is (paper §IV-C): architecture, input and frame history. Plain data with a
// default next to every field; stored in every checkpoint so a file says what it holds.
#include <nlohmann/json_fwd.hpp>
#include <string>

#include "engine/scene/enum_names.h"

namespace avt {

enum class QNetKind { ConvNet, ResNet18, ResNet34, ResNet50 };
enum class QInput { Color, Rgbd };

struct NetworkSpec {
  QNetKind net = QNetKind::ConvNet;
  QInput input = QInput::Rgbd;
  int history = 4;            // frames stacked per state (oldest first)
  int resolution_px = 64;     // px, side of the square network input (frames are resized to it)
  double depth_far_m = 20.0;  // m, depth divisor: the camera's far clip (paper Eq. 16)
  double dropout = 0.1;       // unitless, ConvNet dropout after its first FC layer
  int actions = 11;           // outputs: the discrete action set
  bool dueling = false;       // ConvNet head: Q = V + A - mean(A) (Wang et al. 2016)
  int aux_outputs = 0;        // ConvNet's auxiliary head, trained only: 3 predicts (p_C_T - r*) / 5 m; 0: none

  int channels_per_frame() const { return input == QInput::Rgbd ? 4 : 3; }
  int input_channels() const { return history * channels_per_frame(); }
  // Bytes of one stored frame (uint8, planar C x H x W).
  int frame_bytes() const { return channels_per_frame() * resolution_px * resolution_px; }
  int state_bytes() const { return history * frame_bytes(); }
};

// Names used on the command line and in checkpoints, written once: convnet, resnet18, ...,
// color, rgbd.
const NameTable<QNetKind>& net_kind_names();
const NameTable<QInput>& input_names();
const char* to_string(QNetKind kind);
const char* to_string(QInput input);
// Throws InputError naming `field` when the name is unknown.
QNetKind parse_net_kind(const std::string& name, const std::string& field);
QInput parse_input(const std::string& name, const std::string& field);

// Default input side per network, chosen for CPU cost (agents/dqn/README.md, "Resolution").
int default_resolution_px(QNetKind kind);

nlohmann::json to_json(const NetworkSpec& spec);
// Throws InputError naming `file` when a field is missing or out of range.
NetworkSpec network_spec_from_json(const nlohmann::json& json, const std::string& file);

}  // namespace avt
