#include "swarm_coverage/offline/tour_split.h"

#include <algorithm>
#include <functional>
#include <stdexcept>
#include <unordered_map>
#include <unordered_set>

namespace swarm_coverage {
namespace {

/// Greedy cut with every piece <= limit: the first index of each piece (into the inner vertices), or an empty
/// vector when more than `count` pieces would be needed.
std::vector<std::size_t> cutsWithin(const std::vector<long>& from_start, const std::vector<long>& to_start,
                                    const std::vector<long>& step, long limit, int count) {
  std::vector<std::size_t> firsts;
  const std::size_t n = to_start.size();
  std::size_t i = 0;
  while (i < n) {
    if (static_cast<int>(firsts.size()) == count) return {};
    firsts.push_back(i);
    long inner = 0;  // length from v_i to v_j along the tour
    std::size_t j = i;
    if (from_start[i] + to_start[i] > limit) return {};
    while (j + 1 < n && from_start[i] + inner + step[j] + to_start[j + 1] <= limit) {
      inner += step[j];
      ++j;
    }
    i = j + 1;
  }
  return firsts;
}

/// A cycle unrolled three times so that arcs never wrap: positions 0 .. 3n.
class UnrolledCycle {
 public:
  UnrolledCycle(const Path& cycle, const ShortestPathSource& paths) : paths_(paths) {
    vertices_.assign(cycle.begin(), cycle.end() - 1);
    const std::size_t n = vertices_.size();
    prefix_.assign(3 * n + 1, 0);  // positions up to 3n (see splitCycleAtStarts)
    for (std::size_t k = 1; k < prefix_.size(); ++k) prefix_[k] = prefix_[k - 1] + checked(at(k - 1), at(k));
  }
  std::size_t size() const { return vertices_.size(); }
  VertexId at(std::size_t k) const { return vertices_[k % vertices_.size()]; }
  /// Length of the closed tour over the arc p .. q-1 (p < q <= p + n): along the arc, then back in one walk.
  long arcCost(std::size_t p, std::size_t q) const {
    if (q <= p + 1) return 0;
    return prefix_[q - 1] - prefix_[p] + paths_.distance(at(q - 1), at(p));
  }

