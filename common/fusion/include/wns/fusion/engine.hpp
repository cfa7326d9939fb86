// The fusion service's core, free of DDS: one tightly coupled filter per
// wearer, inputs ordered in a bounded reorder window, a pose per step, a
// status per wearer on request, dead reckoning through GNSS gaps.
#pragma once

#include "wns/fusion/walk_start.hpp"
#include "wns/nav/filter.hpp"
#include "wns/nav/types.hpp"

#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace wns::fusion {

enum class Mode { kInitializing, kTightlyCoupled, kDeadReckoning };
const char* mode_name(Mode m);

struct StartPoint {
  nav::Geodetic position;
  double heading_rad = 0.0;
};

/// How a wearer begins when no start point is configured.
enum class StartMethod {
  /// At its first single-point fix (4 or more satellites), with the heading
  /// unknown_start_heading_rad.
  kFirstFix,
  /// From the walk (walk_start.hpp), as wns-fuse starts: the wearer holds its
  /// inputs until its fixes and steps give the start point and heading (a
  /// course window after the first step), then runs them from its first fix
  /// on: epochs from that fix, steps after it. Held inputs get their poses
  /// then. A walk that gives no start (it did not move far enough) drops the
  /// inputs up to its first step and tries again from the next.
  kWalk,
};

struct EngineOptions {
  nav::FilterOptions filter;
  /// The start point and heading every wearer starts from; without one a
  /// wearer starts as unknown_start says.
  std::optional<StartPoint> start;
  StartMethod unknown_start = StartMethod::kFirstFix;
  double unknown_start_heading_rad = 0.0;  ///< kFirstFix
  WalkStartOptions walk_start;             ///< kWalk
  /// Inputs are held until this much newer data has arrived, or (when it is
  /// > 0) until both of the wearer's streams, steps and epochs, have passed
  /// them: each stream comes in its own time order, so nothing older can
  /// come and the filter gets every input in time order across the two
  /// however they interleave on the way, as long as neither lags the other
  /// by more than the window.
  double reorder_window_s = 0.0;
  std::size_t reorder_capacity = 512;   ///< per wearer; beyond it the oldest input is released
  double dead_reckoning_after_s = 3.0;  ///< without an applied epoch for this long: dead reckoning mode
  std::size_t max_wearers = 100000;
  /// Inputs held per wearer another instance owns, since its last checkpoint;
  /// beyond it the oldest is dropped (and counted).
  std::size_t standby_capacity = 256;
  /// Keep checkpoints (for fusion instances that share wearers), after every
  /// checkpoint_every_steps-th step: fewer checkpoints to send, but a
  /// takeover runs (and publishes) again the steps after the last one.
  bool checkpoints = false;
  std::uint64_t checkpoint_every_steps = 1;
};
std::vector<std::string> validate(const EngineOptions& o);

/// What the fusion publishes after a step.
struct Pose {
  std::string device_id;
  std::uint64_t step_index = 0;
  nav::NavSolution solution;
  int satellites_used = 0;
  int satellites_rejected = 0;
  Mode mode = Mode::kInitializing;
};

struct Status {
  std::string device_id;
  double t_s = 0.0;
  Mode mode = Mode::kInitializing;
  std::uint64_t steps = 0;
  std::uint64_t epochs = 0;
  std::uint64_t measurements_used = 0;
  std::uint64_t measurements_rejected = 0;
  double nis_mean_per_dof = 0.0;        ///< since the last status
  std::optional<double> last_gnss_t_s;  ///< of the last applied epoch; none before the first
  double gnss_gap_s = 0.0;
  std::uint64_t steps_rejected = 0;
  std::uint64_t epochs_rejected = 0;
  std::uint64_t updates = 0;   ///< epochs that changed the state (a measurement used)
  std::uint64_t warnings = 0;  ///< the filter's warnings on epochs
  std::string last_warning;
};

