// The MuJoCo layer: loading with errors that name their source, the robot
// model, and headless rendering (RGB, metric depth, segmentation).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>

#include "grab_tamp/core/document.h"
#include "grab_tamp/sim/mujoco_model.h"
#include "grab_tamp/sim/offscreen_renderer.h"
#include "grab_tamp/sim/robot_links.h"

namespace grab_tamp::test {
namespace {

using namespace grab_tamp::sim;

const std::string kScenes = GRAB_TAMP_SCENES_DIR;

// The robot on a floor, composed in memory from the files in scenes/robot.
ModelPtr robotScene() {
  const std::string scene = R"(<mujoco model="robot_only">
    <compiler angle="radian" autolimits="true"/>
    <visual><global offwidth="640" offheight="480"/><quality offsamples="0"/></visual>
    <worldbody>
      <light pos="0 0 3" dir="0 0 -1" directional="true"/>
      <geom name="floor" type="plane" size="5 5 0.1"/>
      <include file="robot.xml"/>
    </worldbody>
    <actuator><include file="robot_actuators.xml"/></actuator>
  </mujoco>)";
  return loadModelFromFiles({{"scene.xml", scene},
                             {"robot.xml", core::readTextFile(kScenes + "/robot/robot.xml")},
                             {"robot_actuators.xml", core::readTextFile(kScenes + "/robot/robot_actuators.xml")}},
                            "scene.xml", "robot scene");
}

TEST(RobotModel, HasTheGoogleRobotStructure) {
  const ModelPtr model = robotScene();
  EXPECT_EQ(model->njnt, 14);  // base x, y, yaw; head pan, tilt; 7 arm joints; 2 fingers
  EXPECT_EQ(model->nu, 14);
  for (int i = 1; i <= 7; ++i) {
    const int joint = requireId(model.get(), mjOBJ_JOINT, "arm_" + std::to_string(i));
    EXPECT_EQ(model->jnt_type[joint], mjJNT_HINGE);
    EXPECT_TRUE(model->jnt_limited[joint]);
  }
  EXPECT_GE(requireId(model.get(), mjOBJ_CAMERA, "head_camera"), 0);
  EXPECT_GE(requireId(model.get(), mjOBJ_SITE, "grasp_site"), 0);
  double mass = 0;
  for (int body = 0; body < model->nbody; ++body) mass += model->body_mass[body];
  EXPECT_GT(mass, 70.0);
  EXPECT_LT(mass, 150.0);
}

TEST(RobotModel, HoldsItsPostureUnderPositionControl) {
  const ModelPtr model = robotScene();
  DataPtr data(mj_makeData(model.get()));
  const int elbow = requireId(model.get(), mjOBJ_ACTUATOR, "arm_4");
  data->ctrl[elbow] = 1.0;
  for (int step = 0; step < 2000; ++step) mj_step(model.get(), data.get());  // 4 s at the default 2 ms
  const int joint = requireId(model.get(), mjOBJ_JOINT, "arm_4");
  EXPECT_NEAR(data->qpos[model->jnt_qposadr[joint]], 1.0, 0.05);
  const int base_x = requireId(model.get(), mjOBJ_JOINT, "base_x");
  EXPECT_NEAR(data->qpos[model->jnt_qposadr[base_x]], 0.0, 0.01);
  for (int i = 0; i < model->nq; ++i) EXPECT_TRUE(std::isfinite(data->qpos[i]));
}

TEST(RobotModel, TheBaseDrivesToItsTargets) {
  // The base rides on its slide and hinge joints; its wheels are visual, so
  // no floor friction holds it back.
  const ModelPtr model = robotScene();
  DataPtr data(mj_makeData(model.get()));
  const std::vector<std::pair<std::string, double>> targets{{"base_x", 0.5}, {"base_y", -0.3}, {"base_yaw", 0.4}};
  for (const auto& [name, target] : targets) data->ctrl[requireId(model.get(), mjOBJ_ACTUATOR, name)] = target;
  for (int step = 0; step < 3000; ++step) mj_step(model.get(), data.get());  // 6 s
  for (const auto& [name, target] : targets)
    EXPECT_NEAR(data->qpos[model->jnt_qposadr[requireId(model.get(), mjOBJ_JOINT, name)]], target, 0.02) << name;
}

TEST(RobotLinks, ComposingTheTreeGivesEveryBodysWorldPose) {
  const ModelPtr model = robotScene();
  DataPtr data(mj_makeData(model.get()));
  const std::vector<std::pair<std::string, double>> posture{{"base_x", 0.4}, {"base_yaw", 0.7}, {"arm_2", -0.6}, {"arm_4", 1.2}};
  for (const auto& [joint, position] : posture)
    data->qpos[model->jnt_qposadr[requireId(model.get(), mjOBJ_JOINT, joint)]] = position;
  mj_kinematics(model.get(), data.get());

  const std::vector<RobotLink> links = robotLinks(model.get(), data.get());
  ASSERT_EQ(links.front().frame, kRobotRootFrame);
  EXPECT_EQ(links.front().parent, "world");
  std::map<std::string, Pose> in_world{{"world", Pose{}}};
  for (const RobotLink& link : links) {
    ASSERT_TRUE(in_world.count(link.parent)) << link.frame << " comes before its parent " << link.parent;
    const Pose& parent = in_world[link.parent];
    Pose& pose = in_world[link.frame];
    mju_mulPose(pose.position, pose.quaternion, parent.position, parent.quaternion, link.in_parent.position,
                link.in_parent.quaternion);
  }
  for (const char* body : {"torso", "forearm", "finger_left"}) {
    const int id = requireId(model.get(), mjOBJ_BODY, body);
    for (int axis = 0; axis < 3; ++axis) EXPECT_NEAR(in_world[body].position[axis], data->xpos[3 * id + axis], 1e-9) << body;
    EXPECT_NEAR(std::abs(mju_dot(in_world[body].quaternion, data->xquat + 4 * id, 4)), 1.0, 1e-9) << body;
  }
  EXPECT_FALSE(in_world.count("floor"));

  const std::vector<LinkShape> shapes = robotShapes(model.get());
  const auto pad = std::find_if(shapes.begin(), shapes.end(), [](const LinkShape& s) {
    return s.frame == "finger_left" && s.type == ShapeType::Box;
  });
  ASSERT_NE(pad, shapes.end());
  EXPECT_DOUBLE_EQ(pad->half_extents[0], 0.035);
  EXPECT_EQ(std::count_if(shapes.begin(), shapes.end(), [](const LinkShape& s) { return s.type == ShapeType::Capsule; }), 3);
}

TEST(MujocoModel, MalformedModelsAndMissingNamesAreErrorsNotExits) {
  try {
    loadModelFromFiles({{"scene.xml", "<mujoco><worldbody><geom type='sphere' size='oops'/></worldbody></mujoco>"}},
                       "scene.xml", "variants/broken.yaml");
    FAIL() << "no error";
  } catch (const SimError& error) {
    EXPECT_NE(std::string(error.what()).find("variants/broken.yaml: "), std::string::npos) << error.what();
  }
  EXPECT_THROW(loadModelFile("/nonexistent/scene.xml"), SimError);
  const ModelPtr model = robotScene();
  try {
    requireId(model.get(), mjOBJ_JOINT, "arm_8");
    FAIL() << "no error";
  } catch (const SimError& error) {
    EXPECT_STREQ(error.what(), "the model has no joint named 'arm_8'");
  }
  installMujocoHandlers();
  EXPECT_THROW(mju_error("raised by the test"), SimError);  // the default handler would exit(1)
}

// A camera at the origin looking along +x at a red box whose face is 1.9 m
// away; a blue box inside a closed "drawer" box beside it.
const char* kRenderScene = R"(<mujoco>
  <compiler angle="radian" autolimits="true"/>
  <visual><global offwidth="640" offheight="480"/><quality offsamples="0"/><map znear="0.01" zfar="50"/></visual>
  <worldbody>
    <light pos="0 0 5" dir="0 0 -1" directional="true"/>
    <camera name="eye" pos="0 0 0" xyaxes="0 -1 0 0 0 1" fovy="45"/>
    <geom name="target" type="box" pos="2 0 0" size="0.1 0.4 0.4" rgba="1 0 0 1"/>
    <geom name="hidden" type="box" pos="2 1.2 0" size="0.1 0.1 0.1" rgba="0 0 1 1"/>
    <body name="drawer" pos="2 1.2 0">
      <joint name="drawer_slide" type="slide" axis="0 0 1" range="0 2"/>
      <geom name="drawer_shell" type="box" pos="-0.2 0 0" size="0.05 0.3 0.3" rgba="0.5 0.4 0.3 1" contype="0" conaffinity="0"/>
    </body>
  </worldbody>
</mujoco>)";