 private:
  long checked(VertexId a, VertexId b) const {
    const int d = paths_.distance(a, b);
    if (d < 0) throw std::invalid_argument("splitCycleAtStarts: two cycle vertices are not connected");
    return d;
  }
  const ShortestPathSource& paths_;
  std::vector<VertexId> vertices_;
  std::vector<long> prefix_;
};

/// With robot j's start at unrolled position t[j] (increasing, t[j] < t[0] + n) and the first arc beginning at
/// `first` (t[last] - n < first <= t[0]): the end q of each arc, each as long as possible within `limit`, or
/// empty when some arc cannot hold its start within the limit.
std::vector<std::size_t> arcEndsWithin(const UnrolledCycle& cycle, const std::vector<std::size_t>& t, std::size_t first,
                                       long limit) {
  const std::size_t n = cycle.size();
  std::vector<std::size_t> ends;
  std::size_t begin = first;
  for (std::size_t j = 0; j < t.size(); ++j) {
    if (cycle.arcCost(begin, t[j] + 1) > limit) return {};
    const std::size_t last_end = j + 1 < t.size() ? t[j + 1] : first + n;
    if (j + 1 == t.size()) {
      if (cycle.arcCost(begin, last_end) > limit) return {};
      ends.push_back(last_end);
      break;
    }
    std::size_t q = t[j] + 1;
    while (q < last_end && cycle.arcCost(begin, q + 1) <= limit) ++q;
    ends.push_back(q);
    begin = q;
  }
  return ends;
}

}  // namespace

std::vector<Path> splitCycleAtStarts(const Path& cycle, const std::vector<VertexId>& starts,
                                     const ShortestPathSource& paths) {
  if (cycle.size() < 2 || cycle.front() != cycle.back()) {
    throw std::invalid_argument("splitCycleAtStarts: the cycle is not closed");
  }
  const UnrolledCycle unrolled(cycle, paths);
  const std::size_t n = unrolled.size();
  std::unordered_map<VertexId, std::size_t> position;
  for (std::size_t k = 0; k < n; ++k) {
    if (!position.emplace(unrolled.at(k), k).second)
      throw std::invalid_argument("splitCycleAtStarts: a vertex repeats");
  }
  // Robots in cycle order, beginning after the shortest gap.
  std::vector<std::pair<std::size_t, int>> order;
  for (std::size_t i = 0; i < starts.size(); ++i) {
    const auto found = position.find(starts[i]);
    if (found == position.end()) throw std::invalid_argument("splitCycleAtStarts: a start is not on the cycle");
    order.emplace_back(found->second, static_cast<int>(i));
  }
  std::sort(order.begin(), order.end());
  for (std::size_t j = 1; j < order.size(); ++j) {
    if (order[j].first == order[j - 1].first) throw std::invalid_argument("splitCycleAtStarts: two starts coincide");
  }
  const std::size_t robots = order.size();
  std::size_t shortest = 0;  // robot (in cycle order) with the shortest gap before its start
  auto gapBefore = [&](std::size_t j) {
    return j == 0 ? order[0].first + n - order[robots - 1].first : order[j].first - order[j - 1].first;
  };
  for (std::size_t j = 1; j < robots; ++j) {
    if (gapBefore(j) < gapBefore(shortest)) shortest = j;
  }
  std::vector<std::size_t> t;  // unrolled start positions from robot `shortest` on
  std::vector<int> robot_of;
  for (std::size_t k = 0; k < robots; ++k) {
    const std::size_t j = (shortest + k) % robots;
    std::size_t p = order[j].first;
    if (!t.empty() && p < t.back()) p += n;
    t.push_back(p);
    robot_of.push_back(order[j].second);
  }
  std::vector<std::size_t> shifted(t.size());  // positions n .. 3n-1, so that first cuts stay non-negative
  for (std::size_t k = 0; k < t.size(); ++k) shifted[k] = t[k] + n;
  const std::size_t gap = gapBefore(shortest);  // first cuts: t[0] - gap + 1 .. t[0]
  auto feasible = [&](long limit, std::size_t* first, std::vector<std::size_t>* ends) {
    for (std::size_t g = 0; g < gap; ++g) {
      const std::size_t candidate = t[0] + n - g;  // shifted by n so that positions stay non-negative
      std::vector<std::size_t> found = arcEndsWithin(unrolled, shifted, candidate, limit);
      if (!found.empty()) {
        *first = candidate;
        *ends = std::move(found);
        return true;
      }
    }
    return false;
  };
  long low = 0;
  long high = unrolled.arcCost(n, 2 * n);  // one robot taking the whole cycle: always feasible
  std::size_t first = 0;
  std::vector<std::size_t> ends;
  while (low < high) {
    const long middle = low + (high - low) / 2;
    if (feasible(middle, &first, &ends)) {
      high = middle;
    } else {
      low = middle + 1;
    }
  }
  feasible(high, &first, &ends);
  std::vector<Path> tours(starts.size());
  std::size_t begin = first;
  for (std::size_t k = 0; k < robots; ++k) {
    const std::size_t s = t[k] + n;
    Path& tour = tours[static_cast<std::size_t>(robot_of[k])];
    for (std::size_t q = s; q < ends[k]; ++q) tour.push_back(unrolled.at(q));
    for (std::size_t q = begin; q < s; ++q) tour.push_back(unrolled.at(q));
    tour.push_back(unrolled.at(s));
    begin = ends[k];
  }
  return tours;
}

std::vector<Path> splitClosedTour(const Path& giant, int count, const ShortestPathSource& paths) {
  if (count < 1) throw std::invalid_argument("splitClosedTour: count must be at least 1");
  if (giant.size() < 2 || giant.front() != giant.back()) {
    throw std::invalid_argument("splitClosedTour: the tour is not closed");
  }
  const VertexId start = giant.front();
  const Path inner(giant.begin() + 1, giant.end() - 1);
  const std::size_t n = inner.size();
  std::vector<long> from_start(n);
  std::vector<long> to_start(n);
  std::vector<long> step(n > 0 ? n - 1 : 0);
  long total = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const int there = paths.distance(start, inner[k]);
    const int back = paths.distance(inner[k], start);
    if (there < 0 || back < 0) throw std::invalid_argument("splitClosedTour: a vertex is not connected to the start");
    from_start[k] = there;
    to_start[k] = back;
    total += there + back;
    if (k + 1 < n) {
      const int value = paths.distance(inner[k], inner[k + 1]);
      if (value < 0) throw std::invalid_argument("splitClosedTour: two consecutive vertices are not connected");
      step[k] = value;
      total += value;
    }
  }
  std::vector<Path> tours(static_cast<std::size_t>(count), Path{start, start});
  if (n == 0) return tours;
  // Bisection on the limit: `high` is always feasible (one piece holding the whole tour is no longer than total).
  long low = 0;
  long high = total;
  while (low < high) {
    const long middle = low + (high - low) / 2;
    if (cutsWithin(from_start, to_start, step, middle, count).empty()) {
      low = middle + 1;
    } else {
      high = middle;
    }
  }
  const std::vector<std::size_t> firsts = cutsWithin(from_start, to_start, step, high, count);
  for (std::size_t p = 0; p < firsts.size(); ++p) {
    const std::size_t end = p + 1 < firsts.size() ? firsts[p + 1] : n;
    Path& tour = tours[p];
    tour.assign(1, start);
    tour.insert(tour.end(), inner.begin() + static_cast<std::ptrdiff_t>(firsts[p]),
                inner.begin() + static_cast<std::ptrdiff_t>(end));
    tour.push_back(start);
  }
  return tours;
}

