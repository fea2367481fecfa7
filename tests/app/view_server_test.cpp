// `macromd view`'s server (app/view/): the API answers what the run directory holds (checked
// against the files read independently), refuses every way out of the run directory, survives
// malformed requests and corrupt files, follows a run that is still being written, and the
// editor validates, previews and saves only where it may. Requests are raw bytes over a socket,
// so that malformed ones can be sent too.
#include "macromd/app/view/view_server.hpp"

#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <signal.h>
#include <spawn.h>
#include <sys/select.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <thread>

#include "macromd/app/view/safe_path.hpp"
#include "macromd/io/extxyz.hpp"
#include "support/run_macromd.hpp"
#include "support/temp_dir.hpp"

extern char** environ;

namespace macromd {
namespace {

using testing::read_text;

namespace fs = std::filesystem;
using nlohmann::json;
using testing::TempDir;

struct Reply {
  int status = 0;
  std::string body;
};

// Sends `request` as it is and reads the answer until the server closes the connection.
Reply raw_request(int port, const std::string& request, int timeout_ms = 5000) {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(static_cast<std::uint16_t>(port));
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  timeval timeout{timeout_ms / 1000, (timeout_ms % 1000) * 1000};
  setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &timeout, sizeof timeout);
  Reply r;
  if (connect(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0) {
    close(fd);
    return r;
  }
  (void)!write(fd, request.data(), request.size());
  std::string all;
  char buf[65536];
  for (ssize_t got; (got = read(fd, buf, sizeof buf)) > 0;) all.append(buf, got);
  close(fd);
  if (all.rfind("HTTP/1.1 ", 0) == 0) r.status = std::atoi(all.c_str() + 9);
  const auto split = all.find("\r\n\r\n");
  if (split != std::string::npos) r.body = all.substr(split + 4);
  return r;
}

Reply get(int port, const std::string& target) {
  return raw_request(port,
                     "GET " + target + " HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: close\r\n\r\n");
}

Reply post(int port, const std::string& target, const std::string& body, bool marked = true) {
  return raw_request(
      port, "POST " + target + " HTTP/1.1\r\nHost: 127.0.0.1\r\n" +
                (marked ? "X-Macromd: 1\r\n" : "") +
                "Content-Type: text/plain\r\nContent-Length: " + std::to_string(body.size()) +
                "\r\nConnection: close\r\n\r\n" + body);
}

// A BinaryPacket: header and the raw bytes of each array.
struct Packet {
  json header;
  std::map<std::string, std::string> arrays;
  template <typename T>
  std::vector<T> as(const std::string& name) const {
    const std::string& bytes = arrays.at(name);
    std::vector<T> out(bytes.size() / sizeof(T));
    std::memcpy(out.data(), bytes.data(), bytes.size());
    return out;
  }
};

Packet parse_packet(const std::string& body) {
  Packet p;
  std::uint32_t length = 0;
  std::memcpy(&length, body.data(), 4);
  p.header = json::parse(body.substr(4, length));
  const std::size_t start = (4 + length + 7) / 8 * 8;
  const std::map<std::string, std::size_t> size = {{"f32", 4}, {"u32", 4}, {"u16", 2}};
  for (const json& a : p.header["arrays"]) {
    const std::size_t bytes = a["count"].get<std::size_t>() * size.at(a["type"]);
    p.arrays[a["name"]] = body.substr(start + a["offset"].get<std::size_t>(), bytes);
  }
  return p;
}

// A child process whose standard output and error are read through a pipe; killed (by its pid)
// when it goes out of scope.
class Child {
 public:
  explicit Child(std::vector<std::string> args) {
    int fds[2];
    if (pipe(fds) != 0) return;
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, fds[1], 1);
    posix_spawn_file_actions_adddup2(&actions, fds[1], 2);
    posix_spawn_file_actions_addclose(&actions, fds[0]);
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    if (posix_spawnp(&pid_, argv[0], &actions, nullptr, argv.data(), environ) != 0) pid_ = -1;
    posix_spawn_file_actions_destroy(&actions);
    close(fds[1]);
    out_ = fds[0];
  }
  ~Child() {
    if (pid_ > 0) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
    if (out_ >= 0) close(out_);
  }
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;

  // What it printed until `pattern` matched (or `seconds` passed, or it closed its output).
  std::string wait_for(const std::regex& pattern, int seconds = 20) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(seconds);
    while (!std::regex_search(text_, pattern) && std::chrono::steady_clock::now() < deadline) {
      timeval timeout{0, 100000};
      fd_set set;
      FD_ZERO(&set);
      FD_SET(out_, &set);
      if (select(out_ + 1, &set, nullptr, nullptr, &timeout) <= 0) continue;
      char buf[4096];
      const ssize_t got = read(out_, buf, sizeof buf);
      if (got <= 0) break;
      text_.append(buf, static_cast<std::size_t>(got));
    }
    return text_;
  }
  [[nodiscard]] pid_t pid() const { return pid_; }

