// Fusion instances sharing wearers: a standby engine that holds another's
// checkpoints and the inputs after them takes a wearer over and goes on
// exactly as the owner would have; rendezvous ownership is balanced and
// moves only the wearers of a member that goes.
#include "wns/fusion/engine.hpp"
#include "wns/fusion/membership.hpp"
#include "wns/sim/runner.hpp"
#include "wns/sim/wearers.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>

using namespace wns;

namespace {

constexpr const char* kId = "w-000";

struct Walk {
  fusion::EngineOptions options;
  sim::RunData data;
};

// Paper (b) with the multipath states on, so that the checkpoint carries them too.
Walk paper_b(double window_s) {
  Walk w;
  const sim::Scenario sc = sim::load_scenario(std::string(WNS_SCENARIO_DIR) + "/paper_b.json");
  for (const sim::FilterSetup& f : sim::default_filters(sc)) {
    if (f.name == "tightly_coupled_multipath") w.options.filter = f.options;
  }
  fusion::StartPoint start;
  start.position = nav::Geodetic{sc.lat_deg * nav::kDegToRad, sc.lon_deg * nav::kDegToRad, sc.height_m};
  start.heading_rad = (sc.legs[0].heading_deg + sc.errors.initial_heading_error_deg) * nav::kDegToRad;
  w.options.start = start;
  w.options.reorder_window_s = window_s;
  w.options.checkpoints = true;
  w.data = sim::simulated_wearers(sc, 1, 0, sc.seed, "w")[0].data;
  return w;
}

// The inputs in the order a subscriber gets them: epochs and steps by time.
std::vector<fusion::Input> inputs(const sim::RunData& d) {
  std::vector<fusion::Input> out;
  std::size_t j = 0;
  for (const nav::StepEvent& s : d.steps) {
    for (; j < d.epochs.size() && d.epochs[j].t_s <= s.t_s; ++j) out.push_back(d.epochs[j]);
    out.push_back(s);
  }
  return out;
}

std::vector<fusion::Pose> feed(fusion::Engine& e, const fusion::Input& in) { return e.add(kId, in); }

using PoseMap = std::map<std::uint64_t, fusion::Pose>;

void collect(PoseMap& into, const std::vector<fusion::Pose>& poses) {
  for (const fusion::Pose& p : poses) into[p.step_index] = p;
}

// Largest difference of position, heading and covariance between two poses of a step.
double difference(const fusion::Pose& a, const fusion::Pose& b) {
  return std::max({(a.solution.d_ne_m - b.solution.d_ne_m).cwiseAbs().maxCoeff(),
                   std::abs(a.solution.heading_rad - b.solution.heading_rad),
                   (a.solution.covariance - b.solution.covariance).cwiseAbs().maxCoeff(),
                   std::abs(a.solution.clock_bias_m - b.solution.clock_bias_m)});
}

PoseMap reference(const Walk& w) {
  fusion::Engine r(w.options);
  PoseMap out;
  for (const fusion::Input& in : inputs(w.data)) collect(out, feed(r, in));
  collect(out, r.flush());
  return out;
}

// The owner runs the wearer until it dies after input `die_after`; the standby
// gets every input and the owner's checkpoints except the last `lost` ones,
// takes over and runs to the end. Returns every pose either published.
PoseMap handover(const Walk& w, std::size_t die_after, std::size_t lost, PoseMap* from_owner) {
  fusion::Engine owner(w.options);
  fusion::Engine standby(w.options);
  owner.reassign([](const std::string&) { return true; });
  standby.reassign([](const std::string&) { return false; });
  std::vector<std::vector<fusion::Checkpoint>> sent;
  PoseMap all;
  const std::vector<fusion::Input> in = inputs(w.data);
  for (std::size_t i = 0; i < in.size(); ++i) {
    if (i <= die_after) {
      collect(*from_owner, feed(owner, in[i]));
      sent.push_back(owner.take_checkpoints());
    }
    if (i > die_after) {
      collect(all, feed(standby, in[i]));
      continue;
    }
    EXPECT_TRUE(feed(standby, in[i]).empty());
    if (i == die_after) {
      for (std::size_t k = 0; k + lost < sent.size(); ++k) {
        for (const fusion::Checkpoint& c : sent[k]) EXPECT_TRUE(standby.add_checkpoint(c));
      }
      // The owner is gone: the standby owns the wearer now.
      const fusion::Reassignment r = standby.reassign([](const std::string&) { return true; });
      EXPECT_EQ(r.taken, std::vector<std::string>{kId});
      collect(all, r.poses);
    }
  }
  collect(all, standby.flush());
  for (const auto& [k, p] : *from_owner) all.emplace(k, p);
  return all;
}

}  // namespace

