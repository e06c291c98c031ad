#include "swarm_coverage/offline/tour_annealing.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>
#include <utility>

#include "swarm_coverage/core/seeded_random.h"
#include "swarm_coverage/offline/local_search.h"
#include "swarm_coverage/offline/offline_plan.h"
#include "swarm_coverage/offline/tour_search.h"

namespace swarm_coverage {
namespace {

/// Weight of a move above the target in the score, against one move of total length.
constexpr long kExcessWeight = 4;
/// Share of proposals that take their source among the tours above the target (when there are any).
constexpr double kFromAboveTarget = 0.7;
/// Share of proposals that move a cell together with a grid neighbour in the same tour.
constexpr double kPairShare = 0.3;
/// Cells of a source tour tried for one that touches another tour, per proposal.
constexpr int kCellTries = 8;
/// Proposals between two looks at the deadline.
constexpr long kDeadlineStride = 64;

std::vector<long> sortedDescending(std::vector<long> lengths) {
  std::sort(lengths.begin(), lengths.end(), std::greater<long>());
  return lengths;
}

class Annealing {
 public:
  Annealing(const std::vector<Path>& tours, const AllPairsPaths& paths, const TourAnnealingOptions& options)
      : paths_(paths), graph_(paths.graph()), options_(options), random_(options.seed) {
    owner_.assign(graph_.vertexCount(), -1);
    fixed_.assign(graph_.vertexCount(), 0);
    for (const Path& tour : tours) fixed_[graph_.denseIndex(tour.front())] = 1;  // checked by annealTours
    // Each tour lists the cells of its walk that no earlier tour lists (never longer: a dropped visit is a shortcut).
    for (std::size_t i = 0; i < tours.size(); ++i) {
      const Path walk = expandTour(tours[i], paths_);
      Path own{walk.front()};
      for (std::size_t k = 1; k + 1 < walk.size(); ++k) {
        const int v = graph_.denseIndex(walk[k]);
        if (owner_[v] >= 0 || fixed_[v]) continue;
        owner_[v] = static_cast<int>(i);
        own.push_back(walk[k]);
      }
      own.push_back(walk.front());
      owner_[graph_.denseIndex(walk.front())] = static_cast<int>(i);
      descend(&own);
      lengths_.push_back(length(own));
      tours_.push_back(std::move(own));
    }
    best_tours_ = tours_;
    best_key_ = sortedDescending(lengths_);
    cap_ = best_key_.empty() ? 0 : best_key_[0];
  }

  TourAnnealingStats run(const Deadline& deadline) {
    TourAnnealingStats stats;
    const long per_cycle = std::max(1L, options_.proposals_per_cycle);
    const double cooling =
        std::pow(options_.end_temperature / options_.start_temperature, 1.0 / static_cast<double>(per_cycle));
    double temperature = options_.start_temperature;
    for (long p = 0; p < options_.max_proposals && tours_.size() > 1; ++p) {
      if (p % kDeadlineStride == 0 && deadline.passed()) break;
      if (cap_ <= options_.target) break;
      if (p > 0 && p % per_cycle == 0) {  // a new cooling from the best plan
        restoreBest();
        temperature = options_.start_temperature;
      }
      ++stats.proposals;
      const bool applied = propose(temperature);
      temperature *= cooling;
      if (!applied) continue;
      ++stats.accepted;
      if (*std::max_element(lengths_.begin(), lengths_.end()) < cap_ || sortedDescending(lengths_) < best_key_) {
        const long before = cap_;
        keepBest();
        if (cap_ < before) ++stats.new_longest;
      }
    }
    stats.final_max = cap_;
    return stats;
  }

  const std::vector<Path>& best() const { return best_tours_; }
  const std::vector<long>& bestKey() const { return best_key_; }

 private:
  long length(const Path& tour) const { return denseTourLength(tour, paths_); }
  void descend(Path* tour) const {
    if (tour->size() < 4) return;
    TourSearchOptions options;
    options.time_limit_s = 0.0;  // descent only
    improveSingleTour(tour, paths_, options);
  }
  long target() const { return cap_ - 2; }
  long score(long length) const { return kExcessWeight * std::max(0L, length - target()) + length; }

