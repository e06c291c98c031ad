#include "swarm_coverage/offline/tour_split.h"

#include <stdexcept>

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

}  // namespace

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

}  // namespace swarm_coverage
