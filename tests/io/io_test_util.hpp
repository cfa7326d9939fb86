// Helpers of the wns_io tests: frames with known samples, a collecting
// handler set, and bounded io_context runs.
#pragma once

#include "wns/io/stream_error.hpp"

#include <boost/asio/io_context.hpp>

#include <chrono>
#include <functional>
#include <string>
#include <thread>
#include <vector>

namespace wns::io::test {

/// n samples from t0_s every dt_s; accel (i, 2i, 9.81), gyro (0.1 i, 0, 0) when with_gyro.
inline ImuFrame make_frame(const std::string& device_id, std::uint64_t sequence, int n, double t0_s = 100.0,
                           double dt_s = 0.01, bool with_gyro = true) {
  ImuFrame f;
  f.device_id = device_id;
  f.sequence = sequence;
  for (int i = 0; i < n; ++i) {
    wns::pdr::ImuSample s;
    s.t_s = t0_s + dt_s * i;
    s.accel_mps2 = Eigen::Vector3d(0.5 * i, 0.25 * i, 9.75);
    s.has_gyro = with_gyro;
    if (with_gyro) s.gyro_radps = Eigen::Vector3d(0.125 * i, 0.0, -0.5);
    f.samples.push_back(s);
  }
  return f;
}

struct Collector {
  std::vector<ImuFrame> frames;
  std::vector<StreamError> errors;
  int ends = 0;
  Handlers handlers() {
    return {[this](const ImuFrame& f) { frames.push_back(f); }, [this](const StreamError& e) { errors.push_back(e); },
            [this] { ++ends; }};
  }
  std::vector<std::uint64_t> sequences() const {
    std::vector<std::uint64_t> out;
    for (const ImuFrame& f : frames) out.push_back(f.sequence);
    return out;
  }
};

/// Runs io in short slices until done() or the timeout; returns done().
inline bool run_until(boost::asio::io_context& io, const std::function<bool()>& done,
                      std::chrono::milliseconds timeout = std::chrono::milliseconds(5000)) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  while (!done() && std::chrono::steady_clock::now() < end) {
    if (io.stopped()) io.restart();
    if (io.run_for(std::chrono::milliseconds(5)) == 0 && io.stopped())
      std::this_thread::sleep_for(std::chrono::milliseconds(1));  // no work queued
  }
  return done();
}

/// Runs every handler that is ready now, without waiting.
inline void drain(boost::asio::io_context& io) {
  io.restart();
  while (io.poll() > 0) {
  }
}

}  // namespace wns::io::test
