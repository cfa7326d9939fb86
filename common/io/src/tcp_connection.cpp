#include "tcp_connection.hpp"

#include "asio_handle.hpp"

namespace wns::io {

TcpConnection::TcpConnection(boost::asio::ip::tcp::socket socket, std::string place, std::size_t max_frame_bytes,
                             Outlet& outlet, std::weak_ptr<char> alive, Closed on_closed)
    : socket_(std::move(socket)),
      place_(std::move(place)),
      outlet_(outlet),
      decoder_(place_, max_frame_bytes, outlet),
      alive_(std::move(alive)),
      on_closed_(std::move(on_closed)) {}

void TcpConnection::start() { read(); }

void TcpConnection::close() {
  open_ = false;
  close_quietly(socket_);
}

void TcpConnection::read() {
  socket_.async_read_some(boost::asio::buffer(buffer_),
                          [self = shared_from_this()](const boost::system::error_code& ec, std::size_t n) {
                            if (self->alive_.expired() || !self->open_) return;
                            if (n > 0) {
                              self->outlet_.bytes_received(n);
                              self->decoder_.feed(self->buffer_.data(), n);
                              if (!self->open_) return;
                            }
                            if (ec) {
                              self->decoder_.finish();
                              self->close();
                              self->on_closed_(*self, ec.message());
                              return;
                            }
                            self->read();
                          });
}

}  // namespace wns::io
