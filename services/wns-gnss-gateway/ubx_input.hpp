// A u-blox receiver's UBX stream as one wearer's GNSS epochs: from a log file
// (replayed like a RINEX file), or live from a TCP stream (str2str, a
// receiver bridge) or a serial port, each epoch published as soon as its
// RXM-RAWX frame is complete, with the ephemerides decoded from the stream's
// own RXM-SFRBX frames so far.
#pragma once

#include "wns/gnss/carrier_phase.hpp"
#include "wns/gnss/ubx_nav.hpp"
#include "wns/nav/types.hpp"
#include "wns/service/config.hpp"

#include <functional>
#include <string>
#include <vector>

namespace wns::gnss_gateway {

void add_ubx_keys(service::Config& config);

/// Bytes to epochs: framing, decoding and each RAWX epoch's satellites.
class UbxEpochs {
 public:
  explicit UbxEpochs(const service::Config& config);

  struct Epoch {
    int gps_week = 0;
    nav::GnssEpoch epoch;
  };
  /// The epochs the bytes complete; decoding errors are logged and counted.
  std::vector<Epoch> feed(const std::uint8_t* data, std::size_t n);
  /// The stream closed: a frame it cut is reported, the next bytes start afresh.
  void end_of_stream();

  struct Counters {
    long frames = 0;
    long bad_frames = 0;
    long epochs = 0;
    long unusable_epochs = 0;  ///< no position yet, or no satellite with an ephemeris above the mask
    long decode_errors = 0;
  };
  Counters counters() const;
  const gnss::UbxLog& log() const { return log_; }

 private:
  void take_epochs(std::vector<Epoch>& out);

  std::string systems_;
  double mask_rad_;
  gnss::UbxFramer framer_;
  gnss::UbxNavDecoder decoder_;
  gnss::UbxLog log_;
  Counters counters_;
  bool has_position_ = false;
  Eigen::Vector3d approx_ecef_m_ = Eigen::Vector3d::Zero();
  gnss::RawxObservations rawx_observations_;  ///< the carrier phase lock rules hold across epochs
  bool phase_ = true;                         ///< ubx.phase_differences
  gnss::PhaseTracker tracker_;                ///< the carrier phase from one epoch to the next
};

/// A whole log file's epochs. Throws service::ConfigError naming the key.
std::vector<UbxEpochs::Epoch> load_ubx_file(const service::Config& config);

/// Reads ubx.tcp or ubx.serial until stop() is called from another thread,
/// calling on_epoch for each completed epoch. Reconnects (TCP) or reopens
/// (serial) every second after a failure. Returns the exit status.
int run_ubx_stream(const service::Config& config, const std::function<void(const UbxEpochs::Epoch&)>& on_epoch,
                   std::function<void(std::function<void()>)> set_stopper);

}  // namespace wns::gnss_gateway
