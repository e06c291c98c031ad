/// @file update_latency_log.h
/// An opt-in wall-clock log of the `updateLRTACount` traffic of one online quad node (issue 11, item 5: count-update
/// latency, publish to the last subscriber). Each node writes its own CSV; scripts/bench-swarm joins the files of a
/// run (python/swarm_coverage_batch/update_latency.py): the latency of an update (robot, seq) is the latest receive
/// time over all receivers minus its publish time. All nodes of a run share one machine, hence one wall clock.
///
/// File format, one event a line after the header `event,node,robot,seq,wall_ns`:
///   `pub,NODE,ROBOT,SEQ,NS`  node NODE (= ROBOT) published its update SEQ at wall time NS [ns since the epoch];
///   `recv,NODE,ROBOT,SEQ,NS` node NODE's callback got update SEQ of robot ROBOT at wall time NS.
/// The message's own stamp is sim time (use_sim_time), which is why wall times are logged here.
#pragma once

#include <cstdint>
#include <fstream>
#include <string>

#include "swarm_coverage/ros/node_params.h"

namespace swarm_coverage {

/// One node's latency log; a node without `~latency_log` has none (no cost when off).
class UpdateLatencyLog {
 public:
  /// Seconds of wall time between flushes: a node killed without its destructor loses at most this much.
  static constexpr double kFlushPeriodS = 0.5;

  /// Creates (truncates) `path` and writes the header. @throw ParameterError when it cannot be written.
  UpdateLatencyLog(const std::string& path, int node) : path_(path), node_(node), out_(path, std::ios::trunc) {
    out_ << "event,node,robot,seq,wall_ns\n";
    out_.flush();
    if (!out_) throw ParameterError("~latency_log: cannot write " + path);
  }

  /// This node published update `seq` of `robot` at wall time `wall_ns` [ns].
  void published(int robot, std::uint32_t seq, std::int64_t wall_ns) { write("pub", robot, seq, wall_ns); }
  /// This node received update `seq` of `robot` at wall time `wall_ns` [ns].
  void received(int robot, std::uint32_t seq, std::int64_t wall_ns) { write("recv", robot, seq, wall_ns); }

  const std::string& path() const { return path_; }

 private:
  void write(const char* event, int robot, std::uint32_t seq, std::int64_t wall_ns) {
    out_ << event << ',' << node_ << ',' << robot << ',' << seq << ',' << wall_ns << '\n';
    if (wall_ns - last_flush_ns_ >= static_cast<std::int64_t>(kFlushPeriodS * 1e9)) {
      out_.flush();
      last_flush_ns_ = wall_ns;
    }
  }

  std::string path_;
  int node_;
  std::ofstream out_;
  std::int64_t last_flush_ns_ = 0;
};

}  // namespace swarm_coverage
