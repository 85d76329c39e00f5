#pragma once
// Errors in user-supplied input (spec, graph, config files). Every message
// names the source, the field path and the problem, so a user can fix the
// file without reading code.
#include <stdexcept>
#include <string>
#include <vector>

namespace grab_tamp::core {

class InputError : public std::runtime_error {
 public:
  explicit InputError(std::vector<std::string> messages);
  const std::vector<std::string>& messages() const { return messages_; }

 private:
  std::vector<std::string> messages_;
};

// Collects problems found while reading one source, then throws them together.
class Diagnostics {
 public:
  explicit Diagnostics(std::string source) : source_(std::move(source)) {}

  void add(const std::string& field_path, const std::string& problem);
  bool empty() const { return messages_.empty(); }
  const std::string& source() const { return source_; }
  // Throws InputError if any problem was recorded.
  void throwIfAny() const;

 private:
  std::string source_;
  std::vector<std::string> messages_;
};

}  // namespace grab_tamp::core