 private:
  pid_t pid_ = -1;
  int out_ = -1;
  std::string text_;
};

class ViewServerTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    root_ = new fs::path(fs::temp_directory_path() / fmt::format("macromd_view_test_{}", getpid()));
    fs::create_directories(*root_);
    const testing::Result r =
        testing::run_macromd(fmt::format("run {}/app/data/view/small-run.toml --out {} --quiet",
                                         MACROMD_TEST_DATA "/..", (*root_ / "run").string()));
    ASSERT_EQ(r.status, 0) << r.output;
  }
  static void TearDownTestSuite() {
    std::error_code ec;
    fs::remove_all(*root_, ec);
    delete root_;
  }
  static fs::path run() { return *root_ / "run"; }

  static std::unique_ptr<view::ViewServer> serve(const fs::path& target,
                                                 bool require_token = false) {
    view::ViewOptions o;
    o.target = target.string();
    o.port = 0;
    o.require_token = require_token;
    o.assets = *root_ / "no-assets";
    o.binary = MACROMD_BINARY;  // "run" starts the real binary, not this test
    auto server = std::make_unique<view::ViewServer>(o);
    server->serve_in_background();
    return server;
  }

  static fs::path* root_;
};

fs::path* ViewServerTest::root_ = nullptr;

TEST_F(ViewServerTest, MetadataDescribesTheResolvedScenario) {
  auto server = serve(run());
  const Reply r = get(server->port(), "/api/meta");
  ASSERT_EQ(r.status, 200) << r.body;
  const json j = json::parse(r.body);
  EXPECT_EQ(j["mode"], "run");
  const json& s = j["run"]["scenario"];
  EXPECT_EQ(s["dimension"], 2);
  EXPECT_EQ(s["box"]["hi"][0], 33.6);
  ASSERT_EQ(s["species"].size(), 2u);
  EXPECT_EQ(s["species"][1]["name"], "steel");
  ASSERT_EQ(s["bodies"].size(), 2u);
  EXPECT_EQ(s["bodies"][1]["role"], "tool");
  ASSERT_EQ(s["walls"].size(), 1u);
  EXPECT_EQ(s["walls"][0]["velocity"], -0.5);
  EXPECT_EQ(j["run"]["manifest"]["name"], "view-small");
  EXPECT_EQ(j["run"]["trajectory"]["format"], "extxyz");
}

TEST_F(ViewServerTest, FramesAreTheTrajectorysFramesAsTypedArrays) {
  auto server = serve(run());
  const std::vector<XyzFrame> file = read_extxyz((run() / "trajectory.extxyz").string());
  const json index = json::parse(get(server->port(), "/api/frames").body);
  ASSERT_EQ(index["frames"].size(), file.size());
  ASSERT_EQ(file.size(), 7u);  // steps 0, 50, ..., 300
  EXPECT_EQ(index["frames"][6]["step"], 300);
  EXPECT_FALSE(index["live"]);

  for (const std::size_t k : {std::size_t{0}, file.size() - 1}) {
    const Reply r = get(server->port(), fmt::format("/api/frame/{}", k));
    ASSERT_EQ(r.status, 200) << r.body;
    const Packet p = parse_packet(r.body);
    const XyzFrame& x = file[k];
    ASSERT_EQ(p.header["n"], x.n);
    EXPECT_EQ(p.header["step"], std::stoll(x.info.at("Step")));
    const auto pos = p.as<float>("position");
    const auto id = p.as<std::uint32_t>("id");
    const auto species = p.as<std::uint16_t>("species");
    const auto body = p.as<std::uint16_t>("body");
    const auto pe = p.as<float>("column:potential_energy");
    const auto vy = p.as<float>("column:velocity_y");
    const XyzColumn& xpos = *x.find("pos");
    for (std::size_t i = 0; i < x.n; i += 37) {
      for (int d = 0; d < 3; ++d)
        EXPECT_EQ(pos[3 * i + d], static_cast<float>(xpos.real[3 * i + d]));
      EXPECT_EQ(id[i], x.find("id")->integer[i]);
      EXPECT_EQ(species[i], x.find("type_name")->text[i] == "steel" ? 1 : 0);
      EXPECT_EQ(body[i], x.find("group")->text[i] == "tool" ? 1 : 0);
      EXPECT_EQ(pe[i], static_cast<float>(x.find("potential_energy")->real[i]));
      EXPECT_EQ(vy[i], static_cast<float>(x.find("velo")->real[3 * i + 1]));
    }
  }
}

