#include "grab_tamp/sim/offscreen_renderer.h"

#include <algorithm>
#include <cmath>

#include "gl_context.h"
#include "grab_tamp/sim/mujoco_model.h"

namespace grab_tamp::sim {

Intrinsics intrinsicsFor(const mjModel* model, int camera, int width, int height) {
  constexpr double kPi = 3.14159265358979323846;
  const double fovy = model->cam_fovy[camera] * kPi / 180.0;
  Intrinsics intrinsics;
  intrinsics.width = width;
  intrinsics.height = height;
  intrinsics.fy = 0.5 * height / std::tan(0.5 * fovy);
  intrinsics.fx = intrinsics.fy;
  // ROS convention: the centre of the top-left pixel is (0, 0), so the
  // optical axis, through the middle of the image, is half a pixel less.
  intrinsics.cx = 0.5 * width - 0.5;
  intrinsics.cy = 0.5 * height - 0.5;
  return intrinsics;
}

OffscreenRenderer::OffscreenRenderer(const mjModel* model, int width, int height)
    : model_(model), width_(width), height_(height) {
  if (model->vis.global.offwidth < width || model->vis.global.offheight < height)
    throw SimError("the model's offscreen buffer is " + std::to_string(model->vis.global.offwidth) + "x" +
                   std::to_string(model->vis.global.offheight) + ", smaller than the " + std::to_string(width) + "x" +
                   std::to_string(height) + " images: set <visual><global offwidth=... offheight=.../></visual>");
  if (model->vis.quality.offsamples != 0)
    throw SimError("the model's offscreen buffer is multisampled (" + std::to_string(model->vis.quality.offsamples) +
                   " samples), which blends segmentation ids at edges: set <visual><quality offsamples=\"0\"/></visual>");
  gl_ = makeGlContext(width, height);
  mjv_defaultScene(&scene_);
  mjv_defaultOption(&option_);
  // Sites mark the map's places (a region's floor); a camera must not see them.
  for (mjtByte& group : option_.sitegroup) group = 0;
  mjv_defaultCamera(&camera_);
  mjr_defaultContext(&context_);
  mjv_makeScene(model, &scene_, 2000);
  mjr_makeContext(model, &context_, mjFONTSCALE_100);
  mjr_setBuffer(mjFB_OFFSCREEN, &context_);
}

OffscreenRenderer::~OffscreenRenderer() {
  mjr_freeContext(&context_);
  mjv_freeScene(&scene_);
}

void OffscreenRenderer::draw(mjData* data, int camera, bool segmentation, const mjrRect& viewport) {
  camera_.type = mjCAMERA_FIXED;
  camera_.fixedcamid = camera;
  scene_.flags[mjRND_SEGMENT] = segmentation;
  scene_.flags[mjRND_IDCOLOR] = segmentation;
  // Shadows and reflections cost a pass each per light in Mesa's software
  // renderer and tell perception nothing; the images are lit, not shadowed.
  scene_.flags[mjRND_SHADOW] = 0;
  scene_.flags[mjRND_REFLECTION] = 0;
  scene_.flags[mjRND_SKYBOX] = 0;
  mjv_updateScene(model_, data, &option_, nullptr, &camera_, mjCAT_ALL, &scene_);
  mjr_render(viewport, &scene_, &context_);
}

CameraImages OffscreenRenderer::render(mjData* data, const std::string& camera_name) {
  return render(data, camera_name, width_, height_);
}

int OffscreenRenderer::fittingCamera(const std::string& camera, int width, int height) const {
  if (width > width_ || height > height_ || width < 1 || height < 1)
    throw SimError("a " + std::to_string(width) + "x" + std::to_string(height) + " image of " + camera +
                   " does not fit the renderer's " + std::to_string(width_) + "x" + std::to_string(height_));
  return requireId(model_, mjOBJ_CAMERA, camera);
}

CameraImages OffscreenRenderer::renderColour(mjData* data, const std::string& camera_name, int width, int height) {
  const int camera = fittingCamera(camera_name, width, height);
  const mjrRect viewport{0, 0, width, height};
  CameraImages images;
  images.intrinsics = intrinsicsFor(model_, camera, width, height);
  const size_t row_bytes = 3 * static_cast<size_t>(width);
  std::vector<uint8_t> bottom_up(row_bytes * height);
  draw(data, camera, false, viewport);
  mjr_readPixels(bottom_up.data(), nullptr, viewport, &context_);
  images.rgb.resize(bottom_up.size());
  for (int row = 0; row < height; ++row)
    std::copy_n(bottom_up.begin() + (height - 1 - row) * row_bytes, row_bytes, images.rgb.begin() + row * row_bytes);
  return images;
}

CameraImages OffscreenRenderer::render(mjData* data, const std::string& camera_name, int width, int height) {
  const int camera = fittingCamera(camera_name, width, height);
  const mjrRect viewport{0, 0, width, height};
  CameraImages images;
  images.intrinsics = intrinsicsFor(model_, camera, width, height);
  const size_t pixels = static_cast<size_t>(width) * height;
  std::vector<uint8_t> rgb(3 * pixels), ids(3 * pixels);
  std::vector<float> depth(pixels);
  draw(data, camera, false, viewport);
  mjr_readPixels(rgb.data(), depth.data(), viewport, &context_);
  draw(data, camera, true, viewport);
  mjr_readPixels(ids.data(), nullptr, viewport, &context_);

  // OpenGL reads bottom-up; depth is the non-linear buffer value in [0, 1].
  const double extent = model_->stat.extent;
  const double near = model_->vis.map.znear * extent, far = model_->vis.map.zfar * extent;
  images.rgb.resize(3 * pixels);
  images.depth.resize(pixels);
  images.geom.resize(pixels);
  for (int row = 0; row < height; ++row) {
    const size_t from = static_cast<size_t>(height - 1 - row) * width, to = static_cast<size_t>(row) * width;
    for (int col = 0; col < width; ++col) {
      const size_t source = from + col, target = to + col;
      for (int c = 0; c < 3; ++c) images.rgb[3 * target + c] = rgb[3 * source + c];
      const double buffer = depth[source];
      images.depth[target] = buffer >= 1.0 ? 0.0f : static_cast<float>(near / (1.0 - buffer * (1.0 - near / far)));
      const int segment = ids[3 * source] + (ids[3 * source + 1] << 8) + (ids[3 * source + 2] << 16) - 1;
      const bool is_geom = segment >= 0 && segment < scene_.ngeom && scene_.geoms[segment].objtype == mjOBJ_GEOM;
      images.geom[target] = is_geom ? scene_.geoms[segment].objid : -1;
    }
  }
  return images;
}

}  // namespace grab_tamp::sim
