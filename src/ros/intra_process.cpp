#include "swarm_coverage/ros/intra_process.h"

#include <map>
#include <mutex>

namespace swarm_coverage {

namespace {

std::mutex noted_mutex;
std::map<std::string, int> noted_subscribers;  ///< resolved topic -> noted subscribing objects of this process

}  // namespace

void noteSubscriber(const ros::NodeHandle& node, const std::string& topic) {
  const std::string resolved = node.resolveName(topic);
  std::lock_guard<std::mutex> lock(noted_mutex);
  ++noted_subscribers[resolved];
}

int subscriberCount(const ros::Publisher& publisher) {
  const int links = static_cast<int>(publisher.getNumSubscribers());  // the local ones as one intra-process link
  int local = 0;
  {
    std::lock_guard<std::mutex> lock(noted_mutex);
    const auto found = noted_subscribers.find(publisher.getTopic());
    if (found != noted_subscribers.end()) local = found->second;
  }
  return local > 0 ? links - 1 + local : links;
}

}  // namespace swarm_coverage