class Rendering : public ::testing::Test {
 protected:
  ModelPtr model = loadModelFromFiles({{"scene.xml", kRenderScene}}, "scene.xml", "render test");
  DataPtr data{mj_makeData(model.get())};
  OffscreenRenderer renderer{model.get(), 640, 480};

  void SetUp() override { mj_forward(model.get(), data.get()); }
  bool sees(const CameraImages& images, const std::string& geom) const {
    const int id = requireId(model.get(), mjOBJ_GEOM, geom);
    return std::count(images.geom.begin(), images.geom.end(), id) > 0;
  }
};

TEST_F(Rendering, DepthAlongTheOpticalAxisMatchesARayCast) {
  const CameraImages images = renderer.render(data.get(), "eye");
  const size_t centre = 240 * 640 + 320;
  const mjtNum origin[3] = {0, 0, 0}, axis[3] = {1, 0, 0};
  int hit = -1;
  const mjtNum ray = mj_ray(model.get(), data.get(), origin, axis, nullptr, 1, -1, &hit);
  EXPECT_EQ(hit, requireId(model.get(), mjOBJ_GEOM, "target"));
  EXPECT_NEAR(ray, 1.9, 1e-9);
  EXPECT_NEAR(images.depth[centre], ray, 0.005);
  EXPECT_EQ(images.geom[centre], hit);
  EXPECT_GT(images.rgb[3 * centre], 100);  // lit red
  EXPECT_GT(images.rgb[3 * centre], 2 * images.rgb[3 * centre + 2]);
  EXPECT_EQ(images.geom[0], -1);  // the top-left corner sees nothing
  EXPECT_EQ(images.depth[0], 0.0f);
}

