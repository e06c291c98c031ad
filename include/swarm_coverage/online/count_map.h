/// @file count_map.h
/// The shared state of the online coverage algorithms (thesis ch. 3): the count map each robot keeps,
/// the count-update message that changes it (ROS topic updateLRTACount, Fig. 3.1) and the
/// duplicate filter that makes applying a message idempotent.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "swarm_coverage/core/navigation_graph.h"

namespace swarm_coverage {

/// Numbers the directed edges of a NavigationGraph: edge (v, neighbours(v)[i]) has id offset(v) + i.
/// Gives flat per-edge arrays (edge counts k_ij, transition probabilities p_ij) in O(|V| + |E|).
class EdgeIndex {
 public:
  /// Builds the index of `graph` (the index copies what it needs; the graph need not outlive it).
  explicit EdgeIndex(const NavigationGraph& graph);

  /// Number of directed edges (2 |E|).
  int directedEdgeCount() const { return offsets_.back(); }
  /// Id of the first directed edge leaving `v` (edges of v are offset(v) .. offset(v) + degree(v) - 1).
  /// @throw std::out_of_range outside the grid.
  int offset(VertexId v) const;
  /// Id of the directed edge from -> to, or -1 when they are not adjacent. O(degree).
  int edgeId(VertexId from, VertexId to) const;
  /// Number of cells of the indexed graph's grid.
  int cellCount() const { return static_cast<int>(offsets_.size()) - 1; }
  /// The neighbours of cell `v` (no range check) in 4 slots, increasing id, padded with -1: one cache line
  /// per vertex for the simulator's hot loop.
  const VertexId* slots(VertexId v) const { return &slots_[4 * static_cast<std::size_t>(v)]; }
  /// Hints the CPU to fetch the neighbour slots of `v` (no range check).
  void prefetch(VertexId v) const { __builtin_prefetch(slots(v)); }
  /// Target vertex of directed edge `edge_id`.
  VertexId target(int edge_id) const { return targets_[edge_id]; }
  /// True when both index the same graph structure.
  bool operator==(const EdgeIndex& other) const { return offsets_ == other.offsets_ && targets_ == other.targets_; }
  bool operator!=(const EdgeIndex& other) const { return !(*this == other); }

 private:
  std::vector<int> offsets_;  // per cell, plus one sentinel
  std::vector<VertexId> targets_;
  std::vector<VertexId> slots_;  // 4 per cell
};

/// One change of the shared state, published by a robot each time it chooses its next vertex and applied
/// by every robot, the sender included (thesis Fig. 3.1). The message is self-describing: applying it needs
/// no knowledge of the algorithm that produced it.
///
/// Delivery semantics (designed for a lossy, duplicating, reordering channel):
/// - (robot, seq) identifies a message; seq starts at 1 and grows by 1 per message of that robot.
///   UpdateFilter drops a message seen before, so applying is idempotent per (robot, seq).
/// - The count fields are increments of event counters (each increment is one decision of one robot).
///   Increments, not absolute values, because concurrent decisions of two robots on the same counter must
///   both count; with at-most-once delivery a robot's copy is then always a lower bound of the true
///   count, exact when no message is lost. A lost message is lost information only.
/// - The LRTA* value is absolute and merged by maximum: LRTA* values never decrease (see Lrta), so the
///   merge is commutative and idempotent, and any later message about a vertex repairs an earlier loss.
struct CountUpdate {
  int robot = 0;                ///< sender id, 0..N-1
  std::uint32_t seq = 0;        ///< sender's message number, 1, 2, ...
  VertexId from = -1;           ///< vertex where the sender decided
  VertexId to = -1;             ///< vertex the sender moves to (a neighbour of `from`)
  int visit_increment = 0;      ///< added to the visit count c(to): the move is counted when chosen
  int edge_increment = 0;       ///< added to the edge count k(from, to) (Edge Counting, PatrolGRAPH*)
  int departure_increment = 0;  ///< added to the departure count of `from` (PatrolGRAPH*'s c(v))
  int lrta_value = -1;          ///< new c_LRTA(from), merged by max; -1 when the message carries none

