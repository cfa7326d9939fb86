// The participant id a new participant takes: never the id of a crashed
// participant whose shared-memory ports are still in /dev/shm (participant.cpp,
// participant_id_past_crashes). Loopback profile, a domain of its own.
#include "wns/dds/participant.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <set>
#include <string>
#include <vector>

#include <fcntl.h>
#include <sys/stat.h>
#include <ctime>

namespace wns::dds {
namespace {

constexpr int kDomain = 42;

DdsOptions loopback() {
  DdsOptions o;
  o.domain_id = kDomain;
  o.profile_files = {WNS_LOOPBACK_FILE};
  return o;
}

// Fast DDS 2.9's default ports: 7400 + 250 domain + 10 (metatraffic) or 11 (user) + 2 id.
std::string lock_file(int id, int offset) {
  return "/dev/shm/fastrtps_port" + std::to_string(7400 + 250 * kDomain + offset + 2 * id) + "_el";
}

bool has_port_files(int id) {
  return std::ifstream(lock_file(id, 10)).good() || std::ifstream(lock_file(id, 11)).good();
}

std::set<int> ids_with_port_files() {
  std::set<int> ids;
  for (int id = 0; id < 120; ++id) {
    if (has_port_files(id)) ids.insert(id);
  }
  return ids;
}

// The id whose port files a new participant created.
int new_id(const std::set<int>& before) {
  const std::set<int> after = ids_with_port_files();
  std::vector<int> added;
  std::set_difference(after.begin(), after.end(), before.begin(), before.end(), std::back_inserter(added));
  return added.size() == 1 ? added.front() : -1;
}

// What a participant killed with SIGKILL leaves behind: its ports' lock files,
// locked by no one; removed again at the end of the test.
struct CrashLeftovers {
  explicit CrashLeftovers(int id) : id_(id) {
    for (int offset : {10, 11}) {
      const std::string path = lock_file(id_, offset);
      std::ofstream(path).put('\n');
      // Made a minute ago: a younger lock file may be a starting participant's.
      const struct timespec times[2] = {{std::time(nullptr) - 60, 0}, {std::time(nullptr) - 60, 0}};
      ::utimensat(AT_FDCWD, path.c_str(), times, 0);
    }
  }
  ~CrashLeftovers() {
    for (int offset : {10, 11}) std::remove(lock_file(id_, offset).c_str());
  }
  int id_;
};

// Ids are relative to what this host's /dev/shm already holds for the domain
// (an earlier run that crashed leaves its ports too).
TEST(ParticipantId, ACrashedParticipantsPortsAreNotTakenAgain) {
  std::set<int> before = ids_with_port_files();
  Participant first(loopback());
  const int f = new_id(before);
  ASSERT_GE(f, 0);
  int crashed = f + 1;
  while (has_port_files(crashed)) ++crashed;
  CrashLeftovers leftovers(crashed);
  before = ids_with_port_files();
  Participant second(loopback());
  const int s = new_id(before);
  ASSERT_GE(s, 0);
  EXPECT_GT(s, crashed);  // not the crash's id, which Fast DDS alone would take again
}

}  // namespace
}  // namespace wns::dds