// The wall is drawn where the engine had it: each frame's wall position is thermo.csv's
// wall.lid.position at the same step (the lid moves only in the stage that moves tools).
TEST_F(ViewServerTest, EachFramesWallPositionIsTheEnginesFromThermo) {
  auto server = serve(run());
  const json index = json::parse(get(server->port(), "/api/frames").body);
  const json t = json::parse(get(server->port(), "/api/thermo").body);
  const auto column = [&](const std::string& name) {
    const auto& cols = t["columns"];
    return static_cast<std::size_t>(std::find(cols.begin(), cols.end(), name) - cols.begin());
  };
  const std::size_t step_col = column("step"), wall_col = column("wall.lid.position");
  ASSERT_LT(wall_col, t["columns"].size());
  int compared = 0;
  for (const json& frame : index["frames"]) {
    ASSERT_EQ(frame["walls"].size(), 1u);
    const json& steps = t["values"][step_col];
    for (std::size_t r = 0; r < steps.size(); ++r)
      if (steps[r].get<double>() == frame["step"].get<double>()) {
        EXPECT_NEAR(frame["walls"][0].get<double>(), t["values"][wall_col][r].get<double>(), 1e-9)
            << "step " << frame["step"];
        ++compared;
      }
  }
  EXPECT_EQ(compared, 4);  // steps 0, 100, 200, 300 are in both
  EXPECT_EQ(index["frames"][0]["walls"][0], 27.0);
  EXPECT_NEAR(index["frames"][6]["walls"][0].get<double>(), 26.5,
              1e-9);  // 200 steps x 0.005 x -0.5
}

// While the run writes them, new thermo rows (thermo.csv.part) and new field windows are served
// as they appear.
TEST_F(ViewServerTest, FollowsThermoRowsAndFieldWindowsAsTheyAppear) {
  TempDir dir;
  const fs::path copy = dir.path() / "run";
  fs::copy(run(), copy, fs::copy_options::recursive);
  const std::string csv = read_text(copy / "thermo.csv");
  fs::remove(copy / "thermo.csv");
  std::vector<std::size_t> ends;  // the end of the header and of each row
  for (std::size_t at = csv.find('\n'); at != std::string::npos; at = csv.find('\n', at + 1))
    ends.push_back(at + 1);
  ASSERT_EQ(ends.size(), 17u);
  const fs::path maps = copy / "fields" / "maps";
  std::vector<fs::path> windows;  // the CSV windows; the run writes other formats beside them
  for (const auto& e : fs::directory_iterator(maps))
    if (e.path().extension() == ".csv") windows.push_back(e.path());
  std::sort(windows.begin(), windows.end());
  ASSERT_EQ(windows.size(), 6u);
  const fs::path held = dir.path() / "held";
  fs::create_directories(held);
  for (std::size_t k = 2; k < windows.size(); ++k)
    fs::rename(windows[k], held / windows[k].filename());

  auto server = serve(copy);
  const int port = server->port();
  for (const std::size_t rows : {std::size_t{3}, std::size_t{9}, std::size_t{16}}) {
    std::ofstream(copy / "thermo.csv.part", std::ios::binary | std::ios::trunc)
        << csv.substr(0, ends[rows]) << "320,1.6,45";  // and a row still being written
    const json t = json::parse(get(port, "/api/thermo").body);
    EXPECT_EQ(t["values"][0].size(), rows) << t.dump().substr(0, 300);
    EXPECT_FALSE(t.contains("error")) << t["error"];  // a row being written is not an error
  }
  EXPECT_EQ(json::parse(get(port, "/api/fields").body)["outputs"]["maps"].size(), 2u);
  for (std::size_t k = 2; k < windows.size(); ++k) {
    fs::rename(held / windows[k].filename(), windows[k]);
    const json f = json::parse(get(port, "/api/fields").body);
    ASSERT_EQ(f["outputs"]["maps"].size(), k + 1);
    const std::int64_t newest = f["outputs"]["maps"][k]["step"];
    EXPECT_EQ(get(port, fmt::format("/api/field/maps/{}", newest)).status, 200);
  }
}

// A browser offers brotli; the JSON answers go uncompressed all the same (cpp-httplib's brotli
// at its slowest quality would cost the server seconds for a long run's thermo, view_server.cpp).
TEST_F(ViewServerTest, JsonIsNotCompressedWhenABrowserOffersBrotli) {
  auto server = serve(run());
  const Reply r = raw_request(server->port(),
                              "GET /api/thermo HTTP/1.1\r\nHost: 127.0.0.1\r\n"
                              "Accept-Encoding: gzip, deflate, br\r\nConnection: close\r\n\r\n");
  ASSERT_EQ(r.status, 200);
  EXPECT_NO_THROW((void)json::parse(r.body));
}

TEST_F(ViewServerTest, ThermoHasEveryColumnAndTheStageBoundaries) {
  auto server = serve(run());
  const json t = json::parse(get(server->port(), "/api/thermo").body);
  const std::string csv = read_text(run() / "thermo.csv");
  const std::string header = csv.substr(0, csv.find('\n'));
  ASSERT_EQ(t["columns"].size(),
            static_cast<std::size_t>(std::count(header.begin(), header.end(), ',') + 1));
  EXPECT_EQ(t["columns"][1], "time");
  EXPECT_EQ(t["values"][0].size(), 16u);  // steps 0, 20, ..., 300
  EXPECT_EQ(t["values"][1][15], 1.5);
  ASSERT_EQ(t["stages"].size(), 2u);
  EXPECT_EQ(t["stages"][1]["step"], 100);
  EXPECT_DOUBLE_EQ(t["stages"][1]["time"].get<double>(), 0.5);
}

