// Fusion instances that share the wearers: who is alive (heard within a
// timeout), and which of them owns a wearer, by rendezvous (highest random
// weight) hashing, so that every instance with the same view agrees without
// talking, and when one goes only its wearers move.
#pragma once

#include <cstdint>
#include <limits>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace wns::fusion {

/// The weight of a wearer at a member: a 64-bit FNV-1a hash of both names,
/// finished with the splitmix64 mixer. Fixed by this definition (not
/// std::hash), so instances built apart agree.
std::uint64_t rendezvous_weight(std::string_view member, std::string_view device_id);

/// The shard of a wearer among `shards` (> 0): the same FNV-1a and splitmix64
/// hash of the device id alone, modulo the count. The gateways publish each
/// wearer into its shard's DDS partition, and fusion instances that share the
/// wearers own whole shards, so each subscribes to its own shards only.
std::uint32_t shard_of(std::string_view device_id, std::uint32_t shards);
/// The name a shard is weighed by in the rendezvous: "shard-K".
std::string shard_name(std::uint32_t shard);

class Membership {
 public:
  /// timeout_s: a member not heard for longer is taken to be gone. With
  /// shards > 0 a wearer goes with its shard (shard_of): the shard is weighed,
  /// not the wearer, so all the wearers of a shard have one owner.
  Membership(std::string self, double timeout_s, std::uint32_t shards = 0);

  /// A heartbeat of a member (this instance's own included) at now_s.
  void heard(const std::string& member, double now_s);
  /// A member that said it leaves.
  void left(const std::string& member);
  /// Drops the members not heard within the timeout; true when the set of
  /// alive members changed since the last call.
  bool update(double now_s);

  /// The latest last-heard time of the members dropped by the timeout since
  /// clear_dropped() (-infinity when none): an instance that has had input
  /// after it knows the silence is the other's, not its own link's.
  double dropped_heard_s() const { return dropped_heard_s_; }
  void clear_dropped();

  /// The alive members, sorted; this instance is always one.
  std::vector<std::string> alive() const;
  const std::string& self() const { return self_; }
  /// The alive member of highest weight for the wearer.
  const std::string& owner(std::string_view device_id) const;
  bool owns(std::string_view device_id) const { return owner(device_id) == self_; }
  /// The alive member of highest weight for a shard (shards > 0).
  const std::string& shard_owner(std::uint32_t shard) const;
  /// The shards this instance owns, ascending (empty when shards is 0).
  std::vector<std::uint32_t> owned_shards() const;

 private:
  std::string self_;
  double timeout_s_;
  std::uint32_t shards_;
  /// The alive member of highest weight for a key (a device id, or a shard's name).
  const std::string& owner_of_key(std::string_view key) const;
  std::map<std::string, double> last_heard_s_;  ///< the others
  bool changed_ = true;
  double dropped_heard_s_;
};

}  // namespace wns::fusion
