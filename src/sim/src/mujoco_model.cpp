#include "grab_tamp/sim/mujoco_model.h"

#include <cstring>
#include <iostream>
#include <mutex>

namespace grab_tamp::sim {
namespace {

std::function<void(const std::string&)>& warningSink() {
  static std::function<void(const std::string&)> sink = [](const std::string& message) {
    std::cerr << "MuJoCo warning: " << message << std::endl;
  };
  return sink;
}

void throwError(const char* message) { throw SimError(std::string("MuJoCo error: ") + message); }
void forwardWarning(const char* message) { warningSink()(message); }

struct VfsHolder {
  VfsHolder() { mj_defaultVFS(&vfs); }
  ~VfsHolder() { mj_deleteVFS(&vfs); }
  mjVFS vfs;
};

}  // namespace

void installMujocoHandlers(std::function<void(const std::string&)> on_warning) {
  static std::mutex mutex;
  std::lock_guard<std::mutex> lock(mutex);
  if (on_warning) warningSink() = std::move(on_warning);
  mju_user_error = throwError;
  mju_user_warning = forwardWarning;
}

ModelPtr loadModelFromFiles(const std::map<std::string, std::string>& files, const std::string& main_file,
                            const std::string& source) {
  installMujocoHandlers();
  auto holder = std::make_unique<VfsHolder>();  // mjVFS is large: keep it off the stack
  for (const auto& [name, text] : files) {
    if (mj_makeEmptyFileVFS(&holder->vfs, name.c_str(), static_cast<int>(text.size())) != 0)
      throw SimError(source + ": cannot add " + name + " to MuJoCo's virtual file system");
    const int index = mj_findFileVFS(&holder->vfs, name.c_str());
    std::memcpy(holder->vfs.filedata[index], text.data(), text.size());
  }
  char error[1024] = "";
  mjModel* model = mj_loadXML(main_file.c_str(), &holder->vfs, error, sizeof error);
  if (!model) throw SimError(source + ": " + error);
  return ModelPtr(model);
}

ModelPtr loadModelFile(const std::string& path) {
  installMujocoHandlers();
  char error[1024] = "";
  mjModel* model = mj_loadXML(path.c_str(), nullptr, error, sizeof error);
  if (!model) throw SimError(path + ": " + error);
  return ModelPtr(model);
}

int requireId(const mjModel* model, mjtObj type, const std::string& name) {
  const int id = mj_name2id(model, type, name.c_str());
  if (id < 0) throw SimError(std::string("the model has no ") + mju_type2Str(type) + " named '" + name + "'");
  return id;
}

}  // namespace grab_tamp::sim