namespace {

std::vector<long> sortedLengths(const std::vector<Path>& tours, const ShortestPathSource& paths) {
  std::vector<long> key;
  for (const Path& tour : tours) {
    long length = 0;
    for (std::size_t k = 1; k < tour.size(); ++k) {
      const int d = paths.distance(tour[k - 1], tour[k]);
      if (d < 0) throw std::invalid_argument("resplitTours: two tour vertices are not connected");
      length += d;
    }
    key.push_back(length);
  }
  std::sort(key.begin(), key.end(), std::greater<long>());
  return key;
}

}  // namespace

std::vector<Path> resplitTours(const std::vector<Path>& tours, const std::vector<VertexId>& starts,
                               const ShortestPathSource& paths, bool* changed) {
  if (changed != nullptr) *changed = false;
  if (tours.size() != starts.size()) throw std::invalid_argument("resplitTours: one tour per start is needed");
  std::unordered_set<VertexId> seen(starts.begin(), starts.end());
  if (seen.size() != starts.size()) throw std::invalid_argument("resplitTours: the starts are not distinct");
  // Each tour as an arc: its start, then its other vertices in order of first visit (the other starts left out).
  std::vector<Path> arcs(tours.size());
  for (std::size_t i = 0; i < tours.size(); ++i) {
    const Path& tour = tours[i];
    if (tour.empty() || tour.front() != starts[i] || tour.back() != starts[i]) {
      throw std::invalid_argument("resplitTours: a tour is not closed at its start");
    }
    arcs[i].push_back(starts[i]);
    for (VertexId v : tour) {
      if (seen.insert(v).second) arcs[i].push_back(v);
    }
  }
  if (tours.size() < 2) return tours;
  // Chain the arcs: next, the unused arc whose start is nearest to the end of the chain so far.
  std::vector<char> used(arcs.size(), 0);
  Path cycle;
  std::size_t current = 0;
  for (std::size_t count = 0; count < arcs.size(); ++count) {
    used[current] = 1;
    cycle.insert(cycle.end(), arcs[current].begin(), arcs[current].end());
    long nearest = -1;
    std::size_t next = current;
    for (std::size_t j = 0; j < arcs.size(); ++j) {
      if (used[j]) continue;
      const int d = paths.distance(cycle.back(), starts[j]);
      if (d >= 0 && (nearest < 0 || d < nearest)) {
        nearest = d;
        next = j;
      }
    }
    if (nearest < 0 && count + 1 < arcs.size()) return tours;  // another component: nothing to chain
    current = next;
  }
  cycle.push_back(cycle.front());
  std::vector<Path> best = tours;
  std::vector<long> best_key = sortedLengths(tours, paths);
  for (int direction = 0; direction < 2; ++direction) {
    if (direction == 1) std::reverse(cycle.begin(), cycle.end());
    std::vector<Path> split = splitCycleAtStarts(cycle, starts, paths);
    std::vector<long> key = sortedLengths(split, paths);
    if (key < best_key) {
      best_key = std::move(key);
      best = std::move(split);
      if (changed != nullptr) *changed = true;
    }
  }
  return best;
}

}  // namespace swarm_coverage