TEST(FusionHandover, TheStandbyGoesOnExactlyAsTheOwnerWould) {
  for (const double window_s : {0.0, 1.5}) {
    const Walk w = paper_b(window_s);
    const PoseMap ref = reference(w);
    ASSERT_EQ(ref.size(), 500u);
    PoseMap owner;
    // Die mid-walk, right after an input that is an epoch between steps.
    const std::vector<fusion::Input> in = inputs(w.data);
    std::size_t die_after = in.size() / 2;
    while (fusion::stream_of(in[die_after]) == fusion::Stream::kSteps) ++die_after;
    const PoseMap all = handover(w, die_after, 0, &owner);
    ASSERT_EQ(all.size(), 500u) << "window " << window_s;
    EXPECT_GT(owner.size(), 200u);
    EXPECT_LT(owner.size(), 300u);
    double worst = 0.0;
    for (const auto& [k, p] : all) worst = std::max(worst, difference(p, ref.at(k)));
    EXPECT_LE(worst, 1e-9) << "window " << window_s;
  }
}

TEST(FusionHandover, LostCheckpointsAreMadeUpFromTheHeldInputs) {
  const Walk w = paper_b(0.0);
  const PoseMap ref = reference(w);
  PoseMap owner;
  // The last 3 checkpoints never reach the standby: it runs those steps again
  // from the inputs it held, and gets the same poses the owner published.
  const PoseMap all = handover(w, inputs(w.data).size() / 3, 3, &owner);
  ASSERT_EQ(all.size(), 500u);
  double worst = 0.0;
  for (const auto& [k, p] : all) worst = std::max(worst, difference(p, ref.at(k)));
  EXPECT_LE(worst, 1e-9);
}

TEST(FusionHandover, SparseCheckpointsAreMadeUpFromTheHeldSteps) {
  Walk w = paper_b(0.0);
  w.options.checkpoint_every_steps = 10;
  const PoseMap ref = reference(w);
  PoseMap owner;
  // Up to 9 steps after the last checkpoint: the standby runs them again from the inputs it held.
  const PoseMap all = handover(w, inputs(w.data).size() / 2 + 7, 0, &owner);
  ASSERT_EQ(all.size(), 500u);
  double worst = 0.0;
  for (const auto& [k, p] : all) worst = std::max(worst, difference(p, ref.at(k)));
  EXPECT_LE(worst, 1e-9);
}

TEST(FusionHandover, AReleasedWearerIsHandedOverWhole) {
  const Walk w = paper_b(0.0);
  const PoseMap ref = reference(w);
  fusion::Engine a(w.options);
  fusion::Engine b(w.options);
  bool a_owns = true;
  a.reassign([&a_owns](const std::string&) { return a_owns; });
  b.reassign([&a_owns](const std::string&) { return !a_owns; });
  PoseMap all;
  const std::vector<fusion::Input> in = inputs(w.data);
  for (std::size_t i = 0; i < in.size(); ++i) {
    collect(all, feed(a, in[i]));
    collect(all, feed(b, in[i]));
    for (const fusion::Checkpoint& c : a.take_checkpoints()) b.add_checkpoint(c);
    for (const fusion::Checkpoint& c : b.take_checkpoints()) a.add_checkpoint(c);
    if (i == in.size() / 2) {
      a_owns = false;  // a new member took the wearer over
      const fusion::Reassignment ra = a.reassign([&a_owns](const std::string&) { return a_owns; });
      EXPECT_EQ(ra.released, std::vector<std::string>{kId});
      EXPECT_EQ(a.wearers(), 0u);
      EXPECT_EQ(a.standby_wearers(), 1u);
      const fusion::Reassignment rb = b.reassign([&a_owns](const std::string&) { return !a_owns; });
      EXPECT_EQ(rb.taken, std::vector<std::string>{kId});
      collect(all, rb.poses);
    }
  }
  collect(all, b.flush());
  ASSERT_EQ(all.size(), 500u);
  double worst = 0.0;
  for (const auto& [k, p] : all) worst = std::max(worst, difference(p, ref.at(k)));
  EXPECT_LE(worst, 1e-9);
  EXPECT_EQ(b.status().front().steps, 500u);  // the counters travel with the checkpoint
}

