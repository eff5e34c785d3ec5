// The baseline of inet_bag_bench, by hand with rosbag's own library: every image of a topic read
// from the bag into a cv::Mat. C++17: ROS 1's message headers do not compile as C++20.

#include <rosbag/bag.h>
#include <rosbag/query.h>
#include <rosbag/view.h>
#include <sensor_msgs/Image.h>

#include <opencv2/core.hpp>

#include <cstring>
#include <string>

namespace inet::bench {

/// Reads every image of `topic` in `path`; returns the sum of their first pixels (kept alive).
double readImagesByHand(const std::string& path, const std::string& topic, int& frames) {
  rosbag::Bag bag(path, rosbag::bagmode::Read);
  rosbag::View view(bag, rosbag::TopicQuery(std::vector<std::string>{topic}));
  double sum = 0;
  frames = 0;
  for (const rosbag::MessageInstance& m : view) {
    auto p = m.instantiate<sensor_msgs::Image>();
    cv::Mat img(static_cast<int>(p->height), static_cast<int>(p->width), CV_8UC3);
    const std::size_t row = static_cast<std::size_t>(img.cols) * 3;
    for (int r = 0; r < img.rows; ++r) std::memcpy(img.ptr(r), p->data.data() + static_cast<std::size_t>(p->step) * r, row);
    sum += img.at<cv::Vec3b>(0, 0)[0];
    ++frames;
  }
  return sum;
}

/// Writes `frames` VGA images (noise, a different seed each) on `topic`, 1/30 s apart.
void writeVgaBag(const std::string& path, const std::string& topic, int frames) {
  rosbag::Bag bag(path, rosbag::bagmode::Write);
  cv::RNG rng(7);
  for (int i = 0; i < frames; ++i) {
    cv::Mat img(480, 640, CV_8UC3);
    rng.fill(img, cv::RNG::UNIFORM, 0, 256);
    sensor_msgs::Image msg;
    ros::Time t(1000000000u + static_cast<std::uint32_t>(i / 30), static_cast<std::uint32_t>((i % 30) * 33333333));
    msg.header.stamp = t;
    msg.header.seq = static_cast<std::uint32_t>(i);
    msg.height = 480;
    msg.width = 640;
    msg.encoding = "bgr8";
    msg.step = 640 * 3;
    msg.data.assign(img.data, img.data + img.total() * 3);
    bag.write(topic, t, msg);
  }
  bag.close();
}

}  // namespace inet::bench
