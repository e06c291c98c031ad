/// @file intra_process.h
/// Publishing for the nodelet layout (issue 11): a message published as a shared pointer reaches a subscriber of
/// the same process (another nodelet of the same manager) as that very object, with no serialization and no copy
/// (roscpp's intra-process path); subscribers in other processes get it serialized as usual.
#pragma once

#include <ros/node_handle.h>
#include <ros/publisher.h>

#include <boost/make_shared.hpp>
#include <string>
#include <utility>

namespace swarm_coverage {

/// Where a robot node's vehicle poses come from and its targets go (issue 11, item 5).
enum class PoseFeed {
  kOwnTopics,  ///< it subscribes quad_<i>/pose and publishes each answer on quad_<i>/target (standalone, field)
  kHost,       ///< a swarm host nodelet hands it the poses of `swarm_poses` (answerPose) and sends the answers
               ///< itself on `swarm_targets`; quad_<i>/target is still advertised, and the vehicle's subscription
               ///< to it still counts for the robot's readiness
};

/// Publishes `message` through a boost::shared_ptr (the zero-copy path). The message must not be changed after
/// publishing, so it is taken by value.
template <class Message>
void publishShared(const ros::Publisher& publisher, Message message) {
  publisher.publish(boost::make_shared<Message>(std::move(message)));
}

/// Notes that a node object of this process subscribed `topic` (relative to `node`) and is waited for by a
/// publisher's subscriberCount(). roscpp keeps one subscription per topic and process: every nodelet of a manager
/// that subscribes the same topic shares it, and a publisher sees a single intra-process subscriber for all of
/// them. Call once per subscribing object, right after its subscribe(); a note stays for the process's lifetime.
void noteSubscriber(const ros::NodeHandle& node, const std::string& topic);

/// The subscribers of `publisher`'s topic with every noted subscriber of this process counted once (the others,
/// in other processes, as roscpp counts them). Never more than there are: while roscpp has not yet connected the
/// noted local subscribers, one fewer. A standalone node (one object per process) gets getNumSubscribers().
int subscriberCount(const ros::Publisher& publisher);

}  // namespace swarm_coverage
