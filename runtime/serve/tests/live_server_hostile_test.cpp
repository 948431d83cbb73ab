// stylrun --serve under what issue #26 found: requests from other sites, a probe of a large style,
// clients that hold connections, an editor saving during the page's edits, files with several
// links or a restricted mode, a backup already there, text that is not UTF-8, a stop during a fit,
// and a compile that takes long. Every socket is to 127.0.0.1, and bounded in count and time.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <sys/stat.h>

#include <atomic>

#include "live_server_support.h"

using namespace live_test;

namespace {

// A connected socket to the server (a raw client: idle, slow, or a long poll nobody reads).
int connect_to(int port) {
  const int fd = socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<uint16_t>(port));
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) {
    close(fd);
    return -1;
  }
  return fd;
}

void send_text(int fd, const std::string& text) { (void)!send(fd, text.data(), text.size(), MSG_NOSIGNAL); }

// What arrived on `fd` within `ms` (at most 4 KiB).
std::string received(int fd, int ms) {
  pollfd p{fd, POLLIN, 0};
  if (poll(&p, 1, ms) <= 0) return "";
  char buf[4096];
  const ssize_t n = recv(fd, buf, sizeof buf, MSG_DONTWAIT);
  return n > 0 ? std::string(buf, static_cast<size_t>(n)) : "";
}

std::string color_edit(const std::string& base, const std::string& color) {
  return R"({"base":")" + base + R"(","op":"set","path":["maps","bands","stops",1,1],"value":{"color":")" + color + R"("}})";
}

// A stand-in for stylfit (STYLRUN_STYLFIT): writes `fitted` to its -o file and a report naming its
// files, prints a summary naming them too, and appends a line to `ran` each time it runs.
fs::path fake_stylfit(const fs::path& dir, const std::string& fitted, const std::string& extra = "") {
  const fs::path script = dir / "fake-stylfit.sh", text = dir / "fitted-by-the-stand-in.yaml";
  std::ofstream(text) << fitted;
  std::ofstream(script) << "#!/bin/sh\n"
                           "echo run >> '" << (dir / "ran").string() << "'\n"
                           "sample=; out=; report=; progress=\n"
                           "while [ $# -gt 0 ]; do case \"$1\" in --sample) sample=$2; shift;; -o) out=$2; shift;; "
                           "--report) report=$2; shift;; --progress) progress=1;; esac; shift; done\n"
                        << extra
                        << "cp '" << text.string() << "' \"$out\"\n"
                           "echo \"# Fit of $sample into $out\" > \"$report\"\n"
                           "echo \"layer1: diffuse(key), from $sample\"\n";
  fs::permissions(script, fs::perms::owner_all);
  return script;
}

const std::string kFitted = "# Inferred by the stand-in\n" + kToon;

}  // namespace