  bool operator==(const CountUpdate& o) const {
    return robot == o.robot && seq == o.seq && from == o.from && to == o.to && visit_increment == o.visit_increment &&
           edge_increment == o.edge_increment && departure_increment == o.departure_increment &&
           lrta_value == o.lrta_value;
  }
};

/// Which optional counters a CountMap keeps (visit counts are always kept).
struct CountFields {
  bool lrta = false;        ///< c_LRTA per vertex
  bool departures = false;  ///< departures per vertex
  bool edges = false;       ///< k per directed edge
};

/// One robot's copy of the shared counts, in flat arrays indexed by cell id / directed edge id.
class CountMap {
 public:
  /// All counts zero. Keeps `index` alive (it is shared between copies).
  CountMap(std::shared_ptr<const EdgeIndex> index, CountFields fields);

  /// Counts one visit for each start (a robot's start is its first visit, thesis appendix A: c = 1 at t = 0).
  /// @throw std::out_of_range for a start outside the grid.
  void countStarts(const std::vector<VertexId>& starts);

  /// Applies one update (no duplicate check: see UpdateFilter).
  /// @throw std::out_of_range if from/to are outside the grid; std::invalid_argument if the message changes a
  /// counter this map does not keep or an edge count of two non-adjacent vertices.
  void apply(const CountUpdate& update);

  /// Visit count c(v) (thesis's vertex count; Node Counting's decision value).
  int visits(VertexId v) const { return visits_[v]; }
  /// c_LRTA(v) (0 when not kept).
  int lrta(VertexId v) const { return lrta_.empty() ? 0 : lrta_[v]; }
  /// Departures decided at v (0 when not kept).
  int departures(VertexId v) const { return departures_.empty() ? 0 : departures_[v]; }
  /// Edge count k of directed edge `edge_id` (EdgeIndex numbering; 0 when not kept).
  int edgeCount(int edge_id) const { return edges_.empty() ? 0 : edges_[edge_id]; }

  /// Hints the CPU to fetch the counts a choice at `v` reads (cells v - width, v, v + width of a grid of
  /// that width: the 4-neighbourhood). No effect on the values; ids outside the grid are ignored.
  void prefetch(VertexId v, int width) const {
    const int cells = static_cast<int>(visits_.size());
    for (VertexId c : {v - width, v, v + width}) {
      if (c < 0 || c >= cells) continue;
      __builtin_prefetch(&visits_[c]);
      if (!lrta_.empty()) __builtin_prefetch(&lrta_[c]);
    }
  }

  /// Whole arrays (per cell id / per directed edge id), e.g. for count-map pictures.
  const std::vector<int>& visitCounts() const { return visits_; }
  const std::vector<int>& lrtaValues() const { return lrta_; }
  const EdgeIndex& edgeIndex() const { return *index_; }
  const CountFields& fields() const { return fields_; }

 private:
  std::shared_ptr<const EdgeIndex> index_;
  CountFields fields_;
  std::vector<int> visits_;
  std::vector<int> lrta_;
  std::vector<int> departures_;
  std::vector<int> edges_;
};

/// Remembers which (robot, seq) pairs were accepted, so duplicates are ignored.
///
/// Per sender it keeps the highest seq seen and a 64-message window below it: a duplicate or a message
/// older than the window is rejected (a message delayed by more than 64 of its sender's later messages is
/// treated as lost). O(1) memory per sender and per check.
class UpdateFilter {
 public:
  /// A filter for senders 0..robot_count-1.
  explicit UpdateFilter(int robot_count = 0);
  /// True (and the pair is remembered) when (robot, seq) was not accepted before and is not too old.
  /// @throw std::out_of_range for a robot id outside 0..robot_count-1; std::invalid_argument for seq 0.
  bool accept(int robot, std::uint32_t seq);
  int robotCount() const { return static_cast<int>(highest_.size()); }

  static constexpr std::uint32_t kWindow = 64;

 private:
  std::vector<std::uint32_t> highest_;
  std::vector<std::uint64_t> window_;  // bit i: highest - 1 - i was seen
};

}  // namespace swarm_coverage
