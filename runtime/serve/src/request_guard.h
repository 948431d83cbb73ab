#pragma once
// Who may ask the live server what. It listens on 127.0.0.1, but any page the browser shows can
// send requests there: an <img> or a form needs no permission, and a GET carries no Origin. So:
//   - its own Host only (a page elsewhere that rebinds its name to 127.0.0.1 sends its own);
//   - from a browser, only its own page: a request whose Sec-Fetch-Site (Fetch Metadata, sent by
//     every current browser) is neither `same-origin` nor `none` (typed or opened by the user) is
//     refused, but a navigation to the page itself (a link to it); programs that send no such
//     header (curl, the tests) are the user's own;
//   - a write (POST) only with its non-simple Content-Type and, when sent, its own Origin: another
//     site cannot send one without a CORS preflight, which this server never grants;
//   - and its page is never framed by another (frame-ancestors 'none', X-Frame-Options DENY).
#include <httplib.h>

#include <string>

namespace stylrun::live {

// The headers every answer carries.
httplib::Headers guard_headers();

// False, with a 403 in `res`, for a request this server does not answer (any route).
bool allowed(const httplib::Request& req, httplib::Response& res, int port);

// False, with a 403 in `res`, for a write not from this server's page (`type`: its Content-Type).
bool from_this_page(const httplib::Request& req, httplib::Response& res, int port, const std::string& type);

}  // namespace stylrun::live