TEST_F(ViewServerTest, FieldWindowsAreTheCsvWindows) {
  auto server = serve(run());
  const json f = json::parse(get(server->port(), "/api/fields").body);
  ASSERT_TRUE(f["outputs"].contains("maps")) << f.dump();
  const json& windows = f["outputs"]["maps"];
  ASSERT_EQ(windows.size(), 6u);  // every 10 steps x 5 samples over 300 steps
  const std::int64_t step = windows[5]["step"];
  const Reply r = get(server->port(), fmt::format("/api/field/maps/{}", step));
  ASSERT_EQ(r.status, 200) << r.body;
  const Packet p = parse_packet(r.body);
  const int cells = p.header["cells"][0].get<int>() * p.header["cells"][1].get<int>();
  EXPECT_EQ(p.as<float>("number_density").size(), static_cast<std::size_t>(cells));
  EXPECT_EQ(get(server->port(), "/api/field/maps/7").status, 404);
  EXPECT_EQ(get(server->port(), "/api/field/..%2f..%2fetc/300").status, 404);
}

TEST_F(ViewServerTest, RefusesEveryPathOutOfTheRunDirectory) {
  TempDir outside;
  std::ofstream(outside.file("secret.txt")) << "secret-content\n";
  const fs::path run_copy = outside.path() / "run";
  fs::copy(run(), run_copy, fs::copy_options::recursive);
  fs::create_symlink(outside.file("secret.txt"), run_copy / "link-out.txt");
  fs::create_symlink(outside.path(), run_copy / "dir-out");
  fs::create_directories(outside.path() / "run2");
  std::ofstream(outside.file("run2/x.txt")) << "secret-content\n";
  auto server = serve(run_copy);
  const int port = server->port();

  EXPECT_EQ(get(port, "/files/thermo.csv").status, 200);
  EXPECT_EQ(get(port, "/files/fields/maps.pvd").status, 200);
  for (const std::string& target : std::vector<std::string>{
           "/files/../secret.txt",
           "/files/..%2fsecret.txt",
           "/files/%2e%2e/secret.txt",
           "/files/%2E%2E%2Fsecret.txt",
           "/files/%252e%252e%252fsecret.txt",
           "/files/..%252fsecret.txt",
           "/files//etc/passwd",
           "/files/%2fetc%2fpasswd",
           "/files/link-out.txt",
           "/files/dir-out/secret.txt",
           "/files/./thermo.csv",
           "/files/fields/../../secret.txt",
           "/files/..\\secret.txt",
           "/files/%00thermo.csv",
           "/files/../run2/x.txt",
           "/files/../../../../../../etc/passwd",
           "/../../../../etc/passwd",
           "/assets/../../secret.txt",
           "/assets/%2e%2e%2fsecret.txt",
           "/files/" + std::string(outside.file("secret.txt")).substr(1) + "/../x"}) {
    SCOPED_TRACE(target);
    const Reply r = get(port, target);
    EXPECT_TRUE(r.status == 403 || r.status == 404 || r.status == 400) << r.status;
    EXPECT_EQ(r.body.find("secret-content"), std::string::npos);
    EXPECT_EQ(r.body.find("root:"), std::string::npos);
  }
  EXPECT_EQ(get(port, "/files/link-out.txt").status, 403);
  EXPECT_EQ(get(port, "/files/no-such-file").status, 404);
}

TEST_F(ViewServerTest, ResolveInsideDecidesByCanonicalPath) {
  TempDir dir;
  fs::create_directories(dir.path() / "a");
  std::ofstream(dir.file("a/f.txt")) << "x";
  const fs::path root = fs::canonical(dir.path() / "a");
  EXPECT_EQ(view::resolve_inside(root, "f.txt").verdict, view::PathVerdict::kInside);
  EXPECT_EQ(view::resolve_inside(root, "g.txt").verdict, view::PathVerdict::kNotFound);
  for (const char* bad :
       {"", "/f.txt", "../a/f.txt", "./f.txt", "x//f.txt", "%2e%2e/f.txt", "a\\f.txt", "f.txt/.."})
    EXPECT_EQ(view::resolve_inside(root, bad).verdict, view::PathVerdict::kForbidden) << bad;
  fs::create_symlink(root / "f.txt", root / "in-link");
  EXPECT_EQ(view::resolve_inside(root, "in-link").verdict, view::PathVerdict::kInside);
}