// Another site's page can make the browser send any GET (an <img>, a script tag) and simple POSTs;
// the browser says so in Sec-Fetch-Site. Only a link that opens the page itself is answered.
TEST(LiveServerHostile, RequestsFromOtherSitesAreRefusedAndThePageIsNeverFramed) {
  TempDir dir;
  const fs::path style = dir.path / "toon.yaml";
  save(style, kToon);
  Server s({"--serve", style.string(), "--size", "32x32"});
  ASSERT_GT(s.port(), 0) << s.url();
  for (const char* site : {"cross-site", "same-site"})
    for (const char* path : {"/probe?x=3&y=3", "/state", "/state?after=0", "/frame", "/view?node=0", "/panels", "/source", "/live.js", "/fit-progress"})
      EXPECT_EQ(status_of(s, path, {{"Sec-Fetch-Site", site}}), 403) << site << " " << path;
  EXPECT_EQ(status_of(s, "/probe?x=3&y=3", {{"Sec-Fetch-Site", "same-origin"}}), 200);
  EXPECT_EQ(status_of(s, "/state", {{"Sec-Fetch-Site", "none"}}), 200);
  // A link to the page from elsewhere opens it; an image or a frame of it is refused.
  EXPECT_EQ(status_of(s, "/", {{"Sec-Fetch-Site", "cross-site"}, {"Sec-Fetch-Mode", "navigate"}, {"Sec-Fetch-Dest", "document"}}), 200);
  EXPECT_EQ(status_of(s, "/", {{"Sec-Fetch-Site", "cross-site"}, {"Sec-Fetch-Mode", "navigate"}, {"Sec-Fetch-Dest", "iframe"}}), 403);
  EXPECT_EQ(status_of(s, "/probe?x=3&y=3", {{"Sec-Fetch-Site", "cross-site"}, {"Sec-Fetch-Mode", "navigate"}, {"Sec-Fetch-Dest", "document"}}), 403);
  auto c = s.client();
  auto page = c.Get("/");
  ASSERT_TRUE(page && page->status == 200);
  EXPECT_EQ(page->get_header_value("Content-Security-Policy"), "frame-ancestors 'none'");
  EXPECT_EQ(page->get_header_value("X-Frame-Options"), "DENY");
  // A write from another site's page is refused before it is read.
  httplib::Headers cross{{"Sec-Fetch-Site", "cross-site"}};
  auto edit = c.Post("/edit", cross, color_edit(source_base(s), "#c04020"), "application/json");
  ASSERT_TRUE(edit);
  EXPECT_EQ(edit->status, 403);
  EXPECT_EQ(read_file(style), kToon);
}

// The probe evaluates one pixel: the server's peak memory does not grow by a node's image per
// node (this style's 200-odd nodes at 256x256 in double were over 100 MB).
TEST(LiveServerHostile, TheProbeCostsOnePixelsEvaluation) {
  TempDir dir;
  const fs::path style = dir.path / "many.yaml";
  std::string text = "stylc: 1\nlights: { key: { azimuth: 40, elevation: 35 } }\nlayers:\n";
  for (int i = 0; i < 32; ++i) {
    std::string e = "diffuse(key)";
    for (int k = 0; k < 6; ++k) e = "invert(multiply(" + e + ", 0." + std::to_string(10 + i * 7 + k) + "))";
    text += "  - behavior: " + e + "\n    blend: multiply\n";
  }
  save(style, text);
  Server s({"--serve", style.string(), "--mesh", "builtin:sphere", "--size", "256x256"});
  ASSERT_GT(s.port(), 0) << s.url();
  auto peak_kib = [&] {
    std::ifstream in("/proc/" + std::to_string(s.pid()) + "/status");
    for (std::string line; std::getline(in, line);)
      if (line.rfind("VmHWM:", 0) == 0) return std::stol(line.substr(6));
    return -1L;
  };
  ASSERT_EQ(frame(s).size(), 256u * 256u * 4u);
  const long before = peak_kib();
  auto c = s.client();
  auto r = c.Get("/probe?x=128&y=128&az=30&el=20");
  ASSERT_TRUE(r && r->status == 200);
  const nlohmann::json p = nlohmann::json::parse(r->body);
  EXPECT_TRUE(p["covered"].get<bool>());
  ASSERT_GE(p["nodes"].size(), 150u) << "the style is large enough for the test to mean something";
  const long grown = peak_kib() - before;
  EXPECT_LT(grown, 40 << 10) << "KiB more at the peak after one probe";
}

