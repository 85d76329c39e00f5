#pragma once
#include <stdexcept>

namespace grab_tamp::motion {

// A model that lacks what motion needs (a joint, a site), or a request it
// cannot take; the message names the element.
class MotionError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace grab_tamp::motion
