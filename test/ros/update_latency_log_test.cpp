// The quads' update-latency log (update_latency_log.h): the exact lines that update_latency.py reads, and a
// clear ParameterError for a file that cannot be written.
#include "swarm_coverage/ros/update_latency_log.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "common/test_folders.h"

namespace swarm_coverage {
namespace {

std::string readAll(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(UpdateLatencyLog, WritesTheHeaderAndOneLinePerEvent) {
  const std::string path = testing_support::freshTestDir("update_latency_log") + "/quad_3_updates.csv";
  {
    UpdateLatencyLog log(path, 3);
    log.published(3, 1, 1000000000);
    log.received(0, 7, 1000000001);
    log.received(3, 1, 1000000002);
    EXPECT_EQ(log.path(), path);
  }  // closed: everything flushed
  EXPECT_EQ(readAll(path),
            "event,node,robot,seq,wall_ns\n"
            "pub,3,3,1,1000000000\n"
            "recv,3,0,7,1000000001\n"
            "recv,3,3,1,1000000002\n");
}

TEST(UpdateLatencyLog, FlushesWhileOpenAfterTheFlushPeriod) {
  const std::string path = testing_support::freshTestDir("update_latency_log_flush") + "/quad_0_updates.csv";
  UpdateLatencyLog log(path, 0);
  const std::int64_t t0 = 5000000000;
  log.published(0, 1, t0);  // the first event is past the period since "never": flushed
  EXPECT_EQ(readAll(path), "event,node,robot,seq,wall_ns\npub,0,0,1,5000000000\n");
  log.received(0, 1, t0 + 1000);  // within the period: still buffered
  log.received(1, 4, t0 + static_cast<std::int64_t>(UpdateLatencyLog::kFlushPeriodS * 1e9));
  EXPECT_EQ(readAll(path),
            "event,node,robot,seq,wall_ns\npub,0,0,1,5000000000\nrecv,0,0,1,5000001000\nrecv,0,1,4,5500000000\n");
}

TEST(UpdateLatencyLog, AnUnwritablePathIsAParameterError) {
  const std::string path = testing_support::testTmpPath("no_such_folder_for_latency") + "/sub/quad_0_updates.csv";
  try {
    UpdateLatencyLog log(path, 0);
    FAIL() << "no error for " << path;
  } catch (const ParameterError& e) {
    EXPECT_NE(std::string(e.what()).find("~latency_log: cannot write " + path), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace swarm_coverage
