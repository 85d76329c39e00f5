#pragma once
// Small builders of rviz markers, shared by the nodes that draw.
#include <ros/time.h>
#include <std_msgs/ColorRGBA.h>
#include <visualization_msgs/MarkerArray.h>

#include <string>

namespace grab_tamp::nodes {

inline std_msgs::ColorRGBA colour(float r, float g, float b, float a = 1.0f) {
  std_msgs::ColorRGBA c;
  c.r = r;
  c.g = g;
  c.b = b;
  c.a = a;
  return c;
}

// An ADD marker with an identity pose, stamped now.
inline visualization_msgs::Marker makeMarker(const std::string& frame, const std::string& ns, int id, int type) {
  visualization_msgs::Marker m;
  m.header.frame_id = frame;
  m.header.stamp = ros::Time::now();
  m.ns = ns;
  m.id = id;
  m.type = type;
  m.action = visualization_msgs::Marker::ADD;
  m.pose.orientation.w = 1.0;
  return m;
}

// The first marker of an array that replaces everything drawn before.
inline visualization_msgs::Marker deleteAllMarkers() {
  visualization_msgs::Marker m;
  m.action = visualization_msgs::Marker::DELETEALL;
  return m;
}

}  // namespace grab_tamp::nodes
