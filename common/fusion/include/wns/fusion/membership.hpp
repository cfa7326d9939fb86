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

class Membership {
 public:
  /// timeout_s: a member not heard for longer is taken to be gone.
  Membership(std::string self, double timeout_s);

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

 private:
  std::string self_;
  double timeout_s_;
  std::map<std::string, double> last_heard_s_;  ///< the others
  bool changed_ = true;
  double dropped_heard_s_;
};

}  // namespace wns::fusion
