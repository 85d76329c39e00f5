#pragma once
// An HTTP/1.1 server on loopback for the FM client tests: it answers each
// request with the next scripted reply (status, body, delay) and records
// what it received.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <deque>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace grab_tamp::test {

class LocalHttpServer {
 public:
  struct Reply {
    Reply(int status, std::string body, double delay = 0.0, std::string extra_headers = "")
        : status(status), body(std::move(body)), delay(delay), extra_headers(std::move(extra_headers)) {}
    int status;
    std::string body;
    double delay;  // seconds before answering
    std::string extra_headers;
  };
  struct Request {
    std::string head;  // request line and headers
    std::string body;
  };

  // port 0: any free port.
  explicit LocalHttpServer(int port = 0) {
    listener_ = socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    address.sin_port = htons(static_cast<uint16_t>(port));
    const int reuse = 1;
    setsockopt(listener_, SOL_SOCKET, SO_REUSEADDR, &reuse, sizeof reuse);
    socklen_t length = sizeof address;
    if (listener_ < 0 || bind(listener_, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0 ||
        listen(listener_, 8) != 0 || getsockname(listener_, reinterpret_cast<sockaddr*>(&address), &length) != 0)
      throw std::runtime_error("LocalHttpServer: cannot listen on loopback");
    port_ = ntohs(address.sin_port);
    thread_ = std::thread([this] { serve(); });
  }

  ~LocalHttpServer() {
    stop_ = true;
    thread_.join();
    close(listener_);
  }

  void enqueue(Reply reply) {
    std::lock_guard<std::mutex> lock(mutex_);
    replies_.push_back(std::move(reply));
  }

  std::string url() const { return "http://127.0.0.1:" + std::to_string(port_) + "/v1"; }

  std::vector<Request> requests() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return requests_;
  }

 private:
  void serve() {
    while (!stop_) {
      pollfd waiting{listener_, POLLIN, 0};
      if (poll(&waiting, 1, 20) <= 0) continue;
      const int connection = accept(listener_, nullptr, nullptr);
      if (connection >= 0) answer(connection);
    }
  }

  void answer(int connection) {
    Request request = read(connection);
    Reply reply{500, R"({"error": "no scripted reply left"})"};
    {
      std::lock_guard<std::mutex> lock(mutex_);
      requests_.push_back(request);
      if (!replies_.empty()) {
        reply = replies_.front();
        replies_.pop_front();
      }
    }
    const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(reply.delay);
    while (!stop_ && std::chrono::steady_clock::now() < until) std::this_thread::sleep_for(std::chrono::milliseconds(5));
    const std::string text = "HTTP/1.1 " + std::to_string(reply.status) + " Scripted\r\nContent-Type: application/json\r\n" +
                             reply.extra_headers + "Content-Length: " + std::to_string(reply.body.size()) +
                             "\r\nConnection: close\r\n\r\n" + reply.body;
    (void)!write(connection, text.data(), text.size());  // the client may have given up already
    close(connection);
  }

  static Request read(int connection) {
    std::string data;
    char buffer[65536];
    size_t header_end = std::string::npos, body_length = 0;
    while (true) {
      pollfd readable{connection, POLLIN, 0};
      if (poll(&readable, 1, 2000) <= 0) break;
      const ssize_t n = recv(connection, buffer, sizeof buffer, 0);
      if (n <= 0) break;
      data.append(buffer, static_cast<size_t>(n));
      if (header_end == std::string::npos && (header_end = data.find("\r\n\r\n")) != std::string::npos)
        body_length = contentLength(data.substr(0, header_end));
      if (header_end != std::string::npos && data.size() >= header_end + 4 + body_length) break;
    }
    if (header_end == std::string::npos) return {data, ""};
    return {data.substr(0, header_end), data.substr(header_end + 4)};
  }

  static size_t contentLength(const std::string& head) {
    std::string lower;
    for (char c : head) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    const size_t at = lower.find("content-length:");
    return at == std::string::npos ? 0 : std::stoul(head.substr(at + 15));
  }

  int listener_ = -1;
  int port_ = 0;
  std::atomic<bool> stop_{false};
  mutable std::mutex mutex_;
  std::deque<Reply> replies_;
  std::vector<Request> requests_;
  std::thread thread_;
};

}  // namespace grab_tamp::test
