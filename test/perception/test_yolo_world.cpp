// The YOLO-World backend: decoding and class-wise NMS on known tensors, and
// end to end on a tiny ONNX model with the export's layout that the build
// generates (test/perception/make_tiny_yolo_world.py), before and after
// scripts/yolo_world_for_opencv.py rewrote its Einsum nodes.
#include <gtest/gtest.h>

#include "grab_tamp/perception/perception_error.h"
#include "grab_tamp/perception/yolo_world_detector.h"

namespace grab_tamp::perception {
namespace {

PerceptionSettings yoloSettings(const std::string& model) {
  auto settings = PerceptionSettings::load(GRAB_TAMP_CONFIG_DIR "/perception.yaml");
  settings.detector = "yolo_world";
  settings.yolo_world.model = model;
  settings.yolo_world.classes = GRAB_TAMP_TINY_YOLO_DIR "/classes.txt";
  return settings;
}

// 1 x (4 + 2) x N output with the given anchors (cx, cy, w, h, score 0, score 1).
cv::Mat output(const std::vector<std::array<float, 6>>& anchors) {
  const int size[] = {1, 6, static_cast<int>(anchors.size())};
  cv::Mat tensor(3, size, CV_32F);
  for (size_t a = 0; a < anchors.size(); ++a)
    for (int row = 0; row < 6; ++row) tensor.ptr<float>()[row * anchors.size() + a] = anchors[a][row];
  return tensor;
}

TEST(YoloDecode, SuppressesOverlapsWithinAClassAndUndoesTheLetterbox) {
  const cv::Mat tensor = output({
      {100, 180, 40, 40, 0.9f, 0.1f},  // class 0, best
      {104, 182, 40, 40, 0.8f, 0.1f},  // class 0, overlaps the best: suppressed
      {102, 180, 40, 40, 0.1f, 0.7f},  // class 1 at the same place: kept (NMS is per class)
      {400, 300, 20, 20, 0.2f, 0.1f},  // below the threshold
  });
  const Letterbox letterbox{0.5, 0, 80};  // 1280x960 scaled by 0.5, padded 80 at the top
  const auto found = decodeYoloOutput(tensor, 2, 0.25, 0.45, letterbox, cv::Size(1280, 960));
  ASSERT_EQ(found.size(), 2u);
  EXPECT_EQ(found[0].class_id, 0);
  EXPECT_FLOAT_EQ(found[0].score, 0.9f);
  EXPECT_EQ(found[0].box, cv::Rect(160, 160, 80, 80));  // (100 +- 20) / 0.5, ((180 - 80) +- 20) / 0.5
  EXPECT_EQ(found[1].class_id, 1);
}

TEST(YoloDecode, AnOutputOfTheWrongShapeIsAClearError) {
  const cv::Mat tensor = output({{1, 2, 3, 4, 0.5f, 0.5f}});
  try {
    decodeYoloOutput(tensor, 3, 0.25, 0.45, Letterbox{}, cv::Size(640, 480));
    FAIL() << "accepted a 1x6xN output for 3 classes";
  } catch (const PerceptionError& error) {
    EXPECT_NE(std::string(error.what()).find("not 1x7xN for 3 classes"), std::string::npos) << error.what();
  }
}

TEST(YoloLetterbox, KeepsTheAspectRatioAndCentresThePadding) {
  Letterbox letterbox;
  const cv::Mat blob = letterboxBlob(cv::Mat(480, 640, CV_8UC3, cv::Scalar(255, 0, 0)), 640, letterbox);
  EXPECT_DOUBLE_EQ(letterbox.scale, 1.0);
  EXPECT_EQ(letterbox.pad_y, 80);
  EXPECT_EQ(blob.size[1], 3);
  EXPECT_FLOAT_EQ(blob.ptr<float>()[0], 114.0f / 255.0f);                  // red channel, top padding
  EXPECT_FLOAT_EQ(blob.ptr<float>()[320 * 640 + 320], 1.0f);               // red channel, image centre
}

// A black room 1 m away with a red 32 x 32 tile and a green 64 x 64 tile
// nearer, both tilted so that depth alone separates them from the wall.
SensorFrame tiles() {
  SensorFrame frame;
  frame.view = "front";
  frame.camera = {640, 480, 500, 500, 319.5, 239.5};
  frame.rgb = cv::Mat(480, 640, CV_8UC3, cv::Scalar(0, 0, 0));
  frame.depth = cv::Mat(480, 640, CV_32FC1, cv::Scalar(1.0f));
  const cv::Rect red(96, 176, 32, 32), green(384, 48, 64, 64);  // stride-32 cells once letterboxed (+80 rows)
  frame.rgb(red).setTo(cv::Scalar(255, 0, 0));
  frame.rgb(green).setTo(cv::Scalar(0, 255, 0));
  for (const cv::Rect& tile : {red, green})
    for (int v = tile.y; v < tile.br().y; ++v)
      for (int u = tile.x; u < tile.br().x; ++u) frame.depth.at<float>(v, u) = 0.8f + 0.002f * (u - tile.x);
  return frame;
}

class TinyYoloWorld : public ::testing::TestWithParam<std::string> {};

TEST_P(TinyYoloWorld, DetectsTheQueriedTilesWithDepthMasks) {
  YoloWorldDetector detector(yoloSettings(std::string(GRAB_TAMP_TINY_YOLO_DIR "/") + GetParam()));
  EXPECT_EQ(detector.classes(), (std::vector<std::string>{"red block", "green block"}));
  const auto both = detector.detect(tiles(), {"red block", "green block"});
  int red = 0, green = 0;
  for (const auto& detection : both) {
    if (detection.label == "red block") {
      ++red;
      EXPECT_EQ(detection.box, cv::Rect(96, 176, 32, 32));
      EXPECT_GT(detection.score, 0.9);
      EXPECT_EQ(cv::countNonZero(detection.mask), 32 * 32);  // the whole tile, none of the wall
    } else {
      ++green;
      EXPECT_TRUE((detection.box & cv::Rect(384, 48, 64, 64)) == detection.box);
    }
  }
  EXPECT_EQ(red, 1);
  EXPECT_EQ(green, 4);  // four cells, side by side: no overlap for NMS to remove
  const auto only_red = detector.detect(tiles(), {"red block"});
  ASSERT_EQ(only_red.size(), 1u);
  EXPECT_EQ(only_red[0].label, "red block");
}

INSTANTIATE_TEST_SUITE_P(RewrittenEinsum, TinyYoloWorld,
                         ::testing::Values("tiny_yolo_world_opencv.onnx", "tiny_yolo_world_computed_opencv.onnx"));

TEST(TinyYoloWorld, TheExportAsIsNamesTheRewriteScript) {
  try {
    YoloWorldDetector detector(yoloSettings(GRAB_TAMP_TINY_YOLO_DIR "/tiny_yolo_world.onnx"));
    FAIL() << "OpenCV 4.6 loaded Einsum nodes; the rewrite may no longer be needed";
  } catch (const PerceptionError& error) {
    EXPECT_NE(std::string(error.what()).find("yolo_world_for_opencv.py"), std::string::npos) << error.what();
  }
}

TEST(TinyYoloWorld, MissingFilesAreClearErrors) {
  EXPECT_THROW(YoloWorldDetector(yoloSettings("")), PerceptionError);
  auto settings = yoloSettings(GRAB_TAMP_TINY_YOLO_DIR "/tiny_yolo_world_opencv.onnx");
  settings.yolo_world.classes = "/nonexistent/classes.txt";
  try {
    YoloWorldDetector detector(settings);
    FAIL();
  } catch (const PerceptionError& error) {
    EXPECT_NE(std::string(error.what()).find("/nonexistent/classes.txt: cannot open"), std::string::npos);
  }
}

}  // namespace
}  // namespace grab_tamp::perception
