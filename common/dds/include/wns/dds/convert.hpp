// Between the IDL samples and the navigation core's plain structs. A sample
// that does not convert (non-finite or impossible values) gives an error
// text naming the field, and the caller counts and drops it.
#pragma once

#include "wns/fusion/engine.hpp"
#include "wns/nav/types.hpp"

#include "wns.h"

#include <string>

namespace wns::dds {

msg::StepEvent to_msg(const std::string& device_id, int gps_week, const nav::StepEvent& s);
msg::GnssEpoch to_msg(const std::string& device_id, int gps_week, std::uint64_t number, const nav::GnssEpoch& e);
msg::NavPose to_msg(int gps_week, const fusion::Pose& p);
msg::FusionStatus to_msg(const fusion::Status& s);
/// False (with *problem set) when the checkpoint has more multipath states than the IDL bounds.
bool to_msg(const std::string& instance_id, int gps_week, const fusion::Checkpoint& c, msg::FusionCheckpoint& m,
            std::string* problem);

/// Returns "" on success, else what is wrong.
std::string from_msg(const msg::StepEvent& m, nav::StepEvent& out);
std::string from_msg(const msg::GnssEpoch& m, nav::GnssEpoch& out);
std::string from_msg(const msg::FusionCheckpoint& m, fusion::Checkpoint& out);

msg::NavMode to_msg(fusion::Mode m);

}  // namespace wns::dds