/// One step or GNSS epoch of a wearer, as queued.
using Input = std::variant<nav::StepEvent, nav::GnssEpoch>;
/// The input's time (the step's or the epoch's t_s), s.
double time_s(const Input& in);

/// A wearer's two input streams.
enum class Stream { kSteps, kEpochs };
Stream stream_of(const Input& in);

/// A wearer's whole state right after a step: what another fusion instance
/// needs to go on with the wearer exactly where this one stopped, given the
/// inputs that came after the step (those with a later time).
struct Checkpoint {
  std::string device_id;
  std::uint64_t step_index = 0;
  nav::FilterSnapshot filter;
  /// The wearer's running counts (steps, epochs, measurements used and
  /// rejected, steps and epochs rejected); its other fields are not carried.
  Status counters;
  std::optional<double> last_applied_epoch_t_s;  ///< none before the first
  double latest_t_s = 0.0;
  int last_used = 0;
  int last_rejected = 0;
  /// The time up to which inputs are in it: the step's.
  double t_s() const { return filter.nominal.t_s; }
};
/// One message per inconsistency; empty when a wearer can go on from it.
std::vector<std::string> validate(const Checkpoint& c);

/// Called after the filter took an epoch (applied or held for the next
/// step), with its report and the filter then: for a track per epoch (wns-fuse).
using EpochObserver =
    std::function<void(const nav::GnssEpoch& epoch, const nav::UpdateReport& report, const nav::WnsGpsFilter& filter)>;

/// One wearer.
class Wearer {
 public:
  /// The options are shared by every wearer of an engine.
  Wearer(std::string device_id, std::shared_ptr<const EngineOptions> options);
  /// A wearer of its own (a copy of the options).
  Wearer(std::string device_id, const EngineOptions& options);
  /// Goes on from another instance's checkpoint (validated).
  Wearer(const Checkpoint& checkpoint, std::shared_ptr<const EngineOptions> options);

  /// Queues an input; returns the poses of the steps it released.
  std::vector<Pose> add_step(const nav::StepEvent& step);
  std::vector<Pose> add_epoch(const nav::GnssEpoch& epoch);
  /// add_step or add_epoch, as the input is.
  std::vector<Pose> add(const Input& in);
  /// Releases every queued input (end of stream).
  std::vector<Pose> flush();
  Status status();
  /// Counts an input of the stream that did not even convert (malformed), with why.
  void reject(Stream stream, const std::string& why);
  /// A warning that one of the wearer's streams is missing (a missed
  /// deadline): its status says so, before any other warning, until that
  /// stream's next input.
  void warn_missing(Stream stream, const std::string& why);

  bool initialized() const { return filter_ != nullptr; }
  const nav::WnsGpsFilter* filter() const { return filter_.get(); }
  void set_epoch_observer(EpochObserver observer) { observer_ = std::move(observer); }
  /// The filter, now or once it starts, leaves a smoother record per step in store
  /// (wns/nav/smoother.hpp; nullptr: none). The store must outlive the wearer's filter.
  void record_for_smoothing(nav::SmootherStore* store);
  /// The start estimated from the walk (StartMethod::kWalk), once there is one.
  const std::optional<WalkStart>& walk_start() const { return walk_start_; }

  /// The checkpoint after the latest step (none before the first), and whether
  /// it is newer than the last one taken.
  const std::optional<Checkpoint>& checkpoint() const { return checkpoint_; }
  bool take_new_checkpoint();
  /// The inputs that came after the checkpoint: processed since, or still queued.
  std::vector<Input> inputs_after_checkpoint() const;

 private:
  void queue(Input input);
  /// Which queued inputs go to the filter: those the reorder window lets go, or all.
  enum class Release { kReady, kAll };
  std::vector<Pose> release(Release which);
  /// Both streams have passed the input: nothing older can come from either.
  bool passed_by_both(const Input& input) const;
  void process(const Input& input, std::vector<Pose>& out);
  void try_initialize(const nav::GnssEpoch& epoch);
  bool waits_for_walk_start() const;
  /// StartMethod::kWalk: holds the input, and starts the filter once the walk gives the start.
  void hold_for_start(const Input& input, std::vector<Pose>& out);
  void start_from_walk(std::vector<Pose>& out);
  /// Drops the held inputs (with their fixes and steps) up to and including t_s.
  void drop_held_through(double t_s);
  void account(const nav::UpdateReport& r);
  void make_checkpoint(std::uint64_t step_index);
  Mode mode() const;

