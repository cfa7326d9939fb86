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

TEST(ParticipantId, ACrashedParticipantsPortsAreNotTakenAgain) {
  Participant first(loopback());
  EXPECT_EQ(id_of(first), 0);
  // What a participant killed with SIGKILL leaves behind: its ports' lock files.
  for (int offset : {10, 11}) std::ofstream(lock_file(1, offset)).put('\n');
  {
    Participant second(loopback());
    EXPECT_EQ(id_of(second), 2);  // 0 is held, 1 was left by a crash
  }
  for (int offset : {10, 11}) std::remove(lock_file(1, offset).c_str());
  Participant third(loopback());
  EXPECT_EQ(id_of(third), 1);  // the second's clean exit freed 2, and 1 is free again
}

}  // namespace
}  // namespace wns::dds
