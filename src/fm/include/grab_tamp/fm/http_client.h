#pragma once
// A minimal HTTP(S) POST over libcurl, for the chat-completions API.
#include <string>
#include <vector>

namespace grab_tamp::fm {

struct HttpReply {
  long status = 0;          // 0 when no HTTP reply arrived
  std::string body;
  std::string error;        // libcurl's message for transport failures (timeouts included)
  double retry_after = -1;  // seconds from a Retry-After header, -1 when absent
  double seconds = 0.0;
};

class HttpClient {
 public:
  HttpClient();
  ~HttpClient();
  HttpClient(const HttpClient&) = delete;
  HttpClient& operator=(const HttpClient&) = delete;

  HttpReply post(const std::string& url, const std::vector<std::string>& headers, const std::string& body,
                 double timeout_seconds);

 private:
  void* curl_;  // CURL*
};

std::string base64(const std::string& bytes);

}  // namespace grab_tamp::fm
