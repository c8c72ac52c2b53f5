#include "agents/dqn/q_network.h"

#include <sstream>

#include "agents/dqn/convnet.h"
#include "agents/dqn/resnet.h"
#include "engine/io/input_error.h"

namespace avt {

namespace {

std::string shape_text(c10::IntArrayRef sizes) {
  std::string text = "[";
  for (std::size_t i = 0; i < sizes.size(); ++i) text += (i ? ", " : "") + std::to_string(sizes[i]);
  return text + "]";
}

// The first line of a torch error: the rest is a C++ backtrace, no use to a user.
std::string first_line(const std::string& message) { return message.substr(0, message.find('\n')); }

}  // namespace

QNetworkPtr make_q_network(const NetworkSpec& spec) {
  switch (spec.net) {
    case QNetKind::ConvNet: return std::make_shared<ConvNetImpl>(spec);
    case QNetKind::ResNet18: return std::make_shared<ResNetImpl>(spec, std::vector<int>{2, 2, 2, 2}, false);
    case QNetKind::ResNet34: return std::make_shared<ResNetImpl>(spec, std::vector<int>{3, 4, 6, 3}, false);
    case QNetKind::ResNet50: return std::make_shared<ResNetImpl>(spec, std::vector<int>{3, 4, 6, 3}, true);
  }
  return nullptr;
}

std::pair<torch::Tensor, torch::Tensor> QNetworkImpl::forward_with_aux(torch::Tensor) {
  throw std::logic_error("this Q-network has no auxiliary head");
}

torch::Tensor states_to_tensor(const std::uint8_t* states, int n, const NetworkSpec& spec) {
  // from_blob only views the bytes; the float conversion makes the tensor's own copy.
  const torch::Tensor bytes = torch::from_blob(const_cast<std::uint8_t*>(states),
                                               {n, spec.input_channels(), spec.resolution_px, spec.resolution_px},
                                               torch::kUInt8);
  return bytes.to(torch::kFloat32).div_(255.0);
}

std::string serialize_network(const ModulePtr& network) {
  torch::serialize::OutputArchive archive;
  network->save(archive);
  std::ostringstream out;
  archive.save_to(out);
  return out.str();
}

void load_network(const ModulePtr& network, const std::string& bytes, const std::string& file,
                  const std::string& section) {
  // Shapes the described network needs, taken before the archive can replace them.
  std::vector<std::pair<std::string, std::vector<std::int64_t>>> expected;
  for (const auto& item : network->named_parameters()) expected.emplace_back(item.key(), item.value().sizes().vec());
  for (const auto& item : network->named_buffers()) expected.emplace_back(item.key(), item.value().sizes().vec());
  try {
    torch::serialize::InputArchive archive;
    std::istringstream in(bytes);
    archive.load_from(in);
    network->load(archive);
  } catch (const c10::Error& e) {
    throw InputError(file, section, "cannot read the network weights (corrupt, or not written by avt train): " +
                                        first_line(e.what()));
  }
  // torch's loader adopts a stored tensor of any shape; a mismatch means another network.
  auto parameters = network->named_parameters();
  auto buffers = network->named_buffers();
  for (const auto& [name, sizes] : expected) {
    const torch::Tensor* loaded = parameters.find(name);
    if (!loaded) loaded = buffers.find(name);
    if (!loaded || loaded->sizes().vec() != sizes)
      throw InputError(file, section,
                       "tensor \"" + name + "\" has shape " + (loaded ? shape_text(loaded->sizes()) : "(missing)") +
                           " but the network described in the file's header needs " + shape_text(sizes));
  }
}

void copy_network(const ModulePtr& from, const ModulePtr& to) {
  torch::NoGradGuard no_grad;
  auto target_parameters = to->named_parameters();
  for (const auto& item : from->named_parameters()) target_parameters[item.key()].copy_(item.value());
  auto target_buffers = to->named_buffers();
  for (const auto& item : from->named_buffers()) target_buffers[item.key()].copy_(item.value());
}

std::string serialize_optimizer(const torch::optim::Optimizer& optimizer) {
  torch::serialize::OutputArchive archive;
  optimizer.save(archive);
  std::ostringstream out;
  archive.save_to(out);
  return out.str();
}

void load_optimizer(torch::optim::Optimizer& optimizer, const std::string& bytes, const std::string& file,
                    const std::string& section) {
  try {
    torch::serialize::InputArchive archive;
    std::istringstream in(bytes);
    archive.load_from(in);
    optimizer.load(archive);
  } catch (const c10::Error& e) {
    throw InputError(file, section, "cannot read the optimizer state: " + first_line(e.what()));
  }
}

}  // namespace avt
