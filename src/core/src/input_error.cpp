#include "grab_tamp/core/input_error.h"

namespace grab_tamp::core {
namespace {
std::string joinLines(const std::vector<std::string>& lines) {
  std::string text;
  for (const auto& line : lines) {
    if (!text.empty()) text += '\n';
    text += line;
  }
  return text;
}
}  // namespace

InputError::InputError(std::vector<std::string> messages)
    : std::runtime_error(joinLines(messages)), messages_(std::move(messages)) {}

void Diagnostics::add(const std::string& field_path, const std::string& problem) {
  std::string where = source_;
  if (!field_path.empty()) where += ": " + field_path;
  messages_.push_back(where + ": " + problem);
}

void Diagnostics::throwIfAny() const {
  if (!messages_.empty()) throw InputError(messages_);
}

}  // namespace grab_tamp::core
