#include "wns/fusion/membership.hpp"

#include <algorithm>

namespace wns::fusion {

namespace {

constexpr std::uint64_t kFnvOffsetBasis = 14695981039346656037ULL;
constexpr std::uint64_t kFnvPrime = 1099511628211ULL;

void fnv1a_mix_in(std::uint64_t& h, std::string_view text) {
  for (const char c : text) {
    h ^= static_cast<unsigned char>(c);
    h *= kFnvPrime;
  }
}

// splitmix64 finalizer: spreads the FNV bits over the whole word.
std::uint64_t splitmix64_finish(std::uint64_t h) {
  h ^= h >> 30;
  h *= 0xbf58476d1ce4e5b9ULL;
  h ^= h >> 27;
  h *= 0x94d049bb133111ebULL;
  h ^= h >> 31;
  return h;
}

}  // namespace

std::uint64_t rendezvous_weight(std::string_view member, std::string_view device_id) {
  std::uint64_t h = kFnvOffsetBasis;
  fnv1a_mix_in(h, member);
  h ^= 0xff;  // a separator no name byte sequence can imitate at this place
  h *= kFnvPrime;
  fnv1a_mix_in(h, device_id);
  return splitmix64_finish(h);
}

std::uint32_t shard_of(std::string_view device_id, std::uint32_t shards) {
  std::uint64_t h = kFnvOffsetBasis;
  fnv1a_mix_in(h, device_id);
  return shards == 0 ? 0 : static_cast<std::uint32_t>(splitmix64_finish(h) % shards);
}

std::string shard_name(std::uint32_t shard) { return "shard-" + std::to_string(shard); }

Membership::Membership(std::string self, double timeout_s, std::uint32_t shards)
    : self_(std::move(self)),
      timeout_s_(timeout_s),
      shards_(shards),
      dropped_heard_s_(-std::numeric_limits<double>::infinity()) {}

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
  if (shards_ == 0) return owner_of_key(device_id);
  return shard_owner(shard_of(device_id, shards_));
}

const std::string& Membership::shard_owner(std::uint32_t shard) const { return owner_of_key(shard_name(shard)); }

std::vector<std::uint32_t> Membership::owned_shards() const {
  std::vector<std::uint32_t> out;
  for (std::uint32_t k = 0; k < shards_; ++k) {
    if (shard_owner(k) == self_) out.push_back(k);
  }
  return out;
}

const std::string& Membership::owner_of_key(std::string_view key) const {
  const std::string* best = &self_;
  std::uint64_t best_weight = rendezvous_weight(self_, key);
  for (const auto& [name, t] : last_heard_s_) {
    const std::uint64_t w = rendezvous_weight(name, key);
    // Ties (never seen in practice) go to the smaller name, the same on every instance.
    if (w > best_weight || (w == best_weight && name < *best)) {
      best = &name;
      best_weight = w;
    }
  }
  return *best;
}

}  // namespace wns::fusion
