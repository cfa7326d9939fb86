#include "batch_conversion.hpp"

#include "wns/io/sample_check.hpp"

#include <cmath>

namespace wns::io {

bool is_valid_device_id(const std::string& id) {
  if (id.empty() || id.size() > kMaxDeviceIdChars) return false;
  for (const char c : id) {
    const bool ok = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '.' ||
                    c == '_' || c == ':' || c == '-';
    if (!ok) return false;
  }
  return true;
}

bool to_frame(const wearable::ImuBatch& batch, ImuFrame& frame, ErrorKind& kind, std::string& message) {
  kind = ErrorKind::kMissingField;
  if (!is_valid_device_id(batch.device_id())) {
    message = batch.device_id().empty() ? "empty device_id" : "device_id is not 1-64 of A-Z a-z 0-9 . _ : -";
    return false;
  }
  if (batch.time_base() == wearable::TIME_BASE_GPS_TIME_OF_WEEK) {
    frame.time_base = TimeBase::kGpsTimeOfWeek;
  } else if (batch.time_base() == wearable::TIME_BASE_DEVICE_MONOTONIC) {
    frame.time_base = TimeBase::kDeviceMonotonic;
  } else {
    message = "time_base " + std::to_string(static_cast<int>(batch.time_base())) + " is not a known clock";
    return false;
  }
  if (batch.samples_size() == 0) {
    message = "no samples";
    return false;
  }
  if (!std::isfinite(batch.time_offset_s())) {
    kind = ErrorKind::kNonFinite;
    message = "time_offset_s is not finite";
    return false;
  }
  frame.device_id = batch.device_id();
  frame.sequence = batch.sequence();
  frame.samples.clear();
  frame.samples.reserve(static_cast<std::size_t>(batch.samples_size()));
  for (int i = 0; i < batch.samples_size(); ++i) {
    const wearable::ImuSample& in = batch.samples(i);
    const int gyro_axes = int{in.has_gyro_x_radps()} + int{in.has_gyro_y_radps()} + int{in.has_gyro_z_radps()};
    if (gyro_axes != 0 && gyro_axes != 3) {
      message = "sample " + std::to_string(i) + ": gyro needs x, y and z, got " + std::to_string(gyro_axes) + " axes";
      return false;
    }
    wns::pdr::ImuSample s;
    s.t_s = in.t_s() + batch.time_offset_s();
    s.accel_mps2 = Eigen::Vector3d(in.accel_x_mps2(), in.accel_y_mps2(), in.accel_z_mps2());
    s.has_gyro = gyro_axes == 3;
    if (s.has_gyro) s.gyro_radps = Eigen::Vector3d(in.gyro_x_radps(), in.gyro_y_radps(), in.gyro_z_radps());
    frame.samples.push_back(s);
  }
  bool non_finite = false;
  message = check_samples(frame.samples, &non_finite);
  if (!message.empty()) {
    kind = non_finite ? ErrorKind::kNonFinite : ErrorKind::kTimeOrder;
    return false;
  }
  return true;
}

void to_batch(const ImuFrame& frame, wearable::ImuBatch& batch) {
  batch.Clear();
  batch.set_device_id(frame.device_id);
  batch.set_sequence(frame.sequence);
  batch.set_time_base(frame.time_base == TimeBase::kGpsTimeOfWeek ? wearable::TIME_BASE_GPS_TIME_OF_WEEK
                                                                  : wearable::TIME_BASE_DEVICE_MONOTONIC);
  for (const wns::pdr::ImuSample& s : frame.samples) {
    wearable::ImuSample* out = batch.add_samples();
    out->set_t_s(s.t_s);
    out->set_accel_x_mps2(static_cast<float>(s.accel_mps2.x()));
    out->set_accel_y_mps2(static_cast<float>(s.accel_mps2.y()));
    out->set_accel_z_mps2(static_cast<float>(s.accel_mps2.z()));
    if (s.has_gyro) {
      out->set_gyro_x_radps(static_cast<float>(s.gyro_radps.x()));
      out->set_gyro_y_radps(static_cast<float>(s.gyro_radps.y()));
      out->set_gyro_z_radps(static_cast<float>(s.gyro_radps.z()));
    }
  }
}

}  // namespace wns::io
