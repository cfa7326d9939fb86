#include "wns/io/tcp_source.hpp"

#include "asio_handle.hpp"
#include "tcp_connection.hpp"
#include "wns/io/endpoint_text.hpp"

#include <boost/asio/steady_timer.hpp>

#include <chrono>
#include <map>
#include <stdexcept>

namespace wns::io {
namespace asio = boost::asio;
using asio::ip::tcp;

class TcpSource::Mode {
 public:
  Mode(asio::io_context& io, TcpOptions options, Handlers handlers)
      : io_(io), options_(std::move(options)), outlet_(std::move(handlers)) {}
  virtual ~Mode() = default;
  virtual void start() = 0;
  virtual void stop() = 0;
  virtual std::size_t open_connections() const = 0;
  SourceCounters counters() const { return outlet_.counters(); }
  tcp::endpoint endpoint() const { return endpoint_; }

 protected:
  tcp::endpoint parse_endpoint() const {
    boost::system::error_code ec;
    const asio::ip::address address = asio::ip::make_address(options_.address, ec);
    if (ec) throw std::runtime_error("tcp " + options_.address + ": address: " + ec.message());
    return {address, static_cast<unsigned short>(options_.port)};
  }

  asio::io_context& io_;
  TcpOptions options_;
  Outlet outlet_;
  tcp::endpoint endpoint_;
  bool running_ = false;
  Liveness liveness_;
};

namespace {

class Client final : public TcpSource::Mode {
 public:
  using Mode::Mode;
  ~Client() override { stop(); }

  void start() override {
    if (running_) return;
    endpoint_ = parse_endpoint();
    place_ = "tcp " + endpoint_text(endpoint_);
    running_ = true;
    connect();
  }

  void stop() override {
    if (!running_) return;
    running_ = false;
    timer_.cancel();
    close_quietly(socket_);
    if (connection_) connection_->close();
    connection_.reset();
  }

  std::size_t open_connections() const override { return connection_ ? 1 : 0; }

 private:
  void connect() {
    socket_ = tcp::socket(io_);
    socket_.async_connect(endpoint_, [this, alive = liveness_.token()](const boost::system::error_code& ec) {
      if (alive.expired() || !running_) return;
      if (ec) {
        if (!in_outage_) outlet_.error({ErrorKind::kTransport, place_, "connect: " + ec.message()});
        in_outage_ = true;
        retry_later();
        return;
      }
      in_outage_ = false;
      outlet_.connection_made(connected_before_);
      connected_before_ = true;
      ++connection_count_;
      connection_ = std::make_shared<TcpConnection>(
          std::move(socket_), place_ + " connection " + std::to_string(connection_count_), options_.max_frame_bytes,
          outlet_, liveness_.token(), [this](TcpConnection& c, const std::string& why) {
            outlet_.error({ErrorKind::kTransport, c.place(), "closed: " + why});
            connection_.reset();
            if (running_) retry_later();
          });
      connection_->start();
    });
  }

  void retry_later() {
    timer_.expires_after(std::chrono::duration_cast<asio::steady_timer::duration>(
        std::chrono::duration<double>(options_.reconnect_interval_s)));
    timer_.async_wait([this, alive = liveness_.token()](const boost::system::error_code& ec) {
      if (alive.expired() || !running_ || ec) return;
      connect();
    });
  }

  std::string place_;
  tcp::socket socket_{io_};
  asio::steady_timer timer_{io_};
  std::shared_ptr<TcpConnection> connection_;
  std::uint64_t connection_count_ = 0;
  bool connected_before_ = false;
  bool in_outage_ = false;
};

class Server final : public TcpSource::Mode {
 public:
  using Mode::Mode;
  ~Server() override { stop(); }

  void start() override {
    if (running_) return;
    const tcp::endpoint wanted = parse_endpoint();
    const std::string where = "tcp server " + endpoint_text(wanted);
    boost::system::error_code ec;
    acceptor_.open(wanted.protocol(), ec);
    if (!ec) acceptor_.set_option(asio::socket_base::reuse_address(true), ec);
    if (!ec) acceptor_.bind(wanted, ec);
    if (!ec) acceptor_.listen(asio::socket_base::max_listen_connections, ec);
    if (!ec) endpoint_ = acceptor_.local_endpoint(ec);
    throw_if_failed(ec, acceptor_, where + ": listen");
    place_ = "tcp server " + endpoint_text(endpoint_);
    running_ = true;
    accept();
  }

  void stop() override {
    if (!running_) return;
    running_ = false;
    close_quietly(acceptor_);
    retry_.cancel();
    for (auto& entry : connections_) entry.second->close();
    connections_.clear();
  }

  std::size_t open_connections() const override { return connections_.size(); }

 private:
  void accept() {
    acceptor_.async_accept([this, alive = liveness_.token()](const boost::system::error_code& ec, tcp::socket peer) {
      if (alive.expired() || !running_) return;
      if (ec) {
        // e.g. out of file descriptors: report, and try again shortly.
        outlet_.error({ErrorKind::kTransport, place_, "accept: " + ec.message()});
        retry_.expires_after(std::chrono::milliseconds(100));
        retry_.async_wait([this, alive](const boost::system::error_code& wait_ec) {
          if (!alive.expired() && running_ && !wait_ec) accept();
        });
        return;
      }
      boost::system::error_code peer_ec;
      const std::string peer_place = place_ + " peer " + endpoint_text(peer.remote_endpoint(peer_ec));
      if (connections_.size() >= options_.max_connections) {
        outlet_.error({ErrorKind::kTransport, peer_place,
                       "refused: " + std::to_string(connections_.size()) + " connections open (max_connections)"});
        peer.close(peer_ec);
      } else {
        outlet_.connection_made(false);
        const std::uint64_t id = next_id_++;
        auto connection =
            std::make_shared<TcpConnection>(std::move(peer), peer_place, options_.max_frame_bytes, outlet_,
                                            liveness_.token(), [this, id](TcpConnection& c, const std::string& why) {
                                              outlet_.error({ErrorKind::kTransport, c.place(), "closed: " + why});
                                              connections_.erase(id);
                                            });
        connections_.emplace(id, connection);
        connection->start();
      }
      accept();
    });
  }

  std::string place_;
  tcp::acceptor acceptor_{io_};
  asio::steady_timer retry_{io_};
  std::map<std::uint64_t, std::shared_ptr<TcpConnection>> connections_;
  std::uint64_t next_id_ = 0;
};

}  // namespace

TcpSource::TcpSource(asio::io_context& io, TcpOptions options, Handlers handlers) {
  if (options.mode == TcpMode::kClient) mode_ = std::make_unique<Client>(io, std::move(options), std::move(handlers));
  else mode_ = std::make_unique<Server>(io, std::move(options), std::move(handlers));
}

TcpSource::~TcpSource() = default;
void TcpSource::start() { mode_->start(); }
void TcpSource::stop() { mode_->stop(); }
SourceCounters TcpSource::counters() const { return mode_->counters(); }
tcp::endpoint TcpSource::endpoint() const { return mode_->endpoint(); }
std::size_t TcpSource::open_connections() const { return mode_->open_connections(); }

}  // namespace wns::io
