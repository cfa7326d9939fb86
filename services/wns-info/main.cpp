// wns-info: what a recording holds (topics, types, message counts, duration
// and rates), after checking the whole file; --recover IN OUT salvages the
// complete chunks of a damaged or unclosed file into a valid one.
#include "summary.hpp"

#include "wns/mcap/recover.hpp"
#include "wns/service/cli.hpp"
#include "wns/service/log.hpp"
#include "wns/service/shutdown.hpp"

#include <iostream>

int main(int argc, char** argv) {
  wns::service::Config config;
  wns::service::add_common_keys(config);
  config.add_string("info.input", "", "the MCAP file to describe");
  config.add_string("info.recover", "", "a damaged or unclosed MCAP file to salvage into info.out");
  config.add_string("info.out", "", "where --recover writes the salvaged file");
  config.add_bool("info.list_messages", false,
                  "print every message instead: log time (ns), publish time (ns), topic, sequence, size, payload hex");
  wns::service::CliSpec spec{
      "wns-info",
      "Checks an MCAP recording and prints its topics, types, message counts, duration and rates "
      "(wns-info FILE). wns-info --recover IN OUT rewrites every complete chunk of a damaged or unclosed "
      "file (a killed recorder's NAME.part) into a valid file OUT. Exit status 5 when the file is damaged.",
      {{"--input", "info.input"}}};
  spec.multi_value_flags = {{"--recover", {{"info.recover", "info.out"}, "", ""}}};
  spec.switch_flags = {{"--list-messages", "info.list_messages"}};
  spec.positional_key = "info.input";  // wns-info FILE
  spec.positional_most = 1;
  const int parsed = wns::service::parse_command_line(argc, argv, spec, config);
  if (parsed >= 0) return parsed;

  const std::string recover_in = config.get_string("info.recover");
  if (!recover_in.empty()) {
    const std::string out = config.get_string("info.out");
    if (out.empty()) {
      std::cerr << "wns-info: --recover IN OUT needs the output file\n";
      return wns::service::kExitUsage;
    }
    try {
      wns::mcap::WriterOptions options;
      options.profile = "wns-gps";
      const wns::mcap::RecoverReport r = wns::mcap::recover(recover_in, out, options);
      std::cout << "recovered " << r.messages << " messages from " << r.chunks << " chunks of " << recover_in
                << " into " << out << "\n";
      if (!r.problem.empty()) std::cout << "reading stopped at: " << r.problem << "\n";
      return wns::service::kExitOk;
    } catch (const wns::mcap::McapError& e) {
      std::cerr << "wns-info: cannot recover: " << e.what() << "\n";
      return wns::service::kExitInput;
    }
  }
  const std::string input = config.get_string("info.input");
  if (input.empty()) {
    std::cerr << "wns-info: give a file (wns-info FILE) or --recover IN OUT; see --help\n";
    return wns::service::kExitUsage;
  }
  try {
    auto source = std::make_unique<wns::mcap::FileSource>(input);
    const std::uint64_t size = source->size();
    wns::mcap::Reader reader(std::move(source), input);
    if (config.get_bool("info.list_messages")) {
      reader.scan([](const wns::mcap::Channel& ch, const wns::mcap::MessageView& m) {
        wns::info::print_message(std::cout, ch, m);
      });
    } else {
      const wns::mcap::ScanResult scan = reader.scan({});
      wns::info::print_summary(std::cout, input, size, reader, scan);
    }
  } catch (const wns::mcap::McapError& e) {
    std::cerr << "wns-info: " << e.what() << " [" << wns::mcap::error_kind_name(e.kind()) << "]\n";
    return wns::service::kExitInput;
  }
  return wns::service::kExitOk;
}