// Idle connections, clients that send a request a byte at a time, and more long polls than may
// wait, each more than the server's threads: a plain /state is still answered, within a few
// seconds (the server closes an idle connection after 1 s and a request not complete in 2 s).
TEST(LiveServerHostile, SlowAndIdleClientsAndLongPollsDoNotStarveOthers) {
  TempDir dir;
  const fs::path style = dir.path / "toon.yaml";
  save(style, kToon);
  Server s({"--serve", style.string(), "--size", "32x32"});
  ASSERT_GT(s.port(), 0) << s.url();
  const uint64_t v = state(s)["version"].get<uint64_t>();
  const std::string host = "Host: 127.0.0.1:" + std::to_string(s.port()) + "\r\n";
  std::vector<int> polls, idle, slow;
  for (int i = 0; i < 12; ++i) {
    polls.push_back(connect_to(s.port()));
    send_text(polls.back(), "GET /state?after=" + std::to_string(v) + " HTTP/1.1\r\n" + host + "\r\n");
  }
  for (int i = 0; i < 40; ++i) idle.push_back(connect_to(s.port()));
  for (int i = 0; i < 8; ++i) {
    slow.push_back(connect_to(s.port()));
    send_text(slow.back(), "GET /state HTTP/1.1\r\n" + host);
  }
  // The slow ones: a byte of a header every 200 ms, for at most 12 s.
  std::atomic<bool> done{false};
  std::thread trickle([&] {
    for (int t = 0; t < 60 && !done; ++t) {
      for (int fd : slow) send_text(fd, "x");
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
    }
  });
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  httplib::Client c("127.0.0.1", s.port());
  c.set_connection_timeout(8);
  c.set_read_timeout(8);
  auto r = c.Get("/state");
  done = true;
  trickle.join();
  ASSERT_TRUE(r) << "no answer to /state within 8 s";
  EXPECT_EQ(r->status, 200);
  // At most 8 long polls wait; the others were told to come back.
  int refused = 0;
  for (int fd : polls) refused += received(fd, 100).rfind("HTTP/1.1 503", 0) == 0;
  EXPECT_GE(refused, 4);
  for (const auto* fds : {&polls, &idle, &slow})
    for (int fd : *fds) close(fd);
}