TEST_F(ViewServerTest, MalformedRequestsAreAnsweredAndTheServerGoesOn) {
  auto server = serve(run());
  const int port = server->port();
  for (const std::string& request :
       {std::string("garbage\r\n\r\n"), std::string("GET\r\n\r\n"),
        std::string("GET /api/meta HTTP/9.9\r\n\r\n"), std::string("\x00\x01\x02\xff\r\n\r\n", 8),
        "GET /" + std::string(20000, 'a') + " HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n",
        std::string("GET /api/meta HTTP/1.1\r\nHost: 127.0.0.1\r\nX: ") + std::string(100000, 'b') +
            "\r\n\r\n",
        std::string("POST /api/validate HTTP/1.1\r\nHost: 127.0.0.1\r\nX-Macromd: 1\r\n"
                    "Content-Length: 999999999999\r\n\r\nabc"),
        std::string("GET /api/meta HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Length: -5\r\n\r\n")})
    (void)raw_request(port, request, /*timeout_ms=*/300);  // some wait for more bytes
  for (const char* target : {"/api/frame/abc", "/api/frame/-1", "/api/frame/99999999",
                             "/api/frame/1e3", "/api/frame/99999999999999999999999",
                             "/api/field/maps/abc", "/api/nothing", "/api/scenario"}) {
    const Reply r = get(port, target);
    EXPECT_GE(r.status, 400) << target;
    EXPECT_LT(r.status, 500) << target;
    EXPECT_NO_THROW((void)json::parse(r.body)) << target << ": " << r.body;
  }
  EXPECT_EQ(post(port, "/api/validate", "x", false).status, 403);  // no X-Macromd header
  EXPECT_EQ(raw_request(port,
                        "GET /api/meta HTTP/1.1\r\nHost: evil.example:80\r\n"
                        "Connection: close\r\n\r\n")
                .status,
            403);
  EXPECT_EQ(get(port, "/api/meta").status, 200);
}

TEST_F(ViewServerTest, CorruptAndTruncatedTrajectoriesGiveErrorsNotCrashes) {
  TempDir dir;
  const fs::path copy = dir.path() / "run";
  fs::copy(run(), copy, fs::copy_options::recursive);
  const fs::path traj = copy / "trajectory.extxyz";
  std::string text = read_text(traj);
  // Frame 2's first atom line gets a word where its x coordinate should be; the file is cut
  // inside the last frame.
  const std::size_t frame_len = text.size() / 7;
  std::size_t frame2 = 0;
  for (int k = 0; k < 2; ++k) {
    const std::size_t n = std::stoul(text.substr(frame2, text.find('\n', frame2) - frame2));
    for (std::size_t l = 0; l < n + 2; ++l) frame2 = text.find('\n', frame2) + 1;
  }
  const std::size_t atom = text.find('\n', text.find('\n', frame2) + 1) + 1;  // first atom line
  const std::size_t x = text.find(' ', text.find(' ', atom) + 1) + 1;  // species, type_name, x
  text.replace(x, text.find(' ', x) - x, "oops");
  text.resize(text.size() - frame_len / 2);
  std::ofstream(traj, std::ios::binary | std::ios::trunc) << text;
  // thermo.csv cut in the middle of a row.
  std::string thermo = read_text(copy / "thermo.csv");
  thermo.resize(thermo.size() - 7);
  std::ofstream(copy / "thermo.csv", std::ios::binary | std::ios::trunc) << thermo;
  // A field window with a ragged row.
  for (const auto& e : fs::directory_iterator(copy / "fields" / "maps"))
    if (e.path().extension() == ".csv") std::ofstream(e.path(), std::ios::app) << "1,2,3\n";

  auto server = serve(copy);
  const int port = server->port();
  const json index = json::parse(get(port, "/api/frames").body);
  EXPECT_EQ(index["frames"].size(), 6u);  // the cut last frame is not listed
  EXPECT_EQ(get(port, "/api/frame/0").status, 200);
  const Reply bad = get(port, "/api/frame/2");
  EXPECT_EQ(bad.status, 422);
  EXPECT_NE(json::parse(bad.body)["error"].get<std::string>().find("trajectory.extxyz (frame 2):"),
            std::string::npos)
      << bad.body;
  EXPECT_EQ(get(port, "/api/frame/6").status, 404);
  const json t = json::parse(get(port, "/api/thermo").body);
  EXPECT_EQ(t["values"][0].size(), 15u);
  const json fields = json::parse(get(port, "/api/fields").body);
  const std::int64_t first = fields["outputs"]["maps"][0]["step"];
  const Reply field = get(port, fmt::format("/api/field/maps/{}", first));
  EXPECT_EQ(field.status, 422) << field.body.substr(0, 300);
  EXPECT_EQ(get(port, "/api/meta").status, 200);
}

