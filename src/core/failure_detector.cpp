#include "swarm_coverage/core/failure_detector.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace swarm_coverage {

FailureDetector::FailureDetector(int robots, const FailureDetectorParams& params) : params_(params) {
  if (robots < 1) throw std::invalid_argument("FailureDetector: robots must be >= 1, not " + std::to_string(robots));
  if (!(params.timeout_s > 0.0) || !std::isfinite(params.timeout_s))
    throw std::invalid_argument("FailureDetector: timeout must be > 0 [s]");
  if (!(params.min_wall_silence_s >= 0.0))
    throw std::invalid_argument("FailureDetector: min wall silence must be >= 0");
  if (!(params.max_credited_gap_s > 0.0)) throw std::invalid_argument("FailureDetector: max credited gap must be > 0");
  robots_.resize(static_cast<std::size_t>(robots));
}

FailureDetector::Robot& FailureDetector::robot(int i) {
  if (i < 0 || i >= robotCount())
    throw std::out_of_range("FailureDetector: robot " + std::to_string(i) + " outside 0.." +
                            std::to_string(robotCount() - 1));
  return robots_[static_cast<std::size_t>(i)];
}

const FailureDetector::Robot& FailureDetector::robot(int i) const {
  return const_cast<FailureDetector*>(this)->robot(i);
}

void FailureDetector::start(double now_s, double wall_s) {
  started_ = true;
  listened_ = 0.0;
  last_check_wall_ = wall_s;
  for (Robot& r : robots_) {
    r.last_sent_s = std::max(r.last_sent_s, now_s);
    r.listened_at_heard = 0.0;
  }
}

void FailureDetector::heard(int i, std::uint32_t seq, double sent_s, double now_s, double /*wall_s*/) {
  Robot& r = robot(i);
  if (r.heard_any && seq <= r.last_seq && seq != 1) {
    ++r.stats.stale;
    return;
  }
  ++r.stats.heard;
  if (r.heard_any && seq > r.last_seq + 1) r.stats.missed += static_cast<long>(seq - r.last_seq - 1);
  const double stamp = sent_s > 0.0 ? std::min(sent_s, now_s) : now_s;
  r.heard_sent_s = r.heard_any ? std::max(r.heard_sent_s, stamp) : stamp;
  r.heard_any = true;
  r.last_seq = seq;
  r.last_sent_s = std::max(r.last_sent_s, stamp);
  r.listened_at_heard = listened_;
}

std::vector<int> FailureDetector::check(double now_s, double wall_s) {
  std::vector<int> failed;
  if (!started_) return failed;
  const double gap = wall_s - last_check_wall_;
  if (gap > 0.0) listened_ += std::min(gap, params_.max_credited_gap_s);
  last_check_wall_ = std::max(last_check_wall_, wall_s);
  for (int i = 0; i < robotCount(); ++i) {
    Robot& r = robots_[static_cast<std::size_t>(i)];
    if (!r.watched || !r.judged) continue;
    if (now_s - r.last_sent_s > params_.timeout_s && listened_ - r.listened_at_heard > params_.min_wall_silence_s) {
      r.watched = false;
      failed.push_back(i);
    }
  }
  return failed;
}

void FailureDetector::remove(int i) { robot(i).watched = false; }

bool FailureDetector::watched(int i) const { return robot(i).watched; }

void FailureDetector::setJudged(int i, bool judged) { robot(i).judged = judged; }

bool FailureDetector::judged(int i) const { return robot(i).judged; }

bool FailureDetector::heardWithin(int i, double now_s, double within_s) const {
  const Robot& r = robot(i);
  return r.heard_any && now_s - r.heard_sent_s <= within_s;
}

double FailureDetector::silence(int i, double now_s) const { return started_ ? now_s - robot(i).last_sent_s : 0.0; }

double FailureDetector::wallSilence(int i) const { return listened_ - robot(i).listened_at_heard; }

const HeartbeatStatistics& FailureDetector::statistics(int i) const { return robot(i).stats; }

long FailureDetector::missedTotal() const {
  long total = 0;
  for (const Robot& r : robots_) total += r.stats.missed;
  return total;
}

}  // namespace swarm_coverage
