// Closing a serial port, socket or acceptor whose close error is of no
// interest, and giving up on one whose opening failed (internal).
#pragma once

#include <boost/system/error_code.hpp>

#include <stdexcept>
#include <string>

namespace wns::io {

/// Closes handle, ignoring any error of the close itself.
template <class Handle>
void close_quietly(Handle& handle) {
  boost::system::error_code ignored;
  handle.close(ignored);
}

/// When ec is set (an open, bind or set-up step failed): closes handle and
/// throws std::runtime_error "<what>: <ec's message>".
template <class Handle>
void throw_if_failed(const boost::system::error_code& ec, Handle& handle, const std::string& what) {
  if (!ec) return;
  close_quietly(handle);
  throw std::runtime_error(what + ": " + ec.message());
}

}  // namespace wns::io