TEST_F(Rendering, IntrinsicsFollowTheFieldOfView) {
  const Intrinsics intrinsics = renderer.render(data.get(), "eye").intrinsics;
  EXPECT_NEAR(intrinsics.fy, 240.0 / std::tan(22.5 * 3.14159265358979323846 / 180.0), 1e-9);
  EXPECT_DOUBLE_EQ(intrinsics.fx, intrinsics.fy);
  EXPECT_DOUBLE_EQ(intrinsics.cx, 319.5);
  // The box's left edge (y = +0.4 at depth 1.9) projects to u = cx - fx * 0.4 / 1.9.
  const CameraImages images = renderer.render(data.get(), "eye");
  const int target = requireId(model.get(), mjOBJ_GEOM, "target");
  int left = 640;
  for (int col = 0; col < 640; ++col)
    if (images.geom[240 * 640 + col] == target) left = std::min(left, col);
  EXPECT_NEAR(left, intrinsics.cx - intrinsics.fx * 0.4 / 1.9, 1.5);
}

// A preview is the colour image alone, as render() draws it, at its own size.
TEST_F(Rendering, AColourOnlyRenderIsTheRendersColourAtTheSizeAsked) {
  const CameraImages full = renderer.render(data.get(), "eye");
  const CameraImages colour = renderer.renderColour(data.get(), "eye", 640, 480);
  EXPECT_TRUE(colour.rgb == full.rgb);
  EXPECT_TRUE(colour.depth.empty() && colour.geom.empty());
  const CameraImages half = renderer.renderColour(data.get(), "eye", 320, 240);
  EXPECT_EQ(half.rgb.size(), 3u * 320 * 240);
  EXPECT_DOUBLE_EQ(half.intrinsics.fy, full.intrinsics.fy / 2);
  const size_t centre = 120 * 320 + 160;
  EXPECT_GT(half.rgb[3 * centre], 2 * half.rgb[3 * centre + 2]);  // the red box, as in the full image
  EXPECT_THROW(renderer.renderColour(data.get(), "eye", 641, 480), SimError);
  EXPECT_THROW(renderer.renderColour(data.get(), "eye", 0, 480), SimError);
}

TEST_F(Rendering, AnObjectInsideAClosedShellIsInvisibleUntilTheShellMoves) {
  EXPECT_FALSE(sees(renderer.render(data.get(), "eye"), "hidden"));
  data->qpos[model->jnt_qposadr[requireId(model.get(), mjOBJ_JOINT, "drawer_slide")]] = 1.0;
  mj_forward(model.get(), data.get());
  EXPECT_TRUE(sees(renderer.render(data.get(), "eye"), "hidden"));
}

TEST(RenderingSetup, TooSmallAnOffscreenBufferIsAClearError) {
  const ModelPtr model = loadModelFromFiles({{"scene.xml", kRenderScene}}, "scene.xml", "render test");
  try {
    OffscreenRenderer renderer(model.get(), 1280, 960);
    FAIL() << "no error";
  } catch (const SimError& error) {
    EXPECT_NE(std::string(error.what()).find("set <visual><global offwidth="), std::string::npos) << error.what();
  }
}

TEST(RenderingSetup, AMultisampledBufferIsRefusedBecauseItBlendsSegmentationIds) {
  const ModelPtr model = loadModelFromFiles(
      {{"scene.xml", "<mujoco><visual><global offwidth='64' offheight='48'/></visual><worldbody>"
                     "<camera name='eye'/><geom size='0.1'/></worldbody></mujoco>"}},
      "scene.xml", "multisampled");
  try {
    OffscreenRenderer renderer(model.get(), 64, 48);
    FAIL() << "no error";
  } catch (const SimError& error) {
    EXPECT_NE(std::string(error.what()).find("set <visual><quality offsamples=\"0\"/></visual>"), std::string::npos) << error.what();
  }
}

TEST(RenderingSetup, TheRobotHeadCameraSeesTheFloor) {
  const ModelPtr model = robotScene();
  DataPtr data(mj_makeData(model.get()));
  mj_forward(model.get(), data.get());
  OffscreenRenderer renderer(model.get(), 320, 240);
  const CameraImages images = renderer.render(data.get(), "head_camera");
  const int floor = requireId(model.get(), mjOBJ_GEOM, "floor");
  EXPECT_GT(std::count(images.geom.begin(), images.geom.end(), floor), 320 * 240 / 10);
}

}  // namespace
}  // namespace grab_tamp::test