  std::string device_id_;
  std::shared_ptr<const EngineOptions> options_;
  std::unique_ptr<nav::WnsGpsFilter> filter_;
  nav::SmootherStore* smoother_store_ = nullptr;
  std::deque<Input> queue_;  ///< sorted by time
  // Times of the newest inputs, s; none before the first.
  std::optional<double> newest_t_s_;
  std::optional<double> released_step_t_s_;  ///< newest step released to the filter
  std::optional<double> last_step_t_s_;      ///< newest step the filter took
  std::optional<double> last_applied_epoch_t_s_;
  double latest_t_s_ = 0.0;
  int last_used_ = 0;
  int last_rejected_ = 0;
  Status counters_;
  double nis_sum_ = 0.0;
  double nis_dof_ = 0.0;
  std::optional<Checkpoint> checkpoint_;
  bool checkpoint_new_ = false;
  std::vector<Input> since_checkpoint_;  ///< inputs processed after the checkpoint's step
  std::string missing_steps_;            ///< why steps are missing, until the next one
  std::string missing_epochs_;           ///< why epochs are missing, until the next one
  std::optional<double> newest_step_t_s_;
  std::optional<double> newest_epoch_t_s_;
  EpochObserver observer_;
  /// StartMethod::kWalk, before the start: the inputs in time order, the fixes of the epochs and the steps.
  struct StartHold {
    std::deque<Input> inputs;
    std::vector<Fix> fixes;
    std::vector<nav::StepEvent> steps;
  };
  StartHold start_hold_;
  std::optional<WalkStart> walk_start_;
};

/// Which wearers this instance runs (the others it keeps on standby).
using Ownership = std::function<bool(const std::string& device_id)>;

/// What a change of ownership did.
struct Reassignment {
  std::vector<Pose> poses;            ///< of the steps the taken-over wearers had after their checkpoints
  std::vector<std::string> taken;     ///< wearers this instance now runs
  std::vector<std::string> released;  ///< wearers it handed to others
};

/// Every wearer, created on first contact. Of the wearers other fusion
/// instances own (see Ownership), only the latest checkpoint and the inputs
/// after it are kept, so that the wearer can be taken over without a loss.
class Engine {
 public:
  explicit Engine(EngineOptions options);
  /// Who owns which wearer; by default this engine owns every one. A known
  /// wearer changes hands only here; a new one goes by `owns` when first seen.
  Reassignment reassign(Ownership owns);
  /// Another instance's checkpoint; ignored (false) for a wearer this engine
  /// runs or when older than the one held. Either way its step counts as
  /// posed (see repeats_suppressed).
  bool add_checkpoint(const Checkpoint& checkpoint);
  /// With checkpoints on (instances sharing wearers), each (device, step) is
  /// posed once: a pose whose step is no newer, by index and by time, than
  /// the newest step already posed here or in a checkpoint heard from
  /// another instance is not returned, only counted here. (A gateway that
  /// restarts its step numbering goes on: its steps are newer in time.)
  std::uint64_t repeats_suppressed() const { return repeats_suppressed_; }
  /// The checkpoints of the wearers it runs made since the last call.
  std::vector<Checkpoint> take_checkpoints();
  std::size_t standby_wearers() const { return standby_.size(); }
  /// Inputs of standby wearers dropped beyond standby_capacity.
  std::uint64_t standby_dropped() const { return standby_dropped_; }
  /// Inputs of a wearer taken over from a checkpoint that were already in it
  /// (no newer than its step): skipped, as the history a new subscription
  /// gets from the writers begins before the checkpoint.
  std::uint64_t inputs_in_checkpoint() const { return inputs_in_checkpoint_; }
  std::vector<Pose> add_step(const std::string& device_id, const nav::StepEvent& step);
  std::vector<Pose> add_epoch(const std::string& device_id, const nav::GnssEpoch& epoch);
  /// add_step or add_epoch, as the input is.
  std::vector<Pose> add(const std::string& device_id, const Input& in);
  std::vector<Pose> flush();
  std::vector<Status> status();
  /// The status of every slices-th wearer from slice on, so a large fleet's
  /// statuses can go out spread over the period rather than in one burst.
  std::vector<Status> status(std::size_t slice, std::size_t slices);
  void reject(const std::string& device_id, Stream stream, const std::string& why);
  /// Wearer::warn_missing of a known wearer; false when the wearer is unknown.
  bool warn_missing(const std::string& device_id, Stream stream, const std::string& why);
  std::size_t wearers() const { return wearers_.size(); }
  const Wearer* find(const std::string& device_id) const;
  /// Every wearer made from now on records for smoothing into the store `stores` gives it
  /// (nullptr: none; Wearer::record_for_smoothing). The stores must outlive the engine's filters.
  using SmootherStores = std::function<nav::SmootherStore*(const std::string& device_id)>;
  void record_for_smoothing(SmootherStores stores) { smoother_stores_ = std::move(stores); }
  /// Inputs refused because max_wearers was reached.
  std::uint64_t refused() const { return refused_; }