// An editor saving in a loop while the page edits: every save is still in the file when the
// editor comes to save the next one (a page edit is written only on the text it was made on).
TEST(LiveServerHostile, AnEditorsSaveIsNeverLostToAPageEdit) {
  TempDir dir;
  const fs::path style = dir.path / "toon.yaml";
  save(style, "# save 0\n" + kToon);
  Server s({"--serve", style.string(), "--size", "16x16"});
  ASSERT_GT(s.port(), 0) << s.url();
  std::atomic<bool> editing{true};
  int written = 0, conflicts = 0, lost = 0;
  std::thread page([&] {
    for (int k = 0; editing && k < 2000; ++k) {
      const std::string base = source_base(s);
      if (base.empty()) continue;
      const int status = post(s, "/edit", color_edit(base, k % 2 ? "#c04020" : "#2040c0")).first;
      written += status == 200;
      conflicts += status == 409;
    }
  });
  // The file as the editor finds it: the page's write moves it aside for a few microseconds.
  auto current = [&] {
    for (int i = 0; i < 100; ++i) {
      std::ifstream in(style, std::ios::binary);
      if (in) return std::string(std::istreambuf_iterator<char>(in), {});
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    return std::string();
  };
  for (int k = 1; k <= 150; ++k) {
    lost += current().find("# save " + std::to_string(k - 1) + "\n") == std::string::npos;
    save(style, "# save " + std::to_string(k) + "\n" + kToon);
    std::this_thread::sleep_for(std::chrono::milliseconds(3));
  }
  editing = false;
  page.join();
  EXPECT_EQ(lost, 0) << "saves lost of 150; page edits written " << written << ", refused " << conflicts;
  EXPECT_GT(written + conflicts, 20);
}

// The page's writes keep a 0600 file 0600, and refuse a file with another hard link (a new file
// would split them); the file and its link stay as they were.
TEST(LiveServerHostile, EditsKeepTheModeAndRefuseAFileWithSeveralLinks) {
  TempDir dir;
  const fs::path style = dir.path / "toon.yaml";
  save(style, kToon);
  fs::permissions(style, fs::perms::owner_read | fs::perms::owner_write);
  Server s({"--serve", style.string(), "--size", "16x16"});
  ASSERT_GT(s.port(), 0) << s.url();
  auto [status, body] = post(s, "/edit", color_edit(source_base(s), "#c04020"));
  ASSERT_EQ(status, 200) << body;
  EXPECT_NE(read_file(style).find("#c04020"), std::string::npos);
  struct stat st {};
  ASSERT_EQ(stat(style.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 07777, 0600u);
  const std::string kept = read_file(style);
  fs::create_hard_link(style, dir.path / "other-name.yaml");
  std::tie(status, body) = post(s, "/edit", color_edit(source_base(s), "#2040c0"));
  EXPECT_EQ(status, 400);
  EXPECT_NE(body.find("toon.yaml has 2 hard links: the page does not write it"), std::string::npos) << body;
  EXPECT_EQ(read_file(style), kept);
  EXPECT_EQ(fs::hard_link_count(style), 2u);
}

// A fit keeps the old text under a name no file has (an editor's toon.yaml~ stays), keeps the
// mode, and shows the page no path of its temporary folder; a fit on a text the file no longer
// holds is refused before stylfit runs.
TEST(LiveServerHostile, AFitKeepsEveryBackupAndNamesNoTemporaryPath) {
  TempDir dir;
  const fs::path style = dir.path / "toon.yaml";
  save(style, kToon);
  fs::permissions(style, fs::perms::owner_read | fs::perms::owner_write);
  save(dir.path / "toon.yaml~", "the editor's backup\n");
  const fs::path tmp = dir.path / "tmp";
  fs::create_directory(tmp);
  Server s({"--serve", style.string(), "--size", "16x16"},
           {"STYLRUN_STYLFIT=" + fake_stylfit(dir.path, kFitted).string(), "TMPDIR=" + tmp.string()});
  ASSERT_GT(s.port(), 0) << s.url();
  const std::string painting(16 * 16 * 4, '\xff');
  auto [status, body] = post(s, "/fit?az=30&el=20&base=" + source_base(s), painting, "application/octet-stream");
  ASSERT_EQ(status, 200) << body;
  const nlohmann::json answer = nlohmann::json::parse(body);
  EXPECT_EQ(answer["backup"], "toon.yaml.~1~");
  EXPECT_EQ(read_file(dir.path / "toon.yaml~"), "the editor's backup\n");
  EXPECT_EQ(read_file(dir.path / "toon.yaml.~1~"), kToon);
  EXPECT_EQ(read_file(style), kFitted);
  struct stat st {};
  ASSERT_EQ(stat(style.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 07777, 0600u);
  const std::string report = answer["report"].get<std::string>() + answer["summary"].dump();
  EXPECT_EQ(report.find(tmp.string()), std::string::npos) << report;
  EXPECT_EQ(report.find("stylrun-fit-"), std::string::npos) << report;
  EXPECT_NE(report.find("the page's view=the page's strokes into toon.yaml"), std::string::npos) << report;
  // Again: the next number.
  std::tie(status, body) = post(s, "/fit?az=30&el=20&base=" + source_base(s), painting, "application/octet-stream");
  ASSERT_EQ(status, 200) << body;
  EXPECT_EQ(nlohmann::json::parse(body)["backup"], "toon.yaml.~2~");
  EXPECT_EQ(read_file(dir.path / "toon.yaml.~2~"), kFitted);
  // A stale base: 409, and stylfit did not run (it ran twice, above).
  std::tie(status, body) = post(s, "/fit?az=30&el=20&base=0123456789abcdef", painting, "application/octet-stream");
  EXPECT_EQ(status, 409);
  EXPECT_NE(body.find("changed since the page read it"), std::string::npos) << body;
  EXPECT_EQ(read_file(dir.path / "ran"), "run\nrun\n");
  EXPECT_TRUE(fs::is_empty(tmp));
}

// While stylfit runs, GET /fit-progress says its stage as its --progress lines give it (the page
// polls it); those lines are not in the answer's error, stylfit's message is.
TEST(LiveServerHostile, AFitsProgressIsShownWhileItRuns) {
  TempDir dir;
  const fs::path style = dir.path / "toon.yaml";
  save(style, kToon);
  const fs::path seen = dir.path / "seen";
  const std::string progress_then_wait =
      "[ -n \"$progress\" ] || { echo 'stylfit: error: no --progress' >&2; exit 2; }\n"
      "echo 'stylfit: layer 1: screening candidates and blends (350), at 0.2 s' >&2\n"
      "i=0; while [ ! -e '" + seen.string() + "' ] && [ $i -lt 200 ]; do sleep 0.05; i=$((i+1)); done\n"
      "echo \"${sample#*=}: error: no painted pixel lies on the mesh\" >&2; exit 1\n";
  Server s({"--serve", style.string(), "--size", "16x16"},
           {"STYLRUN_STYLFIT=" + fake_stylfit(dir.path, kFitted, progress_then_wait).string()});
  ASSERT_GT(s.port(), 0) << s.url();
  auto progress = [&] { return nlohmann::json::parse(s.client().Get("/fit-progress")->body); };
  EXPECT_EQ(progress(), nlohmann::json({{"running", false}, {"stage", ""}}));
  const std::string base = source_base(s);
  std::pair<int, std::string> answer;
  std::thread fit([&] { answer = post(s, "/fit?az=30&el=20&base=" + base, std::string(16 * 16 * 4, '\xff'), "application/octet-stream"); });
  nlohmann::json p;
  for (int i = 0; i < 200 && (p = progress())["stage"] != "layer 1: screening candidates and blends (350), at 0.2 s"; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(25));
  save(seen, "");
  fit.join();
  EXPECT_EQ(p, nlohmann::json({{"running", true}, {"stage", "layer 1: screening candidates and blends (350), at 0.2 s"}}));
  EXPECT_EQ(answer.first, 400) << answer.second;
  EXPECT_EQ(nlohmann::json::parse(answer.second)["error"], "the page's strokes: error: no painted pixel lies on the mesh");
  EXPECT_EQ(progress(), nlohmann::json({{"running", false}, {"stage", ""}}));
  EXPECT_EQ(read_file(style), kToon);
}

// SIGTERM while stylfit runs: the server ends by it, and leaves neither stylfit, nor what stylfit
// started, nor the fit's temporary folder.
TEST(LiveServerHostile, AStopDuringAFitLeavesNoProcessAndNoFolder) {
  TempDir dir;
  const fs::path style = dir.path / "toon.yaml";
  save(style, kToon);
  const fs::path tmp = dir.path / "tmp";
  fs::create_directory(tmp);
  const fs::path pids = dir.path / "pids";
  // The stand-in records its own id and that of a child it starts, then waits for the child.
  const std::string wait_forever = "sleep 60 & echo $$ $! > '" + pids.string() + ".tmp'; mv '" + pids.string() + ".tmp' '" +
                                   pids.string() + "'; wait\n";
  Server s({"--serve", style.string(), "--size", "16x16"},
           {"STYLRUN_STYLFIT=" + fake_stylfit(dir.path, kFitted, wait_forever).string(), "TMPDIR=" + tmp.string()});
  ASSERT_GT(s.port(), 0) << s.url();
  const std::string base = source_base(s);
  std::thread fit([&] { post(s, "/fit?az=30&el=20&base=" + base, std::string(16 * 16 * 4, '\xff'), "application/octet-stream"); });
  for (int i = 0; i < 200 && !fs::exists(pids); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  ASSERT_TRUE(fs::exists(pids)) << "the stand-in for stylfit did not start";
  EXPECT_FALSE(fs::is_empty(tmp)) << "the fit's folder";
  pid_t fitter = 0, child = 0;
  std::ifstream(pids) >> fitter >> child;
  ASSERT_GT(fitter, 0);
  ASSERT_GT(child, 0);
  const int status = s.terminate();
  fit.join();
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGTERM) << status;
  // Gone, or a zombie waiting for init to reap it.
  auto alive = [](pid_t p) {
    std::ifstream stat_file("/proc/" + std::to_string(p) + "/stat");
    std::string pid, name, state;
    return stat_file >> pid >> name >> state && state != "Z";
  };
  for (int i = 0; i < 40 && (alive(fitter) || alive(child)); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  EXPECT_FALSE(alive(fitter)) << "stylfit's stand-in " << fitter;
  EXPECT_FALSE(alive(child)) << "the child it started " << child;
  if (alive(child)) kill(child, SIGKILL);
  if (alive(fitter)) kill(fitter, SIGKILL);
  EXPECT_TRUE(fs::is_empty(tmp)) << fs::directory_iterator(tmp)->path();
  EXPECT_EQ(read_file(style), kToon);
}

// One byte of Latin-1 in the file: /state carries the compiler's located diagnostic (the byte as
// U+FFFD in the excerpt), the last good image stays, and no route answers 500.
TEST(LiveServerHostile, TextThatIsNotUtf8IsALocatedDiagnostic) {
  ServedStyle served(kToon, {"--size", "16x16"});
  const fs::path& style = served.style;
  const Server& s = served.server;
  const nlohmann::json first = state(s);
  ASSERT_FALSE(first.is_null()) << s.url();
  save(style, "# caf\xe9\n" + kToon);
  const nlohmann::json bad = next_state(s, first["version"].get<uint64_t>());
  ASSERT_FALSE(bad.is_null()) << "/state did not answer";
  EXPECT_FALSE(bad["ok"].get<bool>());
  EXPECT_TRUE(bad["good"].get<bool>());
  const std::string diag = bad["diagnostics"].get<std::string>();
  EXPECT_NE(diag.find("toon.yaml:1:6: error:"), std::string::npos) << diag;
  EXPECT_NE(diag.find("UTF-8"), std::string::npos) << diag;
  EXPECT_NE(diag.find("caf\xef\xbf\xbd"), std::string::npos) << diag;
  for (const char* path : {"/state", "/panels", "/source", "/frame", "/atlas", "/probe?x=8&y=8"}) {
    const int status = status_of(s, path);
    EXPECT_TRUE(status == 200 || status == 409 || status == 404) << path << ": " << status;
  }
}

// A compile that takes long (blurs of a large map) does not hold the watcher: /state answers
// during it and says so, a save during it is seen, and the latest text is the next version (the
// long compile's result, already stale, is never shown).
TEST(LiveServerHostile, ALongCompileDoesNotBlockTheWatcher) {
  ServedStyle served(kToon, {"--size", "16x16"});
  const fs::path& style = served.style;
  const Server& s = served.server;
  const nlohmann::json first = state(s);
  ASSERT_FALSE(first.is_null()) << s.url();
  const uint64_t v0 = first["version"].get<uint64_t>();
  // Three maps of 4096 texels, each blurred eight times (a second or more of a core).
  std::string slow = "stylc: 1\nlights: { slow: { azimuth: 40, elevation: 35 } }\nmaps:\n", layers = "layers:\n";
  for (int m = 0; m < 3; ++m) {
    slow += "  m" + std::to_string(m) + ":\n    stops: [[0, '#203050'], [0.55, '#6080c0'], [0.8, '#f0e0c0']]\n"
            "    resolution: 4096\n    paint:\n";
    for (int i = 0; i < 8; ++i) slow += "      - { tool: blur, range: [0, 1], sigma: 1 }\n";
    layers += "  - behavior: diffuse(slow)\n    color_map: m" + std::to_string(m) + "\n";
  }
  slow += layers;
  save(style, slow);
  bool seen = false;
  for (int i = 0; i < 100 && !seen; ++i) {
    const nlohmann::json st = state(s);
    ASSERT_FALSE(st.is_null());
    ASSERT_EQ(st["version"].get<uint64_t>(), v0) << "the long compile ended before the test saw it";
    seen = st["compiling"].get<bool>();
    if (!seen) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ASSERT_TRUE(seen) << "/state never said it was compiling";
  std::string fast = kToon;
  fast.replace(fast.find("#6080c0"), 7, "#c04020");
  save(style, fast);
  const nlohmann::json next = next_state(s, v0);
  ASSERT_FALSE(next.is_null());
  EXPECT_EQ(next["version"].get<uint64_t>(), v0 + 1);
  ASSERT_EQ(next["lights"].size(), 1u);
  EXPECT_EQ(next["lights"][0]["name"], "key") << "the latest text, not the long one's";
  EXPECT_FALSE(next["compiling"].get<bool>());
}
