#include "request_guard.h"

namespace stylrun::live {
namespace {

bool own_origin(const std::string& origin, int port) {
  const std::string p = std::to_string(port);
  return origin == "http://127.0.0.1:" + p || origin == "http://localhost:" + p;
}

void refuse(httplib::Response& res, const std::string& why) {
  res.status = 403;
  res.set_content("stylrun --serve " + why + "\n", "text/plain");
}

}  // namespace

httplib::Headers guard_headers() {
  return {{"Content-Security-Policy", "frame-ancestors 'none'"},
          {"X-Frame-Options", "DENY"},
          {"X-Content-Type-Options", "nosniff"},
          {"Cross-Origin-Resource-Policy", "same-origin"}};
}

bool allowed(const httplib::Request& req, httplib::Response& res, int port) {
  const std::string host = req.get_header_value("Host");
  if (host != "127.0.0.1:" + std::to_string(port) && host != "localhost:" + std::to_string(port)) {
    refuse(res, "answers only requests to its own address");
    return false;
  }
  const std::string site = req.get_header_value("Sec-Fetch-Site");
  const bool opened = req.method == "GET" && req.path == "/" && req.get_header_value("Sec-Fetch-Mode") == "navigate" &&
                      req.get_header_value("Sec-Fetch-Dest") == "document";
  if (!site.empty() && site != "same-origin" && site != "none" && !opened) {
    refuse(res, "answers only its own page (Sec-Fetch-Site: same-origin), or a link that opens it");
    return false;
  }
  return true;
}

bool from_this_page(const httplib::Request& req, httplib::Response& res, int port, const std::string& type) {
  const std::string origin = req.get_header_value("Origin");
  const bool typed = req.get_header_value("Content-Type").rfind(type, 0) == 0;
  if (typed && (origin.empty() || own_origin(origin, port))) return true;
  refuse(res, "takes writes only from its own page (Content-Type: " + type + ", its own Origin)");
  return false;
}

}  // namespace stylrun::live
