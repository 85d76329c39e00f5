# grab_tamp_perception: detectors (simulated, YOLO-World via OpenCV DNN),
# geometry from segmented depth (PCL), association. Pure C++17, no ROS headers.
find_package(PCL 1.10 REQUIRED COMPONENTS common filters search kdtree sample_consensus segmentation)
find_package(OpenCV REQUIRED COMPONENTS core imgproc dnn)
find_package(Eigen3 REQUIRED)

add_library(grab_tamp_perception
  src/association.cpp
  src/depth_segmentation.cpp
  src/detector.cpp
  src/geometry.cpp
  src/observation.cpp
  src/perception_settings.cpp
  src/sensor_frame.cpp
  src/sim_detector.cpp
  src/yolo_world_detector.cpp
)
target_include_directories(grab_tamp_perception PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_include_directories(grab_tamp_perception SYSTEM PUBLIC ${PCL_INCLUDE_DIRS} ${OpenCV_INCLUDE_DIRS})
target_link_libraries(grab_tamp_perception PUBLIC grab_tamp_core ${PCL_LIBRARIES} ${OpenCV_LIBS} Eigen3::Eigen)
target_compile_definitions(grab_tamp_perception PUBLIC ${PCL_DEFINITIONS})
set_target_properties(grab_tamp_perception PROPERTIES POSITION_INDEPENDENT_CODE ON)