 private:
  struct Standby {
    std::optional<Checkpoint> checkpoint;
    std::deque<Input> inputs;  ///< after the checkpoint, in arrival order
  };
  /// The wearer if this engine runs it (taking it over from standby when it
  /// just became the owner); nullptr when another owns it or max_wearers is reached.
  Wearer* wearer(const std::string& device_id);
  /// A wearer on standby, or new and owned by another: its inputs are held.
  /// (Ownership takes effect for known wearers only at reassign().)
  bool held_elsewhere(const std::string& device_id) const;
  void hold(const std::string& device_id, Input input);
  std::vector<Pose> take_over(const std::string& device_id, Standby standby);
  /// True (and counted) when the input of a wearer taken over is already in its checkpoint.
  bool in_checkpoint(const std::string& device_id, const Input& input);
  /// The poses whose steps were not posed yet (repeats_suppressed), noting them.
  std::vector<Pose> once(std::vector<Pose> poses);
  /// Notes a step as posed, here or elsewhere, when it is the wearer's newest.
  void note_posed(const std::string& device_id, std::uint64_t step_index, double t_s);
  std::shared_ptr<const EngineOptions> options_;
  Ownership owns_;
  std::map<std::string, std::unique_ptr<Wearer>> wearers_;
  /// Finds or creates a wearer's standby entry; nullptr when max_wearers is reached.
  Standby* standby(const std::string& device_id);
  /// Notes the wearer when its last input left a new checkpoint.
  void note_checkpoint(const std::string& device_id, Wearer& w);
  std::map<std::string, Standby> standby_;
  std::vector<std::string> new_checkpoints_;  ///< wearers with a checkpoint not yet taken
  std::uint64_t refused_ = 0;
  std::uint64_t standby_dropped_ = 0;
  /// Of each wearer taken over from a checkpoint: the checkpoint's time, per
  /// stream until that stream's first input after it.
  struct Resumed {
    double t_s = 0.0;
    bool steps_past = false;
    bool epochs_past = false;
  };
  std::map<std::string, Resumed> resumed_;
  std::uint64_t inputs_in_checkpoint_ = 0;
  /// The newest step of each wearer posed here or by another instance (checkpoints on).
  struct Posed {
    std::uint64_t step_index = 0;
    double t_s = 0.0;
  };
  std::map<std::string, Posed> posed_;
  std::uint64_t repeats_suppressed_ = 0;
  SmootherStores smoother_stores_;
};

}  // namespace wns::fusion
