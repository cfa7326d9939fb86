// A NavPose sample (wns.idl) as the export writers' TrackPoint.
#pragma once

#include "wns/export/track.hpp"

#include "wns.h"

namespace wns::exporter {

exports::TrackPoint to_track_point(const msg::NavPose& p);

}  // namespace wns::exporter