TEST_F(ViewServerTest, FollowsATrajectoryStillBeingWritten) {
  TempDir dir;
  const fs::path copy = dir.path() / "run";
  fs::copy(run(), copy, fs::copy_options::recursive);
  const std::string text = read_text(copy / "trajectory.extxyz");
  fs::remove(copy / "trajectory.extxyz");
  const fs::path part = copy / "trajectory.extxyz.part";
  const std::size_t n = std::stoul(text.substr(0, text.find('\n')));
  std::vector<std::size_t> ends;  // end offset of each frame
  for (std::size_t at = 0; at < text.size();) {
    for (std::size_t l = 0; l < n + 2; ++l) at = text.find('\n', at) + 1;
    ends.push_back(at);
  }
  ASSERT_EQ(ends.size(), 7u);
  auto server = serve(copy);
  const int port = server->port();
  for (std::size_t written : {ends[0] / 2, ends[0], ends[2] + 10, ends[6]}) {
    std::ofstream(part, std::ios::binary | std::ios::trunc) << text.substr(0, written);
    const json index = json::parse(get(port, "/api/frames").body);
    const auto whole = static_cast<std::size_t>(
        std::upper_bound(ends.begin(), ends.end(), written) - ends.begin());
    EXPECT_EQ(index["frames"].size(), whole) << written;
    EXPECT_EQ(index["file"], "trajectory.extxyz.part");
  }
  // The run finishes: the .part is renamed and the frames stay.
  fs::rename(part, copy / "trajectory.extxyz");
  const json index = json::parse(get(port, "/api/frames").body);
  EXPECT_EQ(index["frames"].size(), 7u);
  EXPECT_EQ(get(port, "/api/frame/6").status, 200);
}

TEST_F(ViewServerTest, AServerBeyondLoopbackNeedsItsToken) {
  auto server = serve(run(), /*require_token=*/true);
  ASSERT_EQ(server->token().size(), 32u);
  EXPECT_NE(server->url().find("?token=" + server->token()), std::string::npos);
  EXPECT_EQ(get(server->port(), "/api/meta").status, 403);
  EXPECT_EQ(get(server->port(), "/api/meta?token=wrong").status, 403);
  EXPECT_EQ(get(server->port(), "/?token=" + server->token()).status, 200);
  EXPECT_EQ(get(server->port(), "/api/meta?token=" + server->token()).status, 200);
  EXPECT_FALSE(view::is_loopback_host("0.0.0.0"));
  EXPECT_TRUE(view::is_loopback_host("127.0.0.1"));
}

TEST_F(ViewServerTest, EditorValidatesLikeCheckAndSavesOnlyBesideTheOriginal) {
  TempDir dir;
  const fs::path folder = dir.path() / "scenarios";
  fs::create_directories(folder);
  const fs::path file = folder / "small.toml";
  fs::copy_file(fs::path(MACROMD_TEST_DATA) / "data/view/small-run.toml", file);
  std::ofstream(folder / "other.toml") << "# not the editor's\n";
  const std::string text = read_text(file);
  auto server = serve(file);
  const int port = server->port();

  const json opened = json::parse(get(port, "/api/scenario").body);
  EXPECT_EQ(opened["text"], text);
  EXPECT_EQ(json::parse(post(port, "/api/validate", text).body)["ok"], true);

  // An unknown key on line 9: the same message as macromd check, at its line and column.
  std::string broken = text;
  const std::size_t line9 = [&] {
    std::size_t at = 0;
    for (int l = 1; l < 9; ++l) at = broken.find('\n', at) + 1;
    return at;
  }();
  broken.insert(line9, "timestpe = 0.01\n");
  const json v = json::parse(post(port, "/api/validate", broken).body);
  ASSERT_EQ(v["ok"], false);
  EXPECT_EQ(v["errors"][0]["line"], 9);
  EXPECT_EQ(v["errors"][0]["column"], 1);
  std::ofstream(dir.file("broken.toml")) << broken;
  const testing::Result check = testing::run_macromd("check " + dir.file("broken.toml"));
  EXPECT_EQ(check.status, 2);
  EXPECT_NE(check.output.find(v["errors"][0]["message"].get<std::string>()), std::string::npos)
      << check.output;

  const Reply preview = post(port, "/api/preview", text);
  ASSERT_EQ(preview.status, 200);
  const Packet p = parse_packet(preview.body);
  std::size_t total = 0;
  for (const json& b : p.header["bodies"]) total += b["particles"].get<std::size_t>();
  EXPECT_EQ(p.header["n"], total);
  const testing::Result init =
      testing::run_macromd("init " + file.string() + " --out " + dir.file("init.extxyz"));
  EXPECT_NE(init.output.find(fmt::format("wrote {} particles", total)), std::string::npos)
      << init.output;

  for (const char* name : {"../escape.toml", "%2e%2e%2fescape.toml", "/tmp/escape.toml",
                           "other.toml", "sub/x.toml", "x.txt", ".hidden.toml"})
    EXPECT_EQ(post(port, std::string("/api/save?name=") + name, "x").status, 422) << name;
  EXPECT_FALSE(fs::exists(dir.path() / "escape.toml"));
  EXPECT_EQ(read_text(folder / "other.toml"), "# not the editor's\n");
  EXPECT_EQ(post(port, "/api/save?name=small-edited.toml", broken).status, 200);
  EXPECT_EQ(read_text(folder / "small-edited.toml"), broken);
  EXPECT_EQ(post(port, "/api/save?name=small.toml", text + "# edited\n").status, 200);
  EXPECT_EQ(read_text(file), text + "# edited\n");
}

