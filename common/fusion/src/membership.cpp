#include "wns/fusion/membership.hpp"

#include <algorithm>

namespace wns::fusion {

std::uint64_t rendezvous_weight(std::string_view member, std::string_view device_id) {
  std::uint64_t h = 14695981039346656037ULL;  // FNV-1a offset basis
  const auto mix_in = [&h](std::string_view text) {
    for (const char c : text) {
      h ^= static_cast<unsigned char>(c);
      h *= 1099511628211ULL;  // FNV prime
    }
  };
  mix_in(member);
  h ^= 0xff;  // a separator no name byte sequence can imitate at this place
  h *= 1099511628211ULL;
  mix_in(device_id);
  // splitmix64 finalizer: spreads the FNV bits over the whole word.
  h ^= h >> 30;
  h *= 0xbf58476d1ce4e5b9ULL;
  h ^= h >> 27;
  h *= 0x94d049bb133111ebULL;
  h ^= h >> 31;
  return h;
}

Membership::Membership(std::string self, double timeout_s)
    : self_(std::move(self)), timeout_s_(timeout_s), dropped_heard_s_(-std::numeric_limits<double>::infinity()) {}

void Membership::clear_dropped() { dropped_heard_s_ = -std::numeric_limits<double>::infinity(); }

void Membership::heard(const std::string& member, double now_s) {
  if (member == self_) return;
  const auto [it, inserted] = last_heard_s_.insert_or_assign(member, now_s);
  (void)it;
  if (inserted) changed_ = true;
}

void Membership::left(const std::string& member) {
  if (last_heard_s_.erase(member) > 0) changed_ = true;
}

bool Membership::update(double now_s) {
  for (auto it = last_heard_s_.begin(); it != last_heard_s_.end();) {
    if (now_s - it->second > timeout_s_) {
      dropped_heard_s_ = std::max(dropped_heard_s_, it->second);
      it = last_heard_s_.erase(it);
      changed_ = true;
    } else {
      ++it;
    }
  }
  const bool was = changed_;
  changed_ = false;
  return was;
}

std::vector<std::string> Membership::alive() const {
  std::vector<std::string> out;
  bool self_placed = false;
  for (const auto& [name, t] : last_heard_s_) {
    if (!self_placed && self_ < name) {
      out.push_back(self_);
      self_placed = true;
    }
    out.push_back(name);
  }
  if (!self_placed) out.push_back(self_);
  return out;
}

const std::string& Membership::owner(std::string_view device_id) const {
  const std::string* best = &self_;
  std::uint64_t best_weight = rendezvous_weight(self_, device_id);
  for (const auto& [name, t] : last_heard_s_) {
    const std::uint64_t w = rendezvous_weight(name, device_id);
    // Ties (never seen in practice) go to the smaller name, the same on every instance.
    if (w > best_weight || (w == best_weight && name < *best)) {
      best = &name;
      best_weight = w;
    }
  }
  return *best;
}

}  // namespace wns::fusion
