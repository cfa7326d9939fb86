#include "wns/fusion/engine.hpp"

#include "wns/nav/spp.hpp"

#include <algorithm>
#include <cmath>

namespace wns::fusion {

const char* mode_name(Mode m) {
  switch (m) {
    case Mode::kInitializing: return "initializing";
    case Mode::kTightlyCoupled: return "tightly_coupled";
    default: return "dead_reckoning";
  }
}

std::vector<std::string> validate(const EngineOptions& o) {
  std::vector<std::string> errors = nav::validate(o.filter);
  if (!(o.reorder_window_s >= 0.0 && o.reorder_window_s <= 60.0))
    errors.push_back("reorder_window_s must lie in [0, 60]");
  if (o.reorder_capacity < 2) errors.push_back("reorder_capacity must be at least 2");
  if (!(o.dead_reckoning_after_s > 0.0)) errors.push_back("dead_reckoning_after_s must be > 0");
  if (o.max_wearers < 1) errors.push_back("max_wearers must be at least 1");
  if (o.standby_capacity < 1) errors.push_back("standby_capacity must be at least 1");
  if (o.checkpoint_every_steps < 1) errors.push_back("checkpoint_every_steps must be at least 1");
  if (!o.start && o.unknown_start == StartMethod::kWalk) {
    const std::vector<std::string> w = o.walk_start.validate("walk_start");
    errors.insert(errors.end(), w.begin(), w.end());
  }
  return errors;
}

std::vector<std::string> validate(const Checkpoint& c) {
  std::vector<std::string> errors = nav::validate(c.filter);
  if (c.device_id.empty()) errors.push_back("no device id");
  if (c.step_index == 0) errors.push_back("step index 0 (steps count from 1)");
  if (c.last_used < 0 || c.last_rejected < 0) errors.push_back("negative satellite counts");
  if ((c.last_applied_epoch_t_s && !std::isfinite(*c.last_applied_epoch_t_s)) || !std::isfinite(c.latest_t_s))
    errors.push_back("non-finite times");
  return errors;
}

double time_s(const Input& in) {
  return std::visit([](const auto& x) { return x.t_s; }, in);
}

Stream stream_of(const Input& in) {
  return std::holds_alternative<nav::StepEvent>(in) ? Stream::kSteps : Stream::kEpochs;
}

namespace {
// Time order of inputs: epochs sort before steps of the same time (an epoch
// at a step's time belongs before the step).
bool input_before(const Input& a, const Input& b) {
  const double ta = time_s(a), tb = time_s(b);
  return ta < tb || (ta == tb && stream_of(a) == Stream::kEpochs && stream_of(b) == Stream::kSteps);
}

// t_s is at or before the mark (false without one).
bool at_or_before(double t_s, const std::optional<double>& mark) { return mark && t_s <= *mark; }
// t_s is after the mark (true without one).
bool after(double t_s, const std::optional<double>& mark) { return !mark || t_s > *mark; }
// Moves the mark up to t_s.
void raise(std::optional<double>& mark, double t_s) {
  if (after(t_s, mark)) mark = t_s;
}
}  // namespace

Wearer::Wearer(std::string device_id, std::shared_ptr<const EngineOptions> options)
    : device_id_(std::move(device_id)), options_(std::move(options)) {
  counters_.device_id = device_id_;
}

void Wearer::record_for_smoothing(nav::SmootherStore* store) {
  smoother_store_ = store;
  if (filter_) filter_->record_for_smoothing(store);
}

Wearer::Wearer(std::string device_id, const EngineOptions& options)
    : Wearer(std::move(device_id), std::make_shared<const EngineOptions>(options)) {}

Wearer::Wearer(const Checkpoint& c, std::shared_ptr<const EngineOptions> options)
    : device_id_(c.device_id),
      options_(std::move(options)),
      filter_(std::make_unique<nav::WnsGpsFilter>(options_->filter, c.filter)),
      newest_t_s_(c.t_s()),
      released_step_t_s_(c.t_s()),
      last_step_t_s_(c.t_s()),
      last_applied_epoch_t_s_(c.last_applied_epoch_t_s),
      latest_t_s_(c.latest_t_s),
      last_used_(c.last_used),
      last_rejected_(c.last_rejected),
      checkpoint_(c) {
  counters_.device_id = device_id_;
  counters_.steps = c.counters.steps;
  counters_.epochs = c.counters.epochs;
  counters_.measurements_used = c.counters.measurements_used;
  counters_.measurements_rejected = c.counters.measurements_rejected;
  counters_.steps_rejected = c.counters.steps_rejected;
  counters_.epochs_rejected = c.counters.epochs_rejected;
}

bool Wearer::take_new_checkpoint() {
  const bool was_new = checkpoint_new_;
  checkpoint_new_ = false;
  return was_new && checkpoint_.has_value();
}

std::vector<Input> Wearer::inputs_after_checkpoint() const {
  std::vector<Input> out = since_checkpoint_;
  out.insert(out.end(), start_hold_.inputs.begin(), start_hold_.inputs.end());
  out.insert(out.end(), queue_.begin(), queue_.end());
  return out;
}

void Wearer::warn_missing(Stream stream, const std::string& why) {
  (stream == Stream::kSteps ? missing_steps_ : missing_epochs_) = why;
}

std::vector<Pose> Wearer::add_step(const nav::StepEvent& step) {
  missing_steps_.clear();
  if (!std::isfinite(step.t_s)) {
    ++counters_.steps_rejected;
    counters_.last_warning = "step " + std::to_string(step.index) + " with a non-finite time rejected";
    return {};
  }
  if (at_or_before(step.t_s, released_step_t_s_) || at_or_before(step.t_s, last_step_t_s_)) {
    ++counters_.steps_rejected;
    counters_.last_warning = "step " + std::to_string(step.index) + " older than the reorder window: rejected";
    return {};
  }
  queue(step);
  return release(Release::kReady);
}

std::vector<Pose> Wearer::add_epoch(const nav::GnssEpoch& epoch) {
  missing_epochs_.clear();
  if (!std::isfinite(epoch.t_s)) {
    ++counters_.epochs_rejected;
    counters_.last_warning = "epoch with a non-finite time rejected";
    return {};
  }
  std::vector<Pose> out;
  if (released_step_t_s_ && epoch.t_s < *released_step_t_s_) {
    // Behind the window: the filter still takes it if it falls inside the last step.
    process(epoch, out);
    return out;
  }
  queue(epoch);
  return release(Release::kReady);
}

std::vector<Pose> Wearer::add(const Input& in) {
  if (const auto* step = std::get_if<nav::StepEvent>(&in)) return add_step(*step);
  return add_epoch(std::get<nav::GnssEpoch>(in));
}

std::vector<Pose> Wearer::flush() { return release(Release::kAll); }

void Wearer::queue(Input input) {
  const double t_s = time_s(input);
  raise(newest_t_s_, t_s);
  raise(stream_of(input) == Stream::kSteps ? newest_step_t_s_ : newest_epoch_t_s_, t_s);
  auto it = std::upper_bound(queue_.begin(), queue_.end(), input, input_before);
  queue_.insert(it, std::move(input));
}

bool Wearer::passed_by_both(const Input& in) const {
  // Its own stream has (it is here). An epoch goes before a step of the same
  // time, so a step waits for a later epoch, an epoch for a step at its time.
  const double t_s = time_s(in);
  return stream_of(in) == Stream::kSteps ? newest_epoch_t_s_ && *newest_epoch_t_s_ > t_s
                                         : at_or_before(t_s, newest_step_t_s_);
}

std::vector<Pose> Wearer::release(Release which) {
  std::vector<Pose> out;
  const EngineOptions& o = *options_;
  const bool windowed = o.reorder_window_s > 0.0;
  // queue() has set newest_t_s_ whenever the queue holds an input.
  while (!queue_.empty() && (which == Release::kAll || time_s(queue_.front()) <= *newest_t_s_ - o.reorder_window_s ||
                             queue_.size() > o.reorder_capacity || (windowed && passed_by_both(queue_.front())))) {
    const Input in = std::move(queue_.front());
    queue_.pop_front();
    if (stream_of(in) == Stream::kSteps) raise(released_step_t_s_, time_s(in));
    process(in, out);
  }
  return out;
}

void Wearer::try_initialize(const nav::GnssEpoch& epoch) {
  nav::FilterStart start;
  start.t_s = epoch.t_s;
  nav::Geodetic origin;
  if (options_->start) {
    origin = options_->start->position;
    start.heading_rad = options_->start->heading_rad;
  } else {
    if (epoch.satellites.size() < 4) return;
    nav::SppOptions spp;
    spp.pseudorange_sigma_m = options_->filter.pseudorange_sigma_m;
    // From the Earth's centre: the iteration converges from anywhere on the surface side.
    const nav::SppResult fix = nav::solve_spp(epoch, nav::Vec3(6378137.0, 0, 0), 0.0, spp);
    if (!fix.ok) return;
    origin = nav::geodetic_from_ecef(fix.r_ecef_m);
    start.heading_rad = options_->unknown_start_heading_rad;
    start.clock_bias_m = fix.clock_bias_m;
  }
  filter_ = std::make_unique<nav::WnsGpsFilter>(options_->filter, nav::LocalFrame(origin), start);
  filter_->record_for_smoothing(smoother_store_);
}

void Wearer::account(const nav::UpdateReport& r) {
  if (r.held) return;
  ++counters_.epochs;
  counters_.measurements_used += static_cast<std::uint64_t>(r.used);
  counters_.measurements_rejected += static_cast<std::uint64_t>(r.rejected);
  last_used_ = r.used;
  last_rejected_ = r.rejected;
  counters_.warnings += r.warnings.size();
  if (r.used > 0) {
    ++counters_.updates;
    last_applied_epoch_t_s_ = r.t_s;
    nis_sum_ += r.nis;
    nis_dof_ += r.nis_dof;
  }
  if (!r.warnings.empty()) counters_.last_warning = r.warnings.back();
}

bool Wearer::waits_for_walk_start() const {
  return !filter_ && !options_->start && options_->unknown_start == StartMethod::kWalk;
}

void Wearer::drop_held_through(double t_s) {
  StartHold& h = start_hold_;
  while (!h.inputs.empty() && time_s(h.inputs.front()) <= t_s) h.inputs.pop_front();
  const auto fix_end = std::find_if(h.fixes.begin(), h.fixes.end(), [t_s](const Fix& f) { return f.t_s > t_s; });
  h.fixes.erase(h.fixes.begin(), fix_end);
  const auto step_end =
      std::find_if(h.steps.begin(), h.steps.end(), [t_s](const nav::StepEvent& st) { return st.t_s > t_s; });
  h.steps.erase(h.steps.begin(), step_end);
}

void Wearer::hold_for_start(const Input& in, std::vector<Pose>& out) {
  const double t_s = time_s(in);
  latest_t_s_ = std::max(latest_t_s_, t_s);
  StartHold& h = start_hold_;
  // In time order, an epoch before a step of its time: an epoch late for the
  // reorder window (none with one wide enough) still goes to its place.
  h.inputs.insert(std::upper_bound(h.inputs.begin(), h.inputs.end(), in, input_before), in);
  if (const auto* step = std::get_if<nav::StepEvent>(&in)) {
    h.steps.push_back(*step);  // steps come in order (add_step rejects older ones)
  } else {
    nav::SppOptions spp;
    spp.pseudorange_sigma_m = options_->filter.pseudorange_sigma_m;
    spp.elevation_weighting = options_->filter.elevation_weighting;
    // The first from the Earth's centre (it converges from anywhere on the surface side), then from the last fix.
    const nav::Vec3 guess = h.fixes.empty() ? nav::Vec3(6378137.0, 0, 0) : h.fixes.back().r_ecef_m;
    const double clock_guess_m = h.fixes.empty() ? 0.0 : h.fixes.back().clock_bias_m;
    const nav::SppResult fix = nav::solve_spp(std::get<nav::GnssEpoch>(in), guess, clock_guess_m, spp);
    if (fix.ok) {
      const Fix f{t_s, fix.r_ecef_m, fix.clock_bias_m};
      const auto at =
          std::upper_bound(h.fixes.begin(), h.fixes.end(), f, [](const Fix& a, const Fix& b) { return a.t_s < b.t_s; });
      h.fixes.insert(at, f);
    }
  }
  drop_held_through(t_s - options_->walk_start.max_hold_s);
  if (h.fixes.empty() || h.steps.empty()) return;
  // In time order: once an input is past the course window, every fix and step the estimate uses is here.
  if (t_s <= walk_start_complete_s(h.fixes.front().t_s, h.steps.front().t_s, options_->walk_start)) return;
  start_from_walk(out);
}

void Wearer::start_from_walk(std::vector<Pose>& out) {
  const WalkStart ws = estimate_walk_start(start_hold_.fixes, start_hold_.steps, options_->walk_start);
  if (!ws.ok) {
    counters_.last_warning = "start from the walk: " + ws.error + "; trying again from the next step";
    drop_held_through(start_hold_.steps.front().t_s);
    return;
  }
  nav::FilterStart fs;
  fs.t_s = ws.t0_s;
  fs.heading_rad = ws.heading_rad;
  fs.clock_bias_m = ws.clock_bias_m;
  fs.clock_drift_mps = ws.clock_drift_mps;
  filter_ = std::make_unique<nav::WnsGpsFilter>(options_->filter, nav::LocalFrame(ws.p0), fs);
  filter_->record_for_smoothing(smoother_store_);
  walk_start_ = ws;
  const std::deque<Input> held = std::move(start_hold_.inputs);
  start_hold_ = StartHold{};
  // As the filter starts at the first fix: the epochs from it on, the steps after it.
  for (const Input& in : held) {
    if (stream_of(in) == Stream::kSteps ? time_s(in) > ws.t0_s : time_s(in) >= ws.t0_s) process(in, out);
  }
}

void Wearer::process(const Input& in, std::vector<Pose>& out) {
  if (waits_for_walk_start()) {
    hold_for_start(in, out);
    return;
  }
  latest_t_s_ = std::max(latest_t_s_, time_s(in));
  if (const auto* epoch = std::get_if<nav::GnssEpoch>(&in)) {
    if (!filter_) try_initialize(*epoch);
    if (filter_) {
      const nav::UpdateReport r = filter_->on_epoch(*epoch);
      account(r);
      if (observer_) observer_(*epoch, r, *filter_);
    }
    if (options_->checkpoints && since_checkpoint_.size() < options_->standby_capacity) since_checkpoint_.push_back(in);
    return;
  }
  const nav::StepEvent& step = std::get<nav::StepEvent>(in);
  if (!filter_) {
    if (!options_->start) return;  // waiting for a first fix
    nav::GnssEpoch none;
    none.t_s = step.t_s - 1.0 / std::max(step.frequency_hz, 0.1);
    try_initialize(none);
  }
  const nav::StepReport report = filter_->on_step(step);
  if (!report.warnings.empty()) {
    ++counters_.steps_rejected;
    counters_.last_warning = report.warnings.back();
    return;
  }
  last_step_t_s_ = step.t_s;
  ++counters_.steps;
  for (const nav::UpdateReport& r : report.updates) account(r);
  Pose p;
  p.device_id = device_id_;
  p.step_index = step.index;
  p.solution = filter_->solution();
  p.satellites_used = last_used_;
  p.satellites_rejected = last_rejected_;
  p.mode = mode();
  out.push_back(std::move(p));
  if (options_->checkpoints) {
    if (counters_.steps % options_->checkpoint_every_steps == 0) {
      make_checkpoint(step.index);
    } else if (since_checkpoint_.size() < options_->standby_capacity) {
      since_checkpoint_.push_back(in);
    }
  }
}

void Wearer::make_checkpoint(std::uint64_t step_index) {
  Checkpoint c;
  c.device_id = device_id_;
  c.step_index = step_index;
  c.filter = filter_->snapshot();
  c.counters = counters_;
  c.last_applied_epoch_t_s = last_applied_epoch_t_s_;
  c.latest_t_s = latest_t_s_;
  c.last_used = last_used_;
  c.last_rejected = last_rejected_;
  checkpoint_ = std::move(c);
  checkpoint_new_ = true;
  since_checkpoint_.clear();
}

Mode Wearer::mode() const {
  if (!filter_) return Mode::kInitializing;
  if (!last_applied_epoch_t_s_ || latest_t_s_ - *last_applied_epoch_t_s_ > options_->dead_reckoning_after_s) {
    return Mode::kDeadReckoning;
  }
  return Mode::kTightlyCoupled;
}

void Wearer::reject(Stream stream, const std::string& why) {
  if (stream == Stream::kSteps) ++counters_.steps_rejected;
  else ++counters_.epochs_rejected;
  counters_.last_warning = why;
}

Status Wearer::status() {
  Status s = counters_;
  if (!missing_epochs_.empty()) s.last_warning = missing_epochs_;
  if (!missing_steps_.empty()) s.last_warning = missing_steps_;
  s.t_s = latest_t_s_;
  s.mode = mode();
  s.last_gnss_t_s = last_applied_epoch_t_s_;
  s.gnss_gap_s = last_applied_epoch_t_s_ ? latest_t_s_ - *last_applied_epoch_t_s_ : 0.0;
  s.nis_mean_per_dof = nis_dof_ > 0.0 ? nis_sum_ / nis_dof_ : 0.0;
  nis_sum_ = 0.0;
  nis_dof_ = 0.0;
  return s;
}

Engine::Engine(EngineOptions options) : options_(std::make_shared<const EngineOptions>(std::move(options))) {}

Wearer* Engine::wearer(const std::string& device_id) {
  auto it = wearers_.find(device_id);
  if (it != wearers_.end()) return it->second.get();
  if (wearers_.size() + standby_.size() >= options_->max_wearers) {
    ++refused_;
    return nullptr;
  }
  Wearer* w = wearers_.emplace(device_id, std::make_unique<Wearer>(device_id, options_)).first->second.get();
  if (smoother_stores_) w->record_for_smoothing(smoother_stores_(device_id));
  return w;
}

bool Engine::held_elsewhere(const std::string& device_id) const {
  if (wearers_.count(device_id) > 0) return false;
  if (standby_.count(device_id) > 0) return true;
  return owns_ && !owns_(device_id);
}

bool Engine::in_checkpoint(const std::string& device_id, const Input& input) {
  const auto it = resumed_.find(device_id);
  if (it == resumed_.end()) return false;
  bool& past = stream_of(input) == Stream::kSteps ? it->second.steps_past : it->second.epochs_past;
  if (past) return false;
  if (time_s(input) > it->second.t_s) {
    past = true;
    if (it->second.steps_past && it->second.epochs_past) resumed_.erase(it);
    return false;
  }
  ++inputs_in_checkpoint_;
  return true;
}

std::vector<Pose> Engine::add_step(const std::string& device_id, const nav::StepEvent& step) {
  if (held_elsewhere(device_id)) {
    hold(device_id, step);
    return {};
  }
  if (in_checkpoint(device_id, step)) return {};
  Wearer* w = wearer(device_id);
  if (!w) return {};
  std::vector<Pose> poses = w->add_step(step);
  note_checkpoint(device_id, *w);
  return once(std::move(poses));
}

std::vector<Pose> Engine::add_epoch(const std::string& device_id, const nav::GnssEpoch& epoch) {
  if (held_elsewhere(device_id)) {
    hold(device_id, epoch);
    return {};
  }
  if (in_checkpoint(device_id, epoch)) return {};
  Wearer* w = wearer(device_id);
  if (!w) return {};
  std::vector<Pose> poses = w->add_epoch(epoch);
  note_checkpoint(device_id, *w);
  return once(std::move(poses));
}

std::vector<Pose> Engine::add(const std::string& device_id, const Input& in) {
  if (const auto* step = std::get_if<nav::StepEvent>(&in)) return add_step(device_id, *step);
  return add_epoch(device_id, std::get<nav::GnssEpoch>(in));
}

Engine::Standby* Engine::standby(const std::string& device_id) {
  auto it = standby_.find(device_id);
  if (it != standby_.end()) return &it->second;
  if (wearers_.size() + standby_.size() >= options_->max_wearers) {
    ++refused_;
    return nullptr;
  }
  return &standby_.emplace(device_id, Standby{}).first->second;
}

void Engine::note_checkpoint(const std::string& device_id, Wearer& w) {
  if (w.take_new_checkpoint()) new_checkpoints_.push_back(device_id);
}

void Engine::hold(const std::string& device_id, Input input) {
  Standby* sb = standby(device_id);
  if (!sb) return;
  // Already inside the owner's checkpoint: not needed for a takeover.
  if (sb->checkpoint && time_s(input) <= sb->checkpoint->t_s()) return;
  sb->inputs.push_back(std::move(input));
  if (sb->inputs.size() > options_->standby_capacity) {
    sb->inputs.pop_front();
    ++standby_dropped_;
  }
}

bool Engine::add_checkpoint(const Checkpoint& checkpoint) {
  if (options_->checkpoints) note_posed(checkpoint.device_id, checkpoint.step_index, checkpoint.t_s());
  if (!owns_ || owns_(checkpoint.device_id) || wearers_.count(checkpoint.device_id) > 0) return false;
  Standby* sb = standby(checkpoint.device_id);
  if (!sb || (sb->checkpoint && checkpoint.step_index <= sb->checkpoint->step_index)) return false;
  sb->checkpoint = checkpoint;
  const double cut = checkpoint.t_s();
  sb->inputs.erase(
      std::remove_if(sb->inputs.begin(), sb->inputs.end(), [cut](const Input& in) { return time_s(in) <= cut; }),
      sb->inputs.end());
  return true;
}

std::vector<Checkpoint> Engine::take_checkpoints() {
  // Only the wearers whose inputs made one: not a pass over every wearer per call.
  std::sort(new_checkpoints_.begin(), new_checkpoints_.end());
  new_checkpoints_.erase(std::unique(new_checkpoints_.begin(), new_checkpoints_.end()), new_checkpoints_.end());
  std::vector<Checkpoint> out;
  for (const std::string& id : new_checkpoints_) {
    const auto it = wearers_.find(id);  // gone to standby meanwhile: its checkpoint is not this engine's to send
    if (it != wearers_.end() && it->second->checkpoint()) out.push_back(*it->second->checkpoint());
  }
  new_checkpoints_.clear();
  return out;
}

Reassignment Engine::reassign(Ownership owns) {
  owns_ = std::move(owns);
  Reassignment r;
  for (auto it = wearers_.begin(); it != wearers_.end();) {
    if (!owns_ || owns_(it->first)) {
      ++it;
      continue;
    }
    Standby sb;
    sb.checkpoint = it->second->checkpoint();
    for (Input& in : it->second->inputs_after_checkpoint()) sb.inputs.push_back(std::move(in));
    r.released.push_back(it->first);
    resumed_.erase(it->first);
    standby_[it->first] = std::move(sb);
    it = wearers_.erase(it);
  }
  for (auto it = standby_.begin(); it != standby_.end();) {
    if (owns_ && !owns_(it->first)) {
      ++it;
      continue;
    }
    const std::string id = it->first;
    Standby sb = std::move(it->second);
    it = standby_.erase(it);
    std::vector<Pose> poses = once(take_over(id, std::move(sb)));
    r.poses.insert(r.poses.end(), poses.begin(), poses.end());
    r.taken.push_back(id);
  }
  return r;
}

std::vector<Pose> Engine::take_over(const std::string& device_id, Standby standby) {
  auto w = standby.checkpoint ? std::make_unique<Wearer>(*standby.checkpoint, options_)
                              : std::make_unique<Wearer>(device_id, options_);
  if (standby.checkpoint) resumed_[device_id] = Resumed{standby.checkpoint->t_s()};
  Wearer* wearer = wearers_.emplace(device_id, std::move(w)).first->second.get();
  if (smoother_stores_) wearer->record_for_smoothing(smoother_stores_(device_id));
  std::vector<Pose> out;
  for (const Input& in : standby.inputs) {
    std::vector<Pose> p = wearer->add(in);
    out.insert(out.end(), p.begin(), p.end());
  }
  note_checkpoint(device_id, *wearer);
  return out;
}

std::vector<Pose> Engine::flush() {
  std::vector<Pose> out;
  for (auto& [id, w] : wearers_) {
    std::vector<Pose> p = w->flush();
    out.insert(out.end(), p.begin(), p.end());
    note_checkpoint(id, *w);
  }
  return once(std::move(out));
}

std::vector<Pose> Engine::once(std::vector<Pose> poses) {
  if (!options_->checkpoints) return poses;
  std::vector<Pose> out;
  out.reserve(poses.size());
  for (Pose& p : poses) {
    const auto it = posed_.find(p.device_id);
    if (it != posed_.end() && p.step_index <= it->second.step_index && p.solution.t_s <= it->second.t_s) {
      ++repeats_suppressed_;
      continue;
    }
    note_posed(p.device_id, p.step_index, p.solution.t_s);
    out.push_back(std::move(p));
  }
  return out;
}

void Engine::note_posed(const std::string& device_id, std::uint64_t step_index, double t_s) {
  Posed& newest = posed_[device_id];
  if (t_s >= newest.t_s) newest = {step_index, t_s};
}

std::vector<Status> Engine::status() { return status(0, 1); }

std::vector<Status> Engine::status(std::size_t slice, std::size_t slices) {
  std::vector<Status> out;
  std::size_t i = 0;
  for (auto& [id, w] : wearers_) {
    if (i++ % slices == slice) out.push_back(w->status());
  }
  return out;
}

void Engine::reject(const std::string& device_id, Stream stream, const std::string& why) {
  if (Wearer* w = wearer(device_id)) w->reject(stream, why);
}

bool Engine::warn_missing(const std::string& device_id, Stream stream, const std::string& why) {
  auto it = wearers_.find(device_id);
  if (it == wearers_.end()) return false;
  it->second->warn_missing(stream, why);
  return true;
}

const Wearer* Engine::find(const std::string& device_id) const {
  auto it = wearers_.find(device_id);
  return it == wearers_.end() ? nullptr : it->second.get();
}

}  // namespace wns::fusion
