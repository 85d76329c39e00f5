#pragma once
// Loading MuJoCo models, with errors that name the file and never exit the
// process: MuJoCo's default error handler calls exit(1), so loading installs
// handlers that throw SimError instead and forward warnings.
#include <mujoco/mujoco.h>

#include <functional>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>

namespace grab_tamp::sim {

class SimError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Installs the throwing error handler and routes warnings to `on_warning`
// (stderr by default). Idempotent.
void installMujocoHandlers(std::function<void(const std::string&)> on_warning = {});

struct ModelDeleter {
  void operator()(mjModel* model) const { mj_deleteModel(model); }
};
struct DataDeleter {
  void operator()(mjData* data) const { mj_deleteData(data); }
};
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

// Loads `main_file` from in-memory files (name -> MJCF text) through
// MuJoCo's virtual file system, so that composed scenes need no temporary
// files; <include file="..."/> resolves against the same map. Throws
// SimError naming `source` and MuJoCo's message.
ModelPtr loadModelFromFiles(const std::map<std::string, std::string>& files, const std::string& main_file,
                            const std::string& source);
ModelPtr loadModelFile(const std::string& path);

// Id of a named element, or SimError naming the kind and the name.
int requireId(const mjModel* model, mjtObj type, const std::string& name);

}  // namespace grab_tamp::sim