TEST_F(ViewServerTest, H5mdTrajectoryFramesAreTheSameRunsExtxyzFrames) {
  // The same scenario with an H5MD trajectory only: the run is deterministic, so its frames are
  // the extended XYZ frames of the suite's run, read independently.
  TempDir dir;
  std::string scenario = read_text(fs::path(MACROMD_TEST_DATA) / "data/view/small-run.toml");
  const std::string extxyz = "format = \"extxyz\"";
  scenario.replace(scenario.find(extxyz), extxyz.size(), "format = \"h5md\"");
  std::ofstream(dir.file("h5md.toml")) << scenario;
  const testing::Result r = testing::run_macromd(
      fmt::format("run {} --out {} --quiet", dir.file("h5md.toml"), dir.file("run")));
  ASSERT_EQ(r.status, 0) << r.output;
  auto server = serve(dir.path() / "run");
  const int port = server->port();
  EXPECT_EQ(json::parse(get(port, "/api/meta").body)["run"]["trajectory"]["format"], "h5md");
  const std::vector<XyzFrame> file = read_extxyz((run() / "trajectory.extxyz").string());
  const json index = json::parse(get(port, "/api/frames").body);
  ASSERT_EQ(index["frames"].size(), file.size()) << index.dump();
  EXPECT_EQ(index["file"], "trajectory.h5");
  for (const std::size_t k : {std::size_t{0}, std::size_t{3}, file.size() - 1}) {
    const XyzFrame& x = file[k];
    EXPECT_EQ(index["frames"][k]["step"], std::stoll(x.info.at("Step")));
    const Reply reply = get(port, fmt::format("/api/frame/{}", k));
    ASSERT_EQ(reply.status, 200) << reply.body;
    const Packet p = parse_packet(reply.body);
    ASSERT_EQ(p.header["n"], x.n);
    const auto pos = p.as<float>("position");
    const auto id = p.as<std::uint32_t>("id");
    const auto species = p.as<std::uint16_t>("species");
    const auto body = p.as<std::uint16_t>("body");
    const auto pe = p.as<float>("column:potential_energy");
    const auto vy = p.as<float>("column:velocity_y");
    const XyzColumn& xpos = *x.find("pos");
    for (std::size_t i = 0; i < x.n; ++i) {
      for (int d = 0; d < 2; ++d)
        ASSERT_EQ(pos[3 * i + d], static_cast<float>(xpos.real[3 * i + d])) << i;
      ASSERT_EQ(pos[3 * i + 2], 0.0f);
      ASSERT_EQ(id[i], x.find("id")->integer[i]);
      ASSERT_EQ(species[i], x.find("type_name")->text[i] == "steel" ? 1 : 0);
      ASSERT_EQ(body[i], x.find("group")->text[i] == "tool" ? 1 : 0);
      ASSERT_EQ(pe[i], static_cast<float>(x.find("potential_energy")->real[i]));
      ASSERT_EQ(vy[i], static_cast<float>(x.find("velo")->real[3 * i + 1]));
    }
  }
  EXPECT_EQ(get(port, fmt::format("/api/frame/{}", file.size())).status, 404);

  // A damaged file (its tail cut off) is an error in the page, not a crash.
  const fs::path h5 = dir.path() / "run" / "trajectory.h5";
  fs::resize_file(h5, fs::file_size(h5) / 2);
  const json broken = json::parse(get(port, "/api/frames").body);
  ASSERT_TRUE(broken.contains("error")) << broken.dump();
  EXPECT_NE(broken["error"].get<std::string>().find("trajectory.h5"), std::string::npos);
  EXPECT_EQ(get(port, "/api/meta").status, 200);
  // Not HDF5 at all.
  std::ofstream(h5, std::ios::trunc) << "not an HDF5 file\n";
  const json garbage = json::parse(get(port, "/api/frames").body);
  EXPECT_NE(garbage.value("error", "").find("cannot open it as an HDF5 file"), std::string::npos)
      << garbage.dump();
}

TEST_F(ViewServerTest, AnH5mdFileARunIsWritingIsAnErrorThatSaysWhy) {
  TempDir dir;
  std::string scenario = read_text(fs::path(MACROMD_TEST_DATA) / "data/view/small-run.toml");
  const std::string extxyz = "format = \"extxyz\"";
  scenario.replace(scenario.find(extxyz), extxyz.size(), "format = \"h5md\"");
  std::ofstream(dir.file("h5md.toml")) << scenario;
  ASSERT_EQ(testing::run_macromd(
                fmt::format("run {} --out {} --quiet", dir.file("h5md.toml"), dir.file("run")))
                .status,
            0);
  // As a live run leaves it: the file under its .part name, held open for writing (here by
  // h5py, which takes HDF5's lock as macromd's writer does).
  const fs::path part = dir.path() / "run" / "trajectory.h5.part";
  fs::rename(dir.path() / "run" / "trajectory.h5", part);
  Child writer({"/usr/bin/python3", "-c",
                "import h5py, sys, time\nf = h5py.File(sys.argv[1], 'r+')\nprint('open', "
                "flush=True)\ntime.sleep(60)\n",
                part.string()});
  const std::string said = writer.wait_for(std::regex("open|Error"));
  ASSERT_NE(said.find("open"), std::string::npos) << said;
  auto server = serve(dir.path() / "run");
  const json index = json::parse(get(server->port(), "/api/frames").body);
  EXPECT_TRUE(index["frames"].empty());
  EXPECT_NE(index.value("error", "").find("trajectory.h5.part"), std::string::npos) << index.dump();
  EXPECT_NE(index.value("error", "").find("write extxyz to follow a live run"), std::string::npos)
      << index.dump();
}

