#include "grab_tamp/perception/yolo_world_detector.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <fstream>
#include <map>

#include "grab_tamp/perception/depth_segmentation.h"
#include "grab_tamp/perception/perception_error.h"

namespace grab_tamp::perception {
namespace {

constexpr int kBoxRows = 4;
const cv::Scalar kPadding(114, 114, 114);

std::vector<std::string> readClasses(const std::string& path) {
  std::ifstream file(path);
  if (!file) throw PerceptionError(path + ": cannot open the class list");
  std::vector<std::string> classes;
  std::string line;
  while (std::getline(file, line)) {
    line.erase(std::find_if(line.rbegin(), line.rend(), [](unsigned char c) { return !std::isspace(c); }).base(),
               line.end());
    if (!line.empty()) classes.push_back(line);
  }
  if (classes.empty()) throw PerceptionError(path + ": the class list is empty");
  return classes;
}

cv::dnn::Net readModel(const std::string& path) {
  if (path.empty()) throw PerceptionError("yolo_world.model: no ONNX model given");
  try {
    cv::dnn::Net net = cv::dnn::readNetFromONNX(path);
    if (net.empty()) throw PerceptionError(path + ": OpenCV DNN read an empty network");
    return net;
  } catch (const cv::Exception& error) {
    throw PerceptionError(path + ": OpenCV DNN cannot load the model (run scripts/yolo_world_for_opencv.py on a "
                                 "YOLO-World export first): " + error.msg);
  }
}

}  // namespace

cv::Mat letterboxBlob(const cv::Mat& rgb, int size, Letterbox& letterbox) {
  letterbox.scale = std::min(static_cast<double>(size) / rgb.cols, static_cast<double>(size) / rgb.rows);
  const int w = static_cast<int>(std::round(rgb.cols * letterbox.scale));
  const int h = static_cast<int>(std::round(rgb.rows * letterbox.scale));
  letterbox.pad_x = (size - w) / 2;
  letterbox.pad_y = (size - h) / 2;
  cv::Mat square(size, size, CV_8UC3, kPadding);
  cv::resize(rgb, square(cv::Rect(letterbox.pad_x, letterbox.pad_y, w, h)), cv::Size(w, h), 0, 0, cv::INTER_LINEAR);
  return cv::dnn::blobFromImage(square, 1.0 / 255.0, cv::Size(size, size), cv::Scalar(), false, false, CV_32F);
}

std::vector<BoxDetection> decodeYoloOutput(const cv::Mat& output, size_t classes, double score_threshold,
                                           double nms_threshold, const Letterbox& letterbox, cv::Size image) {
  if (output.dims != 3 || output.size[0] != 1 || output.size[1] != static_cast<int>(kBoxRows + classes))
    throw PerceptionError("yolo_world: the model's output is not 1x" + std::to_string(kBoxRows + classes) +
                          "xN for " + std::to_string(classes) + " classes");
  const int anchors = output.size[2];
  const cv::Mat rows(kBoxRows + static_cast<int>(classes), anchors, CV_32F, const_cast<float*>(output.ptr<float>()));
  std::map<int, std::vector<cv::Rect>> boxes;
  std::map<int, std::vector<float>> scores;
  const cv::Rect frame(0, 0, image.width, image.height);
  for (int a = 0; a < anchors; ++a) {
    int best = 0;
    for (int c = 1; c < static_cast<int>(classes); ++c)
      if (rows.at<float>(kBoxRows + c, a) > rows.at<float>(kBoxRows + best, a)) best = c;
    const float score = rows.at<float>(kBoxRows + best, a);
    if (score < score_threshold) continue;
    const double cx = (rows.at<float>(0, a) - letterbox.pad_x) / letterbox.scale;
    const double cy = (rows.at<float>(1, a) - letterbox.pad_y) / letterbox.scale;
    const double w = rows.at<float>(2, a) / letterbox.scale, h = rows.at<float>(3, a) / letterbox.scale;
    const cv::Rect box = cv::Rect(cv::Point(static_cast<int>(std::round(cx - w / 2)), static_cast<int>(std::round(cy - h / 2))),
                                  cv::Point(static_cast<int>(std::round(cx + w / 2)), static_cast<int>(std::round(cy + h / 2)))) &
                         frame;
    if (box.empty()) continue;
    boxes[best].push_back(box);
    scores[best].push_back(score);
  }
  std::vector<BoxDetection> kept;
  for (const auto& [class_id, class_boxes] : boxes) {
    std::vector<int> indices;
    cv::dnn::NMSBoxes(class_boxes, scores[class_id], static_cast<float>(score_threshold),
                      static_cast<float>(nms_threshold), indices);
    for (int i : indices) kept.push_back({class_id, scores[class_id][i], class_boxes[i]});
  }
  std::sort(kept.begin(), kept.end(), [](const BoxDetection& a, const BoxDetection& b) { return a.score > b.score; });
  return kept;
}

YoloWorldDetector::YoloWorldDetector(const PerceptionSettings& settings)
    : settings_(settings), net_(readModel(settings.yolo_world.model)), classes_(readClasses(settings.yolo_world.classes)) {}

std::vector<Detection> YoloWorldDetector::detect(const SensorFrame& frame, const std::vector<std::string>& vocabulary) {
  validateFrame(frame);
  if (frame.rgb.empty()) throw PerceptionError("view '" + frame.view + "': yolo_world needs the rgb image");
  Letterbox letterbox;
  net_.setInput(letterboxBlob(frame.rgb, settings_.yolo_world.input_size, letterbox), "images");
  cv::Mat output;
  try {
    output = net_.forward("output0");
  } catch (const cv::Exception& error) {
    throw PerceptionError("yolo_world: inference failed: " + error.msg);
  }
  std::vector<Detection> detections;
  for (const auto& found : decodeYoloOutput(output, classes_.size(), settings_.yolo_world.score_threshold,
                                            settings_.yolo_world.nms_threshold, letterbox, frame.rgb.size())) {
    const std::string& label = classes_[found.class_id];
    if (std::find(vocabulary.begin(), vocabulary.end(), label) == vocabulary.end()) continue;
    Detection detection;
    detection.label = label;
    detection.score = found.score;
    detection.box = found.box;
    detection.mask = segmentBox(frame, detection.box, settings_.geometry);
    if (cv::countNonZero(detection.mask) < settings_.min_mask_pixels) continue;
    detections.push_back(std::move(detection));
  }
  return detections;
}

}  // namespace grab_tamp::perception
