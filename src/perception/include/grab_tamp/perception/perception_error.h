#pragma once
#include <stdexcept>

namespace grab_tamp::perception {

// Bad sensor input or settings; the message names the view or field.
class PerceptionError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace grab_tamp::perception