TEST_F(ViewServerTest, HostBeyondLoopbackWarnsAndNeedsTheTokenFromTheCommandLine) {
  Child server({MACROMD_BINARY, "view", run().string(), "--host", "0.0.0.0", "--port", "0"});
  const std::string said = server.wait_for(std::regex(R"(token=[0-9a-f]{32})"));
  std::smatch m;
  ASSERT_TRUE(
      std::regex_search(said, m, std::regex(R"(http://0\.0\.0\.0:(\d+)/\?token=([0-9a-f]{32}))")))
      << said;
  EXPECT_NE(said.find("warning: serving on 0.0.0.0, reachable from other machines"),
            std::string::npos)
      << said;
  const int port = std::stoi(m[1]);
  const std::string token = m[2];
  EXPECT_EQ(get(port, "/api/meta").status, 403);
  EXPECT_EQ(get(port, "/files/thermo.csv").status, 403);
  EXPECT_EQ(get(port, "/api/meta?token=" + std::string(32, '0')).status, 403);
  EXPECT_EQ(get(port, "/api/meta?token=" + token).status, 200);
  EXPECT_EQ(get(port, "/files/thermo.csv?token=" + token).status, 200);
  // The default stays loopback: no token, and other hosts' names are refused.
  Child local({MACROMD_BINARY, "view", run().string(), "--port", "0"});
  const std::string url = local.wait_for(std::regex(R"(http://127\.0\.0\.1:\d+/\s)"));
  ASSERT_TRUE(std::regex_search(url, m, std::regex(R"(http://127\.0\.0\.1:(\d+)/\s)"))) << url;
  EXPECT_EQ(url.find("token="), std::string::npos) << url;
  EXPECT_EQ(get(std::stoi(m[1]), "/api/meta").status, 200);
}

TEST_F(ViewServerTest, EditorRefusesSymlinkedNamesAndRunsOnlyIntoItsFoldersNewRunDirectories) {
  TempDir dir;
  TempDir elsewhere;
  const fs::path folder = dir.path() / "scenarios";
  fs::create_directories(folder);
  const fs::path file = folder / "small.toml";
  fs::copy_file(fs::path(MACROMD_TEST_DATA) / "data/view/small-run.toml", file);
  const std::string text = read_text(file);
  // Names that are symbolic links out of the folder, to an existing file and to none.
  std::ofstream(elsewhere.file("target.toml")) << "# elsewhere\n";
  fs::create_symlink(elsewhere.file("target.toml"), folder / "link.toml");
  fs::create_symlink(elsewhere.file("missing.toml"), folder / "dangling.toml");
  // A run directory of the same name that this editor did not make.
  fs::create_directories(folder / "runs" / "view-small");
  std::ofstream(folder / "runs" / "view-small" / "mine.txt") << "someone's\n";
  auto server = serve(file);
  const int port = server->port();
  for (const char* name : {"link.toml", "dangling.toml"})
    EXPECT_EQ(post(port, std::string("/api/save?name=") + name, "x = 1\n").status, 422) << name;
  EXPECT_EQ(read_text(elsewhere.file("target.toml")), "# elsewhere\n");
  EXPECT_FALSE(fs::exists(elsewhere.file("missing.toml")));

  // Run: into runs/view-small-2 of the scenario's folder, the existing one left alone; a second
  // run goes into the directory the first made.
  const auto run_and_wait = [&] {
    const Reply started = post(port, "/api/run", "");
    EXPECT_EQ(started.status, 200) << started.body;
    const fs::path dir_run = json::parse(started.body)["run_dir"].get<std::string>();
    json state;
    for (int k = 0; k < 600; ++k) {
      state = json::parse(get(port, "/api/run").body);
      if (!state["running"].get<bool>()) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    EXPECT_EQ(state["exit"], 0) << state.dump();
    return dir_run;
  };
  const fs::path first = run_and_wait();
  EXPECT_EQ(first, fs::canonical(folder) / "runs" / "view-small-2");
  EXPECT_TRUE(fs::exists(first / "thermo.csv"));
  EXPECT_EQ(read_text(folder / "runs" / "view-small" / "mine.txt"), "someone's\n");
  const fs::path second = run_and_wait();
  EXPECT_EQ(second, first);
  // Nothing was written outside the scenario's folder.
  EXPECT_FALSE(fs::exists(fs::current_path() / "runs" / "view-small-2"));
  EXPECT_EQ(read_text(file), text);
}

}  // namespace
}  // namespace macromd
