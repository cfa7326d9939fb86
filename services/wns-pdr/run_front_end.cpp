#include "run_front_end.hpp"

namespace wns::pdr_cli {

using namespace wns::pdr;

RunResult run_front_end(const std::string& path, const pdr::io::ImuLog& log, const FrontEndOptions& options,
                        const StepLengthModel& model, std::ostream& errors, std::size_t max_messages) {
  RunResult r;
  std::size_t messages = 0;
  for (const pdr::io::LineIssue& issue : log.issues) {
    if (messages++ < max_messages) errors << path << ":" << issue.line << ": " << issue.message << ", line skipped\n";
  }
  r.lines_rejected = log.issues.size();
  FrontEnd fe(options, model);
  bool have_first = false;
  double first_t = 0.0, last_t = 0.0;
  for (std::size_t i = 0; i < log.samples.size(); ++i) {
    const SampleVerdict v = fe.process(log.samples[i]);
    if (!is_accepted(v)) {
      if (messages++ < max_messages)
        errors << path << ":" << log.lines[i] << ": " << to_string(v) << ", sample dropped\n";
      continue;
    }
    if (v == SampleVerdict::kAcceptedAfterGap && messages++ < max_messages)
      errors << path << ":" << log.lines[i] << ": gap before this sample, filters restarted\n";
    if (!have_first) first_t = log.samples[i].t_s;
    have_first = true;
    last_t = log.samples[i].t_s;
  }
  fe.finish();
  if (messages > max_messages) errors << path << ": " << (messages - max_messages) << " more messages not shown\n";
  r.steps = fe.take_steps();
  r.samples_dropped = fe.validation().dropped();
  r.gaps = fe.validation().gaps();
  r.duration_s = have_first ? last_t - first_t : 0.0;
  return r;
}

}  // namespace wns::pdr_cli
