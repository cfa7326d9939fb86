// Between the generated ImuBatch message and ImuFrame (internal).
#pragma once

#include "wearable_imu.pb.h"
#include "wns/io/stream_error.hpp"

#include <string>

namespace wns::io {

/// False (with the kind and a message naming the field or sample) if the
/// batch breaks the contract of idl/wearable_imu.proto.
bool to_frame(const wearable::ImuBatch& batch, ImuFrame& frame, ErrorKind& kind, std::string& message);

void to_batch(const ImuFrame& frame, wearable::ImuBatch& batch);

}  // namespace wns::io
