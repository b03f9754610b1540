#include "view/view_server.hpp"

#include <spdlog/spdlog.h>
#include <sys/socket.h>

#include <boost/asio.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>
#include <fstream>
#include <list>
#include <mutex>
#include <set>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <utility>  // before Asio: Boost 1.74's awaitable.hpp uses std::exchange without it (C++20)

namespace eyeplant::view {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
using tcp = asio::ip::tcp;

namespace {
std::string read_file(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read '" + p.string() + "'");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}
}  // namespace

struct ViewServer::Impl {
  struct File {
    std::string body, type;
  };
  ViewOptions options;
  ViewContent content;
  std::map<std::string, File> files;  // by request path
  asio::io_context io;
  tcp::acceptor acceptor{io};
  asio::signal_set signals{io, SIGINT, SIGTERM};
  std::atomic<bool> stopping{false};
  std::mutex mutex;
  std::set<int> open;  // sockets of the connections, shut down at the stop
  std::list<std::thread> connections;

  void serve(tcp::socket socket, std::atomic<std::uint64_t>& pages);
  void websocket_session(tcp::socket& socket, const http::request<http::string_body>& req,
                         std::atomic<std::uint64_t>& pages);
  void accept_next(std::atomic<std::uint64_t>& pages);
  static void page_says(websocket::stream<tcp::socket&>& ws, beast::error_code& ec);
};

ViewServer::ViewServer(const ViewOptions& options, ViewContent content) : impl_(std::make_unique<Impl>()) {
  impl_->options = options;
  impl_->content = std::move(content);
  for (const char* f : {"index.html", "view.js", "view.css"}) {
    const std::string name(f);
    const std::string type = name.ends_with(".html") ? "text/html"
                             : name.ends_with(".js") ? "text/javascript"
                                                     : "text/css";
    impl_->files["/" + name] = {read_file(options.web_dir / name), type};
  }
  impl_->files["/"] = impl_->files["/index.html"];
  impl_->files["/three.min.js"] = {read_file(options.three_js), "text/javascript"};
  impl_->files["/OrbitControls.js"] = {
      read_file(options.three_js.parent_path() / "examples/js/controls/OrbitControls.js"), "text/javascript"};
  beast::error_code ec;
  const tcp::endpoint at(asio::ip::make_address("127.0.0.1"), static_cast<unsigned short>(options.port));
  impl_->acceptor.open(at.protocol(), ec);
  if (!ec) impl_->acceptor.set_option(asio::socket_base::reuse_address(true), ec);
  if (!ec) impl_->acceptor.bind(at, ec);
  if (!ec) impl_->acceptor.listen(asio::socket_base::max_listen_connections, ec);
  if (ec) {
    throw std::runtime_error("cannot listen on 127.0.0.1:" + std::to_string(options.port) + ": " + ec.message());
  }
}

ViewServer::~ViewServer() {
  stop();
  for (auto& t : impl_->connections) t.join();
}

int ViewServer::port() const { return impl_->acceptor.local_endpoint().port(); }

void ViewServer::stop() {
  if (impl_->stopping.exchange(true)) return;
  asio::post(impl_->io, [this] {
    beast::error_code ec;
    impl_->acceptor.close(ec);
    impl_->signals.cancel(ec);
  });
  std::lock_guard lock(impl_->mutex);
  for (int fd : impl_->open) ::shutdown(fd, SHUT_RDWR);
}

void ViewServer::run() {
  impl_->signals.async_wait([this](const beast::error_code& ec, int) {
    if (!ec) stop();
  });
  impl_->accept_next(pages_);
  impl_->io.run();
}

void ViewServer::Impl::accept_next(std::atomic<std::uint64_t>& pages) {
  acceptor.async_accept([this, &pages](const beast::error_code& ec, tcp::socket socket) {
    if (ec || stopping) return;
    {
      std::lock_guard lock(mutex);
      open.insert(socket.native_handle());
      connections.emplace_back([this, &pages, s = std::move(socket)]() mutable { serve(std::move(s), pages); });
    }
    accept_next(pages);
  });
}

// One connection: HTTP requests, kept alive, until the page leaves or asks for the WebSocket.
void ViewServer::Impl::serve(tcp::socket socket, std::atomic<std::uint64_t>& pages) {
  const int fd = socket.native_handle();
  beast::flat_buffer buffer;
  beast::error_code ec;
  for (;;) {
    http::request<http::string_body> req;
    http::read(socket, buffer, req, ec);
    if (ec) break;
    if (websocket::is_upgrade(req) && req.target() == "/ws") {
      websocket_session(socket, req, pages);
      break;
    }
    std::string target(req.target());
    target = target.substr(0, target.find('?'));
    const auto f = files.find(target);
    http::response<http::string_body> res{f == files.end() ? http::status::not_found : http::status::ok, req.version()};
    res.set(http::field::server, "eyeplant view");
    res.set(http::field::cache_control, "no-store");
    if (req.method() != http::verb::get) {
      res.result(http::status::method_not_allowed);
      res.body() = "eyeplant view answers GET only\n";
    } else if (f == files.end()) {
      res.body() = "no such page: " + target + "\n";
    } else {
      res.set(http::field::content_type, f->second.type);
      res.body() = f->second.body;
    }
    res.keep_alive(req.keep_alive());
    res.prepare_payload();
    http::write(socket, res, ec);
    if (ec || !req.keep_alive()) break;
  }
  std::lock_guard lock(mutex);
  open.erase(fd);
  socket.shutdown(tcp::socket::shutdown_both, ec);
}

void ViewServer::Impl::websocket_session(tcp::socket& socket, const http::request<http::string_body>& req,
                                         std::atomic<std::uint64_t>& pages) {
  websocket::stream<tcp::socket&> ws(socket);
  beast::error_code ec;
  ws.accept(req, ec);
  if (ec) return;
  ws.text(true);
  ws.write(asio::buffer(content.scene_json), ec);
  if (!ec && !content.frames_json.empty()) ws.write(asio::buffer(content.frames_json), ec);
  ++pages;
  spdlog::info("view: a page connected ({} so far)", pages.load());
  if (content.live) {
    const auto period =
        std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::duration<double>(1.0 / options.rate_hz));
    std::uint64_t version = 0;
    std::string frame;
    while (!ec && !stopping) {
      const auto next = std::chrono::steady_clock::now() + period;
      if (content.live->newer(version, frame, std::chrono::milliseconds(200))) ws.write(asio::buffer(frame), ec);
      if (!ec && socket.available(ec) > 0) page_says(ws, ec);  // one thread reads and writes: nothing waits on the page
      std::this_thread::sleep_until(next);
    }
  } else {
    while (!ec && !stopping) page_says(ws, ec);  // until the page goes
  }
}

// What a page says it shows (its frames or states, its time), logged for the tests.
void ViewServer::Impl::page_says(websocket::stream<tcp::socket&>& ws, beast::error_code& ec) {
  beast::flat_buffer in;
  ws.read(in, ec);
  if (!ec) spdlog::info("view: a page shows {}", beast::buffers_to_string(in.data()).substr(0, 200));
}

}  // namespace eyeplant::view