namespace {

// A partition: `a` owns the wearer; from input `cut` on it is cut off (no
// input, and `b`, which stops hearing it, takes the wearer over from a's
// checkpoints and runs it, its checkpoints not reaching a) until input
// `heal`, when a gets b's checkpoints and the inputs it missed. With
// standby_first, a does what wns-fusion does when input comes back after a
// pause while an instance is silent: its wearers wait on standby, and go back
// to it from the newest checkpoint once b hands them back; else a goes on
// with its own state. Returns every pose either published, in order.
std::vector<fusion::Pose> partition(const Walk& w, std::size_t cut, std::size_t heal, bool standby_first,
                                    std::uint64_t* suppressed) {
  fusion::Engine a(w.options);
  fusion::Engine b(w.options);
  a.reassign([](const std::string&) { return true; });
  b.reassign([](const std::string&) { return false; });
  std::vector<fusion::Pose> all;
  const auto keep = [&all](const std::vector<fusion::Pose>& p) { all.insert(all.end(), p.begin(), p.end()); };
  const std::vector<fusion::Input> in = inputs(w.data);
  std::vector<fusion::Checkpoint> from_b;
  for (std::size_t i = 0; i < in.size(); ++i) {
    if (i == cut) keep(b.reassign([](const std::string&) { return true; }).poses);
    if (i == heal) {
      if (standby_first) a.reassign([](const std::string&) { return false; });
      for (const fusion::Checkpoint& c : from_b) a.add_checkpoint(c);
      for (std::size_t k = cut; k < heal; ++k) keep(feed(a, in[k]));  // the held-back inputs
      // b hears a again and hands the wearer back.
      b.reassign([](const std::string&) { return false; });
      if (standby_first) keep(a.reassign([](const std::string&) { return true; }).poses);
    }
    if (i < cut || i >= heal) keep(feed(a, in[i]));
    keep(feed(b, in[i]));
    for (const fusion::Checkpoint& c : a.take_checkpoints()) {
      if (i < cut || i >= heal) b.add_checkpoint(c);
    }
    for (fusion::Checkpoint& c : b.take_checkpoints()) from_b.push_back(std::move(c));
  }
  keep(a.flush());
  *suppressed = a.repeats_suppressed();
  return all;
}

}  // namespace

TEST(FusionHandover, AfterAPartitionEveryStepIsPosedOnceAndAsASingleEngineWould) {
  const Walk w = paper_b(0.0);
  const PoseMap ref = reference(w);
  const std::size_t n = inputs(w.data).size();
  for (const bool standby_first : {false, true}) {
    std::uint64_t suppressed = 0;
    const std::vector<fusion::Pose> all = partition(w, n / 3, n / 3 + 90, standby_first, &suppressed);
    std::map<std::uint64_t, int> times;
    double worst = 0.0;
    for (const fusion::Pose& p : all) {
      ++times[p.step_index];
      worst = std::max(worst, difference(p, ref.at(p.step_index)));
    }
    ASSERT_EQ(times.size(), 500u) << "standby first " << standby_first;
    for (const auto& [step, count] : times) EXPECT_EQ(count, 1) << "step " << step << " posed " << count << " times";
    EXPECT_LE(worst, 1e-9) << "standby first " << standby_first;
    // Going on with its own state, a ran the missed steps again and held their poses back; from
    // standby it went on from b's newest checkpoint and had nothing to hold back.
    if (standby_first) {
      EXPECT_EQ(suppressed, 0u);
    } else {
      EXPECT_GT(suppressed, 20u);
    }
  }
}

