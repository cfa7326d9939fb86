// The participant id a new participant takes: never the id of a crashed
// participant whose shared-memory ports are still in /dev/shm (participant.cpp,
// fresh_participant_id). Loopback profile, a domain of its own.
#include "wns/dds/participant.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>

namespace wns::dds {
namespace {

constexpr int kDomain = 42;

DdsOptions loopback() {
  DdsOptions o;
  o.domain_id = kDomain;
  o.profile_files = {WNS_LOOPBACK_FILE};
  return o;
}

int id_of(const Participant& p) { return p.get()->get_qos().wire_protocol().participant_id; }

// Fast DDS 2.9's default ports: 7400 + 250 domain + 10 (metatraffic) or 11 (user) + 2 id.
std::string lock_file(int id, int offset) {
  return "/dev/shm/fastrtps_port" + std::to_string(7400 + 250 * kDomain + offset + 2 * id) + "_el";
}

bool held(int id) { return std::ifstream(lock_file(id, 10)).good() || std::ifstream(lock_file(id, 11)).good(); }

// What a participant killed with SIGKILL leaves behind: its ports' lock
// files, removed again at the end of the test.
struct CrashLeftovers {
  explicit CrashLeftovers(int id) : id_(id) {
    for (int offset : {10, 11}) std::ofstream(lock_file(id_, offset)).put('\n');
  }
  ~CrashLeftovers() { clear(); }
  void clear() {
    for (int offset : {10, 11}) std::remove(lock_file(id_, offset).c_str());
  }
  int id_;
};

// Ids are relative to what this host's /dev/shm already holds for the domain
// (an earlier run that crashed leaves its ports too).
TEST(ParticipantId, ACrashedParticipantsPortsAreNotTakenAgain) {
  Participant first(loopback());
  const int f = id_of(first);
  ASSERT_GE(f, 0);
  EXPECT_TRUE(held(f));
  int crashed = f + 1;
  while (held(crashed)) ++crashed;
  CrashLeftovers leftovers(crashed);
  {
    Participant second(loopback());
    EXPECT_NE(id_of(second), f);
    EXPECT_NE(id_of(second), crashed);  // Fast DDS alone would reclaim the crashed id
    EXPECT_GT(id_of(second), crashed);
  }
  leftovers.clear();
  Participant third(loopback());
  EXPECT_EQ(id_of(third), crashed);  // free again once its ports are gone
}

}  // namespace
}  // namespace wns::dds
