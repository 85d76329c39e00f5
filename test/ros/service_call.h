#pragma once
// Calls a node's service from a rostest, waiting for it to come up.
#include <gtest/gtest.h>
#include <ros/ros.h>

#include <string>

namespace grab_tamp::test {

template <typename Service>
typename Service::Response callService(const std::string& name, typename Service::Request request) {
  ros::NodeHandle nh;
  ros::ServiceClient client = nh.serviceClient<Service>(name);
  EXPECT_TRUE(client.waitForExistence(ros::Duration(20.0))) << name << " did not come up";
  Service service;
  service.request = std::move(request);
  EXPECT_TRUE(client.call(service)) << "calling " << name << " failed";
  return service.response;
}

}  // namespace grab_tamp::test