TEST(FusionHandover, AStepNumberingThatStartsAgainIsNotTakenForRepeats) {
  const Walk w = paper_b(0.0);
  fusion::Engine e(w.options);
  std::vector<fusion::Input> in = inputs(w.data);
  std::size_t posed = 0;
  for (std::size_t i = 0; i < in.size(); ++i) {
    // Halfway the sensor gateway restarts and numbers its steps from 0 again.
    if (auto* s = std::get_if<nav::StepEvent>(&in[i]); s && i > in.size() / 2) s->index -= 250;
    posed += feed(e, in[i]).size();
  }
  posed += e.flush().size();
  EXPECT_EQ(posed, 500u);
  EXPECT_EQ(e.repeats_suppressed(), 0u);
}

TEST(FusionHandover, AStandbyHoldsAtMostItsCapacity) {
  Walk w = paper_b(0.0);
  w.options.standby_capacity = 10;
  fusion::Engine e(w.options);
  e.reassign([](const std::string&) { return false; });
  const std::vector<fusion::Input> in = inputs(w.data);
  for (std::size_t i = 0; i < 40; ++i) feed(e, in[i]);
  EXPECT_EQ(e.standby_dropped(), 30u);
  EXPECT_EQ(e.wearers(), 0u);
  // Taken over without a checkpoint it starts afresh from what it held.
  const fusion::Reassignment r = e.reassign([](const std::string&) { return true; });
  EXPECT_EQ(r.taken.size(), 1u);
  EXPECT_EQ(e.wearers(), 1u);
}

