#include "grab_tamp/core/input_error.h"

#include "grab_tamp/core/text.h"

namespace grab_tamp::core {

InputError::InputError(std::vector<std::string> messages)
    : std::runtime_error(joined(messages, "\n")), messages_(std::move(messages)) {}

void Diagnostics::add(const std::string& field_path, const std::string& problem) {
  std::string where = source_;
  if (!field_path.empty()) where += ": " + field_path;
  messages_.push_back(where + ": " + problem);
}

void Diagnostics::throwIfAny() const {
  if (!messages_.empty()) throw InputError(messages_);
}

}  // namespace grab_tamp::core
