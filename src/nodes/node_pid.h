#pragma once
// Whether a node still runs: the master keeps a node that crashed
// registered, so its own XML-RPC server is asked, as `rosnode ping` does.
#include <string>

namespace grab_tamp::nodes {

// The pid node `name` (e.g. "/perception") reports; -1 when the master does
// not know it or it does not answer.
int pidOf(const std::string& name);

}  // namespace grab_tamp::nodes