TEST(FusionHandover, ABadCheckpointIsNamed) {
  const Walk w = paper_b(0.0);
  fusion::Engine e(w.options);
  const std::vector<fusion::Input> in = inputs(w.data);
  std::vector<fusion::Checkpoint> cps;
  for (std::size_t i = 0; i < 50; ++i) {
    feed(e, in[i]);
    for (fusion::Checkpoint& c : e.take_checkpoints()) cps.push_back(c);
  }
  ASSERT_FALSE(cps.empty());
  fusion::Checkpoint c = cps.back();
  EXPECT_TRUE(fusion::validate(c).empty());
  ASSERT_FALSE(c.filter.multipath_keys.empty());
  fusion::Checkpoint bad = c;
  bad.filter.covariance(0, 1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(fusion::validate(bad).empty());
  bad = c;
  bad.filter.multipath_keys.push_back(7);
  EXPECT_FALSE(fusion::validate(bad).empty());
  bad = c;
  bad.device_id.clear();
  EXPECT_FALSE(fusion::validate(bad).empty());
  // A checkpoint older than the one held is refused.
  fusion::Engine s(w.options);
  s.reassign([](const std::string&) { return false; });
  EXPECT_TRUE(s.add_checkpoint(c));
  EXPECT_FALSE(s.add_checkpoint(cps.front()));
}

TEST(FusionMembership, RendezvousOwnershipIsBalancedAgreedAndMovesOnlyTheGoneMembersWearers) {
  const std::vector<std::string> names = {"fusion-a", "fusion-b", "fusion-c"};
  std::vector<fusion::Membership> views;
  for (const std::string& self : names) {
    views.emplace_back(self, 1.0);
    for (const std::string& other : names) views.back().heard(other, 0.0);
    EXPECT_TRUE(views.back().update(0.5));
    EXPECT_EQ(views.back().alive(), names);
  }
  std::map<std::string, int> count;
  std::map<std::string, std::string> before;
  for (int i = 0; i < 3000; ++i) {
    const std::string d = "wearer-" + std::to_string(i);
    const std::string& o = views[0].owner(d);
    EXPECT_EQ(views[1].owner(d), o);
    EXPECT_EQ(views[2].owner(d), o);
    EXPECT_EQ(views[0].owns(d) + views[1].owns(d) + views[2].owns(d), 1);
    ++count[o];
    before[d] = o;
  }
  for (const std::string& n : names) {
    EXPECT_GT(count[n], 900) << n;
    EXPECT_LT(count[n], 1100) << n;
  }
  // fusion-b goes silent: after the timeout only its wearers move.
  fusion::Membership& a = views[0];
  a.heard("fusion-c", 1.0);
  EXPECT_FALSE(a.update(0.9));
  EXPECT_EQ(a.dropped_heard_s(), -std::numeric_limits<double>::infinity());
  EXPECT_TRUE(a.update(1.2));
  EXPECT_EQ(a.dropped_heard_s(), 0.0);  // fusion-b, last heard at 0
  a.clear_dropped();
  EXPECT_EQ(a.dropped_heard_s(), -std::numeric_limits<double>::infinity());
  EXPECT_EQ(a.alive(), (std::vector<std::string>{"fusion-a", "fusion-c"}));
  int moved = 0;
  for (const auto& [d, o] : before) {
    if (o == "fusion-b") {
      EXPECT_NE(a.owner(d), "fusion-b");
      ++moved;
    } else {
      EXPECT_EQ(a.owner(d), o);
    }
  }
  EXPECT_EQ(moved, count["fusion-b"]);
  a.left("fusion-c");
  EXPECT_TRUE(a.update(1.7));
  EXPECT_EQ(a.dropped_heard_s(), -std::numeric_limits<double>::infinity());  // it said it leaves
  EXPECT_EQ(a.alive(), std::vector<std::string>{"fusion-a"});
  EXPECT_TRUE(a.owns("anyone"));
}

// With shards the wearers go by shard: every wearer of a shard has the shard's
// owner, the shards of two members cover the shard range once, the wearers
// spread over the shards, and when a member goes only its shards move.
TEST(FusionMembership, WithShardsAWearerGoesWithItsShardAndOnlyTheGoneMembersShardsMove) {
  constexpr std::uint32_t kShards = 32;
  fusion::Membership a("fusion-1", 1.0, kShards);
  fusion::Membership b("fusion-2", 1.0, kShards);
  a.heard("fusion-2", 0.0);
  b.heard("fusion-1", 0.0);
  a.update(0.1);
  b.update(0.1);
  const std::vector<std::uint32_t> sa = a.owned_shards();
  const std::vector<std::uint32_t> sb = b.owned_shards();
  EXPECT_EQ(sa.size() + sb.size(), kShards);
  std::set<std::uint32_t> all(sa.begin(), sa.end());
  all.insert(sb.begin(), sb.end());
  EXPECT_EQ(all.size(), kShards);
  EXPECT_GE(sa.size(), 8u);
  EXPECT_GE(sb.size(), 8u);
  std::map<std::uint32_t, int> per_shard;
  for (int i = 0; i < 3200; ++i) {
    const std::string d = "wearer-" + std::to_string(i);
    const std::uint32_t k = fusion::shard_of(d, kShards);
    ASSERT_LT(k, kShards);
    EXPECT_EQ(fusion::shard_of(d, kShards), k);
    ++per_shard[k];
    EXPECT_EQ(a.owner(d), a.shard_owner(k));
    EXPECT_EQ(a.owner(d), b.owner(d));
    EXPECT_NE(a.owns(d), b.owns(d));
    EXPECT_EQ(a.owns(d), std::binary_search(sa.begin(), sa.end(), k));
  }
  ASSERT_EQ(per_shard.size(), kShards);
  for (const auto& [k, n] : per_shard) {
    EXPECT_GT(n, 60) << "shard " << k;  // 100 expected
    EXPECT_LT(n, 140) << "shard " << k;
  }
  // The hash is fixed by its definition (FNV-1a, then splitmix64), the same in
  // every build: these values are worked out apart from the code.
  EXPECT_EQ(fusion::shard_of("wearer-000", kShards), 5u);
  EXPECT_EQ(fusion::shard_of("device-000", kShards), 12u);
  EXPECT_EQ(fusion::shard_of("anyone", 0), 0u);
  // fusion-2 goes: fusion-1 owns every shard, and kept its own.
  a.left("fusion-2");
  a.update(0.2);
  const std::vector<std::uint32_t> after = a.owned_shards();
  EXPECT_EQ(after.size(), kShards);
  for (const std::uint32_t k : sa) EXPECT_TRUE(std::binary_search(after.begin(), after.end(), k));
  // A third member takes shards from both, and only shards move to it.
  fusion::Membership c("fusion-3", 1.0, kShards);
  c.heard("fusion-1", 0.3);
  c.heard("fusion-2", 0.3);
  c.update(0.3);
  b.heard("fusion-3", 0.3);
  b.update(0.3);
  for (std::uint32_t k = 0; k < kShards; ++k) {
    if (b.shard_owner(k) == "fusion-2") {
      EXPECT_TRUE(std::binary_search(sb.begin(), sb.end(), k));
    }
    EXPECT_EQ(b.shard_owner(k), c.shard_owner(k));
  }
}

// With shards a standby gets no inputs, only checkpoints. When it takes the
// wearer over, its new subscription gets the writers' transient-local
// history, which begins before the checkpoint: those inputs are skipped (and
// counted, not taken for rejected), and the rest go on exactly as the owner
// would have.
TEST(FusionHandover, AStandbyWithCheckpointsOnlyGoesOnFromTheWritersHistory) {
  const Walk w = paper_b(0.0);
  const PoseMap ref = reference(w);
  ASSERT_EQ(ref.size(), 500u);
  fusion::Engine owner(w.options);
  fusion::Engine standby(w.options);
  owner.reassign([](const std::string&) { return true; });
  standby.reassign([](const std::string&) { return false; });
  const std::vector<fusion::Input> in = inputs(w.data);
  std::size_t die_after = in.size() / 2;
  while (fusion::stream_of(in[die_after]) == fusion::Stream::kSteps) ++die_after;
  PoseMap all;
  for (std::size_t i = 0; i <= die_after; ++i) {
    collect(all, feed(owner, in[i]));
    for (const fusion::Checkpoint& c : owner.take_checkpoints()) standby.add_checkpoint(c);
  }
  const fusion::Reassignment r = standby.reassign([](const std::string&) { return true; });
  EXPECT_EQ(r.taken, std::vector<std::string>{kId});
  EXPECT_TRUE(r.poses.empty());  // nothing held: the inputs come from the history
  // The writers' history: the last 64 steps and 64 epochs up to the death, each stream in its order.
  std::vector<fusion::Input> steps;
  std::vector<fusion::Input> epochs;
  for (std::size_t i = 0; i <= die_after; ++i)
    (fusion::stream_of(in[i]) == fusion::Stream::kSteps ? steps : epochs).push_back(in[i]);
  const auto last64 = [](const std::vector<fusion::Input>& v) {
    return std::vector<fusion::Input>(v.end() - static_cast<std::ptrdiff_t>(std::min<std::size_t>(64, v.size())),
                                      v.end());
  };
  std::size_t replayed = 0;
  for (const std::vector<fusion::Input>& h : {last64(epochs), last64(steps)}) {
    for (const fusion::Input& x : h) {
      collect(all, feed(standby, x));
      ++replayed;
    }
  }
  EXPECT_GT(standby.inputs_in_checkpoint(), 100u);
  EXPECT_LT(standby.inputs_in_checkpoint(), replayed);
  for (std::size_t i = die_after + 1; i < in.size(); ++i) collect(all, feed(standby, in[i]));
  collect(all, standby.flush());
  ASSERT_EQ(all.size(), 500u);
  double worst = 0.0;
  for (const auto& [k, p] : all) worst = std::max(worst, difference(p, ref.at(k)));
  EXPECT_LE(worst, 1e-9);
  const std::vector<fusion::Status> st = standby.status();
  ASSERT_EQ(st.size(), 1u);
  EXPECT_EQ(st[0].steps_rejected, 0u);
  EXPECT_EQ(st[0].epochs_rejected, 0u);
  EXPECT_EQ(standby.repeats_suppressed(), 0u);
}