  /// One proposal at `temperature`; true when it was applied.
  bool propose(double temperature) {
    const int a = pickSource();
    if (a < 0) return false;
    const Path& from = tours_[a];
    VertexId v = -1;
    std::vector<int> partners;
    for (int attempt = 0; attempt < kCellTries && partners.empty(); ++attempt) {
      v = from[1 + random_.below(static_cast<std::uint32_t>(from.size() - 2))];
      if (fixed_[graph_.denseIndex(v)]) continue;
      for (VertexId u : graph_.neighbours(v)) {
        const int b = owner_[graph_.denseIndex(u)];
        if (b >= 0 && b != a && std::find(partners.begin(), partners.end(), b) == partners.end()) partners.push_back(b);
      }
    }
    if (partners.empty()) return false;
    const int b = partners[random_.below(static_cast<std::uint32_t>(partners.size()))];
    std::vector<VertexId> moving{v};
    if (random_.bernoulli(kPairShare)) {
      std::vector<VertexId> mates;
      for (VertexId u : graph_.neighbours(v)) {
        const int du = graph_.denseIndex(u);
        if (owner_[du] == a && !fixed_[du]) mates.push_back(u);
      }
      if (!mates.empty()) moving.push_back(mates[random_.below(static_cast<std::uint32_t>(mates.size()))]);
    }
    Path new_a;
    new_a.reserve(from.size());
    for (VertexId x : from) {
      if (std::find(moving.begin(), moving.end(), x) == moving.end()) new_a.push_back(x);
    }
    Path new_b = tours_[b];
    for (VertexId x : moving) new_b = withCheapestInsertion(new_b, x, paths_);
    descend(&new_a);
    descend(&new_b);
    const long la = length(new_a);
    const long lb = length(new_b);
    if (la > cap_ || lb > cap_) return false;
    const long delta = score(la) + score(lb) - score(lengths_[a]) - score(lengths_[b]);
    if (delta > 0 && !random_.bernoulli(std::exp(-static_cast<double>(delta) / temperature))) return false;
    for (VertexId x : moving) owner_[graph_.denseIndex(x)] = b;
    tours_[a] = std::move(new_a);
    tours_[b] = std::move(new_b);
    lengths_[a] = la;
    lengths_[b] = lb;
    return true;
  }

  /// A tour with a cell to give: most often one above the target; -1 when none has one.
  int pickSource() {
    above_.clear();
    movable_.clear();
    for (std::size_t i = 0; i < tours_.size(); ++i) {
      if (tours_[i].size() < 3) continue;
      movable_.push_back(static_cast<int>(i));
      if (lengths_[i] > target()) above_.push_back(static_cast<int>(i));
    }
    if (movable_.empty()) return -1;
    const std::vector<int>& pool = !above_.empty() && random_.bernoulli(kFromAboveTarget) ? above_ : movable_;
    return pool[random_.below(static_cast<std::uint32_t>(pool.size()))];
  }

  void keepBest() {
    best_tours_ = tours_;
    best_key_ = sortedDescending(lengths_);
    cap_ = best_key_[0];
  }
  void restoreBest() {
    tours_ = best_tours_;
    for (std::size_t i = 0; i < tours_.size(); ++i) {
      lengths_[i] = length(tours_[i]);
      for (std::size_t k = 1; k + 1 < tours_[i].size(); ++k)
        owner_[graph_.denseIndex(tours_[i][k])] = static_cast<int>(i);
    }
  }

  const AllPairsPaths& paths_;
  const NavigationGraph& graph_;
  const TourAnnealingOptions options_;
  SeededRandom random_;
  std::vector<Path> tours_;
  std::vector<long> lengths_;
  std::vector<int> owner_;   ///< per dense vertex: the tour listing it (-1: none yet)
  std::vector<char> fixed_;  ///< per dense vertex: a start (never moved)
  std::vector<Path> best_tours_;
  std::vector<long> best_key_;
  long cap_ = 0;  ///< longest tour of the best plan: no accepted move goes above it [moves]
  std::vector<int> above_, movable_;
};

}  // namespace

TourAnnealingStats annealTours(std::vector<Path>* tours, const AllPairsPaths& paths,
                               const TourAnnealingOptions& options, const Deadline& deadline) {
  std::vector<long> before;
  for (const Path& tour : *tours) {
    if (tour.size() < 2 || tour.front() != tour.back()) {
      throw std::invalid_argument("annealTours: a tour is not closed");
    }
    before.push_back(tourLength(tour, paths));  // throws when two of its vertices are not connected
  }
  before = sortedDescending(before);
  Annealing annealing(*tours, paths, options);
  TourAnnealingStats stats = annealing.run(deadline);
  if (annealing.bestKey() < before) {
    *tours = annealing.best();
  } else {
    stats.final_max = before.empty() ? 0 : before[0];
  }
  stats.initial_max = before.empty() ? 0 : before[0];
  return stats;
}

}  // namespace swarm_coverage
