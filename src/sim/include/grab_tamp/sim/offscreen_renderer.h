#pragma once
// Headless rendering of a model's cameras with Mesa (EGL surfaceless, or
// OSMesa; no display, no window): RGB, metric depth, and segmentation by geom.
#include <mujoco/mujoco.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace grab_tamp::sim {

// Pinhole intrinsics from the camera's vertical field of view (square pixels).
struct Intrinsics {
  int width = 0, height = 0;
  double fx = 0, fy = 0, cx = 0, cy = 0;
};
Intrinsics intrinsicsFor(const mjModel* model, int camera, int width, int height);

struct CameraImages {
  Intrinsics intrinsics;
  std::vector<uint8_t> rgb;   // row-major from the top-left pixel, 3 bytes per pixel
  std::vector<float> depth;   // metres along the optical axis; 0 where nothing was hit
  std::vector<int> geom;      // geom id per pixel, -1 for background
};

class OffscreenRenderer {
 public:
  // Throws SimError when no GL context can be made, the model's offscreen
  // buffer (<visual><global offwidth offheight>) is smaller than the images,
  // or it is multisampled (<quality offsamples="0"/>), which would blend the
  // segmentation's id colours at every edge.
  OffscreenRenderer(const mjModel* model, int width, int height);
  ~OffscreenRenderer();
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  // At the renderer's size, or smaller (throws SimError when larger).
  CameraImages render(mjData* data, const std::string& camera);
  CameraImages render(mjData* data, const std::string& camera, int width, int height);
  // The colour image alone (depth and geom left empty), one draw: a preview.
  CameraImages renderColour(mjData* data, const std::string& camera, int width, int height);

 private:
  // The camera's id, if an image of that size fits the renderer.
  int fittingCamera(const std::string& camera, int width, int height) const;
  void draw(mjData* data, int camera, bool segmentation, const mjrRect& viewport);

  const mjModel* model_;
  int width_, height_;
  std::unique_ptr<class GlContext> gl_;
  mjvScene scene_;
  mjvOption option_;
  mjvCamera camera_;
  mjrContext context_;
};

}  // namespace grab_tamp::sim
