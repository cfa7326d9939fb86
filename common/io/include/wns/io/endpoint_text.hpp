// "127.0.0.1:5000" / "[::1]:5000" for places in error messages.
#pragma once

#include <boost/asio/ip/address.hpp>

#include <string>

namespace wns::io {

inline std::string endpoint_text(const boost::asio::ip::address& address, unsigned short port) {
  const std::string a = address.to_string();
  return (address.is_v6() ? "[" + a + "]" : a) + ":" + std::to_string(port);
}

template <typename Endpoint>
std::string endpoint_text(const Endpoint& e) {
  return endpoint_text(e.address(), e.port());
}

}  // namespace wns::io
